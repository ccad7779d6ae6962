/*
 * interrupt.c - the signal handling of interrupt.h: the handler only notes
 * the signal; the batch's loop, which looks every few milliseconds, stops.
 */
#define _GNU_SOURCE
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "batch/interrupt.h"
#include "core/paths.h"
#include "intake/locate.h"

static const int CAUGHT[] = {SIGINT, SIGTERM, SIGHUP};
#define CAUGHT_COUNT (int)(sizeof CAUGHT / sizeof CAUGHT[0])

static volatile sig_atomic_t caught;
static struct sigaction before[CAUGHT_COUNT];

static void noteSignal(int signal)
{
    caught = signal;
}

int watchForInterrupt(char *tempRoot, size_t size)
{
    const char *tmp = getenv("TMPDIR");
    if (formatPath(tempRoot, size, "%s/raycaster-batch-XXXXXX", tmp && *tmp ? tmp : "/tmp") != 0 ||
        !mkdtemp(tempRoot)) {
        tempRoot[0] = '\0';
        return -1;
    }
    struct sigaction action;
    memset(&action, 0, sizeof action);
    action.sa_handler = noteSignal;
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < CAUGHT_COUNT; i++)
        sigaction(CAUGHT[i], &action, &before[i]);
    return 0;
}

int interruptSignal(void)
{
    return caught;
}

void enterWorker(const char *tempRoot, int index)
{
    for (int i = 0; i < CAUGHT_COUNT; i++)
        sigaction(CAUGHT[i], &before[i], NULL);
    setpgid(0, 0);
    char dir[PATH_LIMIT];
    if (tempRoot[0] && formatPath(dir, sizeof dir, "%s/%d", tempRoot, index) == 0 && mkdir(dir, 0700) == 0)
        setenv("TMPDIR", dir, 1);
}

void killWorker(pid_t pid)
{
    kill(-pid, SIGKILL);
    kill(pid, SIGKILL);
}

void stopForInterrupt(const pid_t *workers, int count, const char *tempRoot)
{
    int signal = caught;
    for (int i = 0; i < count; i++)
        killWorker(workers[i]);
    for (int i = 0; i < count; i++)
        waitpid(workers[i], NULL, 0);
    if (tempRoot[0])
        removeTree(tempRoot);
    fprintf(stderr, "\ngrade: stopped by a signal; what was graded is kept: the same command again finishes the "
            "batch\n");
    fflush(NULL);
    endInterruptWatch("");
    raise(signal);
    _exit(128 + signal);
}

void endInterruptWatch(const char *tempRoot)
{
    if (tempRoot[0])
        removeTree(tempRoot);
    for (int i = 0; i < CAUGHT_COUNT; i++)
        sigaction(CAUGHT[i], &before[i], NULL);
}

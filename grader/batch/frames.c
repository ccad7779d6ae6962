/*
 * frames.c - the comparisons behind the class page's pictures, one child per
 * submission, so that what goes wrong rendering one student's code stays
 * with that student.
 */
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "compare/comparison.h"
#include "core/files.h"
#include "batch/frames.h"
#include "core/memory.h"

#include "core/text_buffer.h"
#include "core/paths.h"
#include "core/limits.h"

static double now(void)
{
    struct timespec clock;
    clock_gettime(CLOCK_MONOTONIC, &clock);
    return clock.tv_sec + clock.tv_nsec / 1e9;
}

/* TRUE if the member's frames were made from the files its marks were (the batch's fingerprint). */
static int framesAreCurrent(const ClassMember *member)
{
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/fingerprint", member->reportDir);
    char *marks = readWholeFile(path, 64, NULL);
    formatPath(path, sizeof path, "%s/%s/fingerprint", member->reportDir, FRAMES_FOLDER);
    char *frames = readWholeFile(path, 64, NULL);
    int current = marks && frames && strcmp(marks, frames) == 0;
    free(marks);
    free(frames);
    return current;
}

static void writeNote(const char *dir, const char *name, const char *text)
{
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, dir, name);
    writeFileAtomically(path, text, strlen(text));
}

/* In the child: renders one member's comparison; never returns. */
static void renderInChild(const ClassMember *member, const BuildOptions *build, const char *programDir)
{
    int nothing = open("/dev/null", O_RDWR | O_CLOEXEC);
    if (nothing >= 0) {
        dup2(nothing, 0);
        dup2(nothing, 1);
        dup2(nothing, 2);
    }
    char dir[PATH_LIMIT], error[1024] = "";
    joinPath(dir, sizeof dir, member->reportDir, FRAMES_FOLDER);
    makeDirectories(dir);
    char stale[PATH_LIMIT];
    formatPath(stale, sizeof stale, "%s/fingerprint", dir);
    unlink(stale);
    joinPath(stale, sizeof stale, dir, FRAMES_ERROR_FILE);
    unlink(stale);
    /* The frame of the student's rays, drawn by the reference's renderer (Part 1's view). */
    CompareOptions compare = {member->source, dir, NULL, NULL, programDir, PART_1};
    int status = runComparison(&compare, build, error, sizeof error);
    if (status != 0) {
        char note[1100];
        formatText(note, sizeof note, "%s\n", error[0] ? error : "the comparison could not be made");
        writeNote(dir, FRAMES_ERROR_FILE, note);
    } else {
        char path[PATH_LIMIT];
        formatPath(path, sizeof path, "%s/fingerprint", member->reportDir);
        char *fingerprint = readWholeFile(path, 64, NULL);
        if (fingerprint)
            writeNote(dir, "fingerprint", fingerprint);
        free(fingerprint);
    }
    _exit(status == 0 ? 0 : 1);
}

typedef struct {
    pid_t pid;
    double started;
    const ClassMember *member;
} Running;

void writeClassFrames(const ClassSummary *summary, const BuildOptions *build, const char *programDir, int jobs)
{
    if (jobs <= 0)
        jobs = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (jobs < 1)
        jobs = 1;
    Running *running = allocateZeroed((size_t)jobs, sizeof *running);
    int next = 0, active = 0;
    while (next < summary->count || active > 0) {
        for (int slot = 0; slot < jobs; slot++) {
            if (running[slot].pid > 0)
                continue;
            while (next < summary->count && framesAreCurrent(&summary->members[next]))
                next++;
            if (next >= summary->count)
                break;
            const ClassMember *member = &summary->members[next++];
            fflush(NULL);
            pid_t pid = fork();
            if (pid == 0)
                renderInChild(member, build, programDir);
            if (pid > 0) {
                running[slot] = (Running){pid, now(), member};
                active++;
            }
        }
        int status;
        pid_t done = waitpid(-1, &status, WNOHANG);
        for (int slot = 0; slot < jobs; slot++) {
            Running *r = &running[slot];
            if (r->pid <= 0)
                continue;
            int late = now() - r->started > FRAME_WORKER_SECONDS;
            if (late) {
                kill(r->pid, SIGKILL);
                waitpid(r->pid, &status, 0);
                char dir[PATH_LIMIT];
                joinPath(dir, sizeof dir, r->member->reportDir, FRAMES_FOLDER);
                writeNote(dir, FRAMES_ERROR_FILE, "rendering took too long\n");
            }
            if (late || r->pid == done) {
                r->pid = 0;
                active--;
            }
        }
        if (done <= 0) {
            struct timespec pause = {0, 5000000};
            nanosleep(&pause, NULL);
        }
    }
    free(running);
}

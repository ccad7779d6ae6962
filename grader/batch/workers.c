/*
 * workers.c - the batch's workers: each a child of the batch that grades one
 * submission into its report folder and exits, so that whatever goes wrong
 * with one student (in the grader itself, even) stays with that student. The
 * fingerprint is written only once the worker has written everything else.
 */
#define _GNU_SOURCE
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "batch/entries.h"
#include "batch/interrupt.h"
#include "core/files.h"
#include "core/limits.h"
#include "core/memory.h"
#include "core/text_buffer.h"
#include "reports/reports.h"

double batchClock(void)
{
    struct timespec clock;
    clock_gettime(CLOCK_MONOTONIC, &clock);
    return clock.tv_sec + clock.tv_nsec / 1e9;
}

/* Prints "what: why" on a line of its own for the terminal: what a student named shows, never acts (no ESC, no bidi). */
void tellVisibly(FILE *to, const char *start, const char *what, const char *why)
{
    Text shown = {0};
    textAppendVisible(&shown, what);
    textAppend(&shown, ": ");
    textAppendVisible(&shown, why);
    fprintf(to, "%s%s\n", start, shown.data);
    textFree(&shown);
}

/* In the worker: grades one submission into its folder; never returns. */
static void gradeInWorker(Batch *batch, Entry *entry)
{
    Arena arena = {0};
    GradeResult result;
    char error[1024];
    int status = gradeSubmission(entry->source, batch->set, batch->grade, batch->options->seed, &result, &arena, error,
                                 sizeof error);
    if (status == 0) {
        result.note = entry->note;
        result.studentId = entry->studentId;
        result.studentName = entry->studentName;
        status = writeReportFolder(&result, entry->out, batch->options->revealHidden, error, sizeof error);
        freeGradeResult(&result);
    }
    if (status != 0)
        fprintf(stderr, "%s\n", error);
    fflush(NULL);
    _exit(status == 0 ? 0 : 1);
}

static void startWorker(Batch *batch, Entry *entry)
{
    char log[PATH_LIMIT];
    formatPath(log, sizeof log, "%s/.worker-errors", entry->out);
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        enterWorker(batch->workTemp, (int)(entry - batch->entries));
        int errors = open(log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        int nothing = open("/dev/null", O_RDWR | O_CLOEXEC);
        if (errors >= 0)
            dup2(errors, 2);
        if (nothing >= 0) {
            dup2(nothing, 0);
            dup2(nothing, 1);
        }
        gradeInWorker(batch, entry);
    }
    entry->pid = pid;
    entry->state = pid > 0 ? ENTRY_RUNNING : ENTRY_FAILED;
    entry->started = batchClock();
    if (pid > 0)
        batch->running++;
}

static void finishWorker(Batch *batch, Entry *entry, int status, int killed)
{
    batch->running--;
    batch->finished++;
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/.worker-errors", entry->out);
    size_t length = 0;
    char *errors = readWholeFile(path, 4096, &length);
    unlink(path);
    int ok = !killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
        formatPath(path, sizeof path, "%s/fingerprint", entry->out);
        ok = writeFileAtomically(path, entry->fingerprint, 16) == 0;
    }
    entry->state = ok ? ENTRY_DONE : ENTRY_FAILED;
    if (!ok) {
        while (length && (errors[length - 1] == '\n' || errors[length - 1] == '\r'))
            length--; /* one line of its own; inner line breaks show as \x0a */
        char why[400];
        formatText(why, sizeof why, "%s%.*s", killed ? "the worker took too long. " : "",
                   (int)(length > 300 ? 300 : length), errors ? errors : "");
        tellVisibly(stderr, "\ngrade: could not grade ", entry->name, why);
    }
    free(errors);
}

static void showProgress(Batch *batch)
{
    if (!batch->progress)
        return;
    int graded = 0, failed = 0;
    for (int i = 0; i < batch->count; i++) {
        graded += batch->entries[i].state == ENTRY_DONE || batch->entries[i].state == ENTRY_UP_TO_DATE;
        failed += batch->entries[i].state == ENTRY_FAILED;
    }
    double elapsed = batchClock() - batch->started;
    int done = graded + failed;
    int fresh = batch->finished > 0 ? batch->finished : 1;
    fprintf(stderr, "\r\033[K[%*d/%d] %d graded (%d unchanged), %d running%s%.*d%s, %.1f s", 3, done,
            batch->count, graded, batch->upToDate, batch->running, failed ? ", " : "", failed ? 1 : 0,
            failed, failed ? " failed" : "", elapsed);
    /* Time left only once one submission has been graded here: there is nothing to estimate it from before. */
    if (batch->finished)
        fprintf(stderr, ", about %.0f s left", elapsed / fresh * (batch->count - done));
    fflush(stderr);
}

/* Ctrl-C: the running workers and their temporary files go; the batch dies of the signal (interrupt.h). */
static void stopRunningWorkers(Batch *batch)
{
    pid_t *running = allocate(sizeof *running * (size_t)(batch->count + 1));
    int count = 0;
    for (int i = 0; i < batch->count; i++)
        if (batch->entries[i].state == ENTRY_RUNNING)
            running[count++] = batch->entries[i].pid;
    stopForInterrupt(running, count, batch->workTemp);
}

void runWorkers(Batch *batch)
{
    int jobs = batch->options->jobs > 0 ? batch->options->jobs : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (jobs < 1)
        jobs = 1;
    int next = 0;
    for (;;) {
        while (batch->running < jobs && next < batch->count) {
            Entry *entry = &batch->entries[next++];
            if (entry->state == ENTRY_PENDING) {
                startWorker(batch, entry);
                showProgress(batch);
            }
        }
        if (batch->running == 0 && next >= batch->count)
            break;
        if (interruptSignal())
            stopRunningWorkers(batch);
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        for (int i = 0; pid > 0 && i < batch->count; i++)
            if (batch->entries[i].state == ENTRY_RUNNING && batch->entries[i].pid == pid) {
                finishWorker(batch, &batch->entries[i], status, 0);
                showProgress(batch);
            }
        for (int i = 0; i < batch->count; i++) {
            Entry *entry = &batch->entries[i];
            if (entry->state == ENTRY_RUNNING && batchClock() - entry->started > GRADE_WORKER_SECONDS) {
                killWorker(entry->pid);
                waitpid(entry->pid, &status, 0);
                finishWorker(batch, entry, status, 1);
            }
        }
        if (pid <= 0) {
            struct timespec pause = {0, 5000000};
            nanosleep(&pause, NULL);
        }
    }
    if (batch->progress)
        fputs("\n", stderr);
}


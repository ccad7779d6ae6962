/*
 * batch.c - grading every submission in a folder, several at a time, into a
 * folder of reports, a marks spreadsheet and a summary.
 *
 * Each submission is graded by a worker: a child of this process (sharing
 * the checks it has made) that grades that one folder and writes its
 * reports, so that whatever goes wrong while grading one student (in the
 * grader itself, even) stays with that student. Every file
 * is written atomically, and a submission's fingerprint (its files, the seed,
 * the scheme and the grader) is written last, so a batch killed at any moment
 * is completed by running it again: what is graded and unchanged is skipped.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "batch.h"
#include "files.h"
#include "reports.h"
#include "text.h"

#define WORKER_SECONDS 240.0 /* a worker is the grader itself; this only guards against a grader bug */
#define RECORD_LIMIT (256 * 1024)

typedef enum { ENTRY_PENDING, ENTRY_RUNNING, ENTRY_DONE, ENTRY_UP_TO_DATE, ENTRY_FAILED } EntryState;

typedef struct {
    char *name;
    char source[4096], out[4096];
    char fingerprint[17];
    EntryState state;
    pid_t pid;
    double started;
    char status[32];
    double scores[STAGE_COUNT], maxes[STAGE_COUNT], total, max;
    int haveMarks;
} Entry;

typedef struct {
    const BatchOptions *options;
    const CheckSet *set;
    const GradeOptions *grade;
    Entry *entries;
    int count;
    int running, finished, upToDate;
    double started;
    int progress;
} Batch;

static double now(void)
{
    struct timespec clock;
    clock_gettime(CLOCK_MONOTONIC, &clock);
    return clock.tv_sec + clock.tv_nsec / 1e9;
}

static uint64_t fnv(uint64_t hash, const void *data, size_t length)
{
    const unsigned char *bytes = data;
    for (size_t i = 0; i < length; i++)
        hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

static uint64_t hashFile(uint64_t hash, const char *path)
{
    size_t length = 0;
    char *data = readWholeFile(path, 64 << 20, &length);
    hash = fnv(hash, data ? "present" : "absent", data ? 7 : 6);
    if (data)
        hash = fnv(hash, data, length);
    free(data);
    return hash;
}

/* What every submission's marks depend on: the seed, the scheme, the checks and the grader itself. */
static uint64_t fingerprintOfGrading(const Batch *batch)
{
    uint64_t hash = 1469598103934665603ull;
    char seed[32];
    snprintf(seed, sizeof seed, "%llu", batch->options->seed);
    hash = fnv(hash, seed, strlen(seed));
    if (batch->options->schemePath)
        hash = hashFile(hash, batch->options->schemePath);
    for (int i = 0; i < batch->set->count; i++)
        hash = fnv(hash, batch->set->checks[i].id, strlen(batch->set->checks[i].id) + 1);
    return hashFile(hash, "/proc/self/exe");
}

/* ...and on the student's files. */
static void fingerprint(uint64_t grading, Entry *entry)
{
    uint64_t hash = grading;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        char path[4200];
        formatText(path, sizeof path, "%s/%s", entry->source, STUDENT_FILE_NAMES[f]);
        struct stat status;
        int link = lstat(path, &status) == 0 && S_ISLNK(status.st_mode);
        hash = fnv(hash, STUDENT_FILE_NAMES[f], strlen(STUDENT_FILE_NAMES[f]) + 1);
        hash = link ? fnv(hash, "link", 4) : hashFile(hash, path);
    }
    snprintf(entry->fingerprint, sizeof entry->fingerprint, "%016llx", (unsigned long long)hash);
}

static int compareEntries(const void *a, const void *b)
{
    return strcmp(((const Entry *)a)->name, ((const Entry *)b)->name);
}

/* Our own files at the top of OUT; a submission of the same name reports beside, not over, them. */
static int isReservedName(const char *name)
{
    return strcmp(name, "marks.csv") == 0 || strcmp(name, "summary.txt") == 0;
}

static int findSubmissions(Batch *batch, char *error, size_t errorSize)
{
    DIR *dir = opendir(batch->options->dir);
    if (!dir) {
        formatText(error, errorSize, "%s: cannot read: %s", batch->options->dir, strerror(errno));
        return -1;
    }
    int capacity = 64;
    batch->entries = calloc((size_t)capacity, sizeof(Entry));
    struct dirent *item;
    while ((item = readdir(dir)) != NULL) {
        if (item->d_name[0] == '.')
            continue;
        Entry entry;
        memset(&entry, 0, sizeof entry);
        formatText(entry.source, sizeof entry.source, "%s/%s", batch->options->dir, item->d_name);
        struct stat status;
        if (lstat(entry.source, &status) != 0 || !S_ISDIR(status.st_mode))
            continue;
        entry.name = strdup(item->d_name);
        formatText(entry.out, sizeof entry.out, "%s/%s%s", batch->options->outDir, item->d_name,
                   isReservedName(item->d_name) ? ".submission" : "");
        if (batch->count == capacity) {
            capacity *= 2;
            batch->entries = realloc(batch->entries, sizeof(Entry) * (size_t)capacity);
        }
        batch->entries[batch->count++] = entry;
    }
    closedir(dir);
    qsort(batch->entries, (size_t)batch->count, sizeof(Entry), compareEntries);
    return 0;
}

/* Removes what a killed run was writing when it died: files named NAME.partial-PID. */
static void removeStrayPartials(const char *dir)
{
    DIR *folder = opendir(dir);
    struct dirent *item;
    while (folder && (item = readdir(folder)) != NULL) {
        if (strstr(item->d_name, ".partial-")) {
            char path[4200];
            formatText(path, sizeof path, "%s/%s", dir, item->d_name);
            unlink(path);
        }
    }
    if (folder)
        closedir(folder);
}

static int isUpToDate(const Entry *entry)
{
    char path[4200];
    formatText(path, sizeof path, "%s/fingerprint", entry->out);
    char *stored = readWholeFile(path, 64, NULL);
    formatText(path, sizeof path, "%s/marks.txt", entry->out);
    int current = stored && strncmp(stored, entry->fingerprint, 16) == 0 && access(path, R_OK) == 0;
    free(stored);
    return current;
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
        status = writeReportFolder(&result, entry->out, error, sizeof error);
        freeGradeResult(&result);
    }
    if (status != 0)
        fprintf(stderr, "%s\n", error);
    fflush(NULL);
    _exit(status == 0 ? 0 : 1);
}

static void startWorker(Batch *batch, Entry *entry)
{
    char log[4200];
    formatText(log, sizeof log, "%s/.worker-errors", entry->out);
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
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
    entry->started = now();
    if (pid > 0)
        batch->running++;
}

/* Reads a worker's marks.txt back into the entry. */
static void readMarks(Entry *entry)
{
    char path[4200];
    formatText(path, sizeof path, "%s/marks.txt", entry->out);
    char *record = readWholeFile(path, RECORD_LIMIT, NULL);
    if (!record)
        return;
    for (char *line = strtok(record, "\n"); line; line = strtok(NULL, "\n")) {
        char word[64];
        double score, max;
        if (sscanf(line, "status %31s", entry->status) == 1)
            continue;
        if (sscanf(line, "score %63s %lf %lf", word, &score, &max) == 3 && findStage(word) >= 0) {
            entry->scores[findStage(word)] = score;
            entry->maxes[findStage(word)] = max;
        }
        else if (sscanf(line, "total %lf %lf", &score, &max) == 2)
            entry->total = score, entry->max = max, entry->haveMarks = 1;
    }
    free(record);
}

static void finishWorker(Batch *batch, Entry *entry, int status, int killed)
{
    batch->running--;
    batch->finished++;
    char path[4200];
    formatText(path, sizeof path, "%s/.worker-errors", entry->out);
    size_t length = 0;
    char *errors = readWholeFile(path, 4096, &length);
    unlink(path);
    int ok = !killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
        formatText(path, sizeof path, "%s/fingerprint", entry->out);
        ok = writeFileAtomically(path, entry->fingerprint, 16) == 0;
    }
    entry->state = ok ? ENTRY_DONE : ENTRY_FAILED;
    if (!ok) {
        fprintf(stderr, "\ngrade: could not grade %s: %s%.*s\n", entry->name, killed ? "the worker took too long. " : "",
                (int)(length > 300 ? 300 : length), errors ? errors : "");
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
    double elapsed = now() - batch->started;
    int done = graded + failed;
    int fresh = batch->finished > 0 ? batch->finished : 1;
    double left = batch->finished ? elapsed / fresh * (batch->count - done) : 0;
    fprintf(stderr, "\r\033[K[%*d/%d] %d graded (%d unchanged), %d running%s%.*d%s, %.1f s%s%.0f s left", 3, done,
            batch->count, graded, batch->upToDate, batch->running, failed ? ", " : "", failed ? 1 : 0,
            failed, failed ? " failed" : "", elapsed, batch->finished ? ", about " : "", left);
    fflush(stderr);
}

static void runWorkers(Batch *batch)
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
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        for (int i = 0; pid > 0 && i < batch->count; i++)
            if (batch->entries[i].state == ENTRY_RUNNING && batch->entries[i].pid == pid) {
                finishWorker(batch, &batch->entries[i], status, 0);
                showProgress(batch);
            }
        for (int i = 0; i < batch->count; i++) {
            Entry *entry = &batch->entries[i];
            if (entry->state == ENTRY_RUNNING && now() - entry->started > WORKER_SECONDS) {
                kill(entry->pid, SIGKILL);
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

/* A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180). */
static void csvField(Text *out, const char *value)
{
    if (!strpbrk(value, ",\"\r\n")) {
        textAppend(out, value);
        return;
    }
    textAppend(out, "\"");
    for (const char *c = value; *c; c++)
        textAppendBytes(out, *c == '"' ? "\"\"" : c, *c == '"' ? 2 : 1);
    textAppend(out, "\"");
}

/* TRUE for the stages of the parts being graded (--part), the columns of marks.csv. */
static int stageInBatch(const Batch *batch, int stage)
{
    return stageInParts(stage, batch->grade->parts ? batch->grade->parts : PART_1);
}

static int writeMarksTable(Batch *batch, char *error, size_t errorSize)
{
    Text csv = {0};
    textAppend(&csv, "submission");
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageInBatch(batch, s))
            textPrintf(&csv, ",%s", STAGES[s].id);
    textAppend(&csv, ",total,status\n");
    for (int i = 0; i < batch->count; i++) {
        Entry *entry = &batch->entries[i];
        csvField(&csv, entry->name);
        for (int s = 0; s < STAGE_COUNT; s++) {
            if (stageInBatch(batch, s) && entry->haveMarks)
                textPrintf(&csv, ",%.2f", entry->scores[s]);
            else if (stageInBatch(batch, s))
                textAppend(&csv, ",");
        }
        if (entry->haveMarks)
            textPrintf(&csv, ",%.2f,%s\n", entry->total, entry->status);
        else
            textAppend(&csv, ",,grader-error\n");
    }
    char path[4200];
    formatText(path, sizeof path, "%s/marks.csv", batch->options->outDir);
    int failed = writeFileAtomically(path, csv.data, csv.length);
    if (failed)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&csv);
    return failed ? -1 : 0;
}

typedef struct {
    char *name;
    int count;
} FailureCount;

static int byCountThenName(const void *a, const void *b)
{
    const FailureCount *x = a, *y = b;
    return x->count != y->count ? y->count - x->count : strcmp(x->name, y->name);
}

/* Counts how often each check failed, over every graded submission. */
static int countFailures(Batch *batch, FailureCount **counts)
{
    int used = 0, capacity = 64;
    *counts = calloc((size_t)capacity, sizeof **counts);
    for (int i = 0; i < batch->count; i++) {
        char path[4200];
        formatText(path, sizeof path, "%s/marks.txt", batch->entries[i].out);
        char *record = readWholeFile(path, RECORD_LIMIT, NULL);
        for (char *line = record ? strtok(record, "\n") : NULL; line; line = strtok(NULL, "\n")) {
            if (strncmp(line, "failed ", 7) != 0)
                continue;
            int found = -1;
            for (int k = 0; k < used && found < 0; k++)
                if (strcmp((*counts)[k].name, line + 7) == 0)
                    found = k;
            if (found < 0) {
                if (used == capacity)
                    *counts = realloc(*counts, sizeof **counts * (size_t)(capacity *= 2));
                (*counts)[used].name = strdup(line + 7);
                (*counts)[used].count = 0;
                found = used++;
            }
            (*counts)[found].count++;
        }
        free(record);
    }
    qsort(*counts, (size_t)used, sizeof **counts, byCountThenName);
    return used;
}

static void writeHistogram(Batch *batch, Text *out, double max)
{
    int bins = max > 0 && max <= 20 ? (int)max : 10;
    double width = max > 0 ? max / bins : 1;
    int counts[21] = {0}, graded = 0;
    for (int i = 0; i < batch->count; i++) {
        if (!batch->entries[i].haveMarks)
            continue;
        int bin = (int)(batch->entries[i].total / width);
        counts[bin > bins - 1 ? bins - 1 : bin < 0 ? 0 : bin]++;
        graded++;
    }
    textAppend(out, "\nTotals\n");
    for (int b = 0; b < bins; b++) {
        textPrintf(out, "  %5.1f-%-5.1f %4d  ", b * width, (b + 1) * width, counts[b]);
        int bar = graded ? (counts[b] * 40 + graded - 1) / graded : 0;
        for (int k = 0; k < bar; k++)
            textAppend(out, "#");
        textAppend(out, "\n");
    }
}

static void writeSummaryText(Batch *batch, Text *out)
{
    int graded = 0;
    double max = 0;
    for (int i = 0; i < batch->count; i++)
        if (batch->entries[i].haveMarks) {
            graded++;
            max = batch->entries[i].max;
        }
    textPrintf(out, "Batch of %d submission%s from ", batch->count, batch->count == 1 ? "" : "s");
    textAppend(out, batch->options->dir);
    textPrintf(out, " (seed %llu): %d graded", batch->options->seed, graded);
    if (batch->upToDate)
        textPrintf(out, ", %d of them unchanged since the last run and not regraded", batch->upToDate);
    textAppend(out, "\n\n");
    textPrintf(out, "%-10s %8s %8s %10s\n", "stage", "mean", "of", "full marks");
    for (int s = 0; s < STAGE_COUNT; s++) {
        if (!stageInBatch(batch, s))
            continue;
        double sum = 0, stageMax = 0;
        int full = 0;
        for (int i = 0; i < batch->count; i++) {
            Entry *entry = &batch->entries[i];
            if (!entry->haveMarks)
                continue;
            sum += entry->scores[s];
            stageMax = entry->maxes[s];
            full += entry->scores[s] >= entry->maxes[s] - 1e-9;
        }
        textPrintf(out, "%-10s %8.2f %8.2f %9.0f%%\n", STAGES[s].id, graded ? sum / graded : 0, stageMax,
                   graded ? 100.0 * full / graded : 0);
    }
    double total = 0;
    int statusCount[8] = {0};
    static const char *const statuses[] = {"graded", "no-files", "compile-error", "timeout", "crashed"};
    for (int i = 0; i < batch->count; i++) {
        Entry *entry = &batch->entries[i];
        if (!entry->haveMarks)
            continue;
        total += entry->total;
        for (int k = 0; k < 5; k++)
            statusCount[k] += strcmp(entry->status, statuses[k]) == 0;
    }
    textPrintf(out, "%-10s %8.2f %8.2f\n", "total", graded ? total / graded : 0, max);
    textAppend(out, "\nStatus\n");
    for (int k = 0; k < 5; k++)
        if (statusCount[k])
            textPrintf(out, "  %-14s %d\n", statuses[k], statusCount[k]);
    if (graded < batch->count)
        textPrintf(out, "  %-14s %d\n", "grader-error", batch->count - graded);

    FailureCount *counts;
    int distinct = countFailures(batch, &counts);
    textAppend(out, "\nMost common failing checks\n");
    for (int k = 0; k < distinct && k < 12; k++) {
        const char *name = counts[k].name;
        int stageLength = (int)strcspn(name, " ");
        textPrintf(out, "  %4d  [%.*s] %s\n", counts[k].count, stageLength, name,
                   name[stageLength] ? name + stageLength + 1 : "");
    }
    if (distinct == 0)
        textAppend(out, "  none\n");
    for (int k = 0; k < distinct; k++)
        free(counts[k].name);
    free(counts);
    writeHistogram(batch, out, max);
}

int runBatch(const BatchOptions *options, const CheckSet *set, const GradeOptions *grade, char *error,
             size_t errorSize)
{
    Batch batch;
    memset(&batch, 0, sizeof batch);
    batch.options = options;
    batch.set = set;
    batch.grade = grade;
    batch.started = now();
    batch.progress = isatty(STDERR_FILENO);
    if (makeDirectories(options->outDir) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", options->outDir, strerror(errno));
        return -1;
    }
    if (findSubmissions(&batch, error, errorSize) != 0)
        return -1;
    removeStrayPartials(options->outDir);
    uint64_t grading = fingerprintOfGrading(&batch);
    for (int i = 0; i < batch.count; i++) {
        Entry *entry = &batch.entries[i];
        fingerprint(grading, entry);
        if (makeDirectories(entry->out) != 0) {
            formatText(error, errorSize, "%s: cannot make the folder: %s", entry->out, strerror(errno));
            return -1;
        }
        removeStrayPartials(entry->out);
        if (!options->force && isUpToDate(entry)) {
            entry->state = ENTRY_UP_TO_DATE;
            batch.upToDate++;
        }
    }
    runWorkers(&batch);
    int failed = 0;
    for (int i = 0; i < batch.count; i++) {
        readMarks(&batch.entries[i]);
        failed += batch.entries[i].state == ENTRY_FAILED;
    }
    int status = writeMarksTable(&batch, error, errorSize);
    Text summary = {0};
    writeSummaryText(&batch, &summary);
    char path[4200];
    formatText(path, sizeof path, "%s/summary.txt", options->outDir);
    if (status == 0 && writeFileAtomically(path, summary.data, summary.length) != 0) {
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
        status = -1;
    }
    if (status == 0) {
        fwrite(summary.data, 1, summary.length, stdout);
        printf("\nWrote %s/marks.csv and %s/summary.txt; a report per submission beside them (%.1f s).\n",
               options->outDir, options->outDir, now() - batch.started);
    }
    if (status == 0 && failed) {
        formatText(error, errorSize, "%d submission%s could not be graded (see the messages above)", failed,
                   failed == 1 ? "" : "s");
        status = -1;
    }
    textFree(&summary);
    for (int i = 0; i < batch.count; i++)
        free(batch.entries[i].name);
    free(batch.entries);
    return status;
}

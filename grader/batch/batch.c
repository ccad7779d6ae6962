/*
 * batch.c - grading every submission in a folder, several at a time, into a
 * folder of reports, a marks spreadsheet and a summary.
 *
 * Each submission is graded by a worker (workers.c). Every file is written
 * atomically, and a submission's fingerprint (fingerprint.h: everything its
 * marks depend on) is written last, so a batch killed at any moment is
 * completed by running it again: what is graded and unchanged is skipped.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "batch/batch.h"
#include "batch/entries.h"
#include "batch/fingerprint.h"
#include "batch/interrupt.h"
#include "batch/outfolder.h"
#include "intake/classlayout.h"
#include "core/files.h"
#include "batch/insight.h"
#include "reports/reports.h"
#include "batch/shard.h"
#include "batch/summary.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"

#define RECORD_LIMIT MARKS_RECORD_LIMIT

static int compareEntries(const void *a, const void *b)
{
    return strcmp(((const Entry *)a)->name, ((const Entry *)b)->name);
}

/* Adds an entry whose reports go in a folder of its own in reportsIn (outfolder.h). */
static Entry *addEntry(Batch *batch, const char *name, const char *reportsIn)
{
    Entry *entry = &batch->entries[batch->count++];
    memset(entry, 0, sizeof *entry);
    entry->name = copyText(name);
    if (reportFolderFor(reportsIn, name, entry->out, sizeof entry->out) != 0)
        checkPathRoom(reportsIn, 1 + strlen(name) + strlen(".submission"), entry->problem, sizeof entry->problem);
    return entry;
}

/*
 * The class's submissions, its folder or download read as its platform lays
 * it out (classlayout.h), and of them this shard's slice. Archives are
 * unpacked into OUT/.unpacked, made afresh each run. Returns 0, 2 when there is
 * no submission at all (a bad DIR, as for a usage error), or -1 with a message.
 */
static int findSubmissions(Batch *batch, char *error, size_t errorSize)
{
    const BatchOptions *options = batch->options;
    char scratch[PATH_LIMIT];
    formatPath(scratch, sizeof scratch, "%s/.unpacked", options->outDir);
    if (findClassSubmissions(options->dir, options->outDir, scratch, &batch->classList, error, errorSize) != 0) {
        removeTree(scratch); /* a refused class archive leaves nothing of what came out of it */
        return -1;
    }
    const ClassList *list = &batch->classList;
    if (list->count == 0) {
        formatText(error, errorSize, "%s holds no submissions: a batch grades each folder inside it", options->dir);
        return 2;
    }
    char **names = allocate(sizeof *names * (size_t)list->count);
    for (int i = 0; i < list->count; i++)
        names[i] = list->items[i].name;
    classNamesHash(names, list->count, batch->classNames);
    free(names);
    batch->entries = allocateZeroed((size_t)list->count + 1, sizeof(Entry));
    for (int i = 0; i < list->count; i++) {
        const ClassSubmission *found = &list->items[i];
        if (options->shardCount > 1 && !inShard(found->name, options->shardIndex, options->shardCount))
            continue;
        Entry *entry = addEntry(batch, found->name, options->outDir);
        if (!entry->problem[0])
            formatText(entry->problem, sizeof entry->problem, "%s", found->problem);
        formatPath(entry->source, sizeof entry->source, "%s", found->source);
        formatText(entry->studentId, sizeof entry->studentId, "%s", found->studentId);
        formatText(entry->studentName, sizeof entry->studentName, "%s", found->studentName);
        entry->note = found->note[0] ? found->note : NULL;
    }
    printf("%s: %d submission%s (%s)", options->dir, list->count, list->count == 1 ? "" : "s", list->layout);
    if (options->shardCount > 1)
        printf("; this is slice %d of %d: %d of them", options->shardIndex, options->shardCount, batch->count);
    printf("%s\n", list->skippedOutput ? "; the output folder inside it is not a submission" : "");
    for (int i = 0; i < batch->count; i++)
        if (batch->entries[i].note)
            tellVisibly(stdout, "  ", batch->entries[i].name, batch->entries[i].note);
    fflush(stdout);
    return 0;
}

/* The shards' submissions, with their reports where the shards wrote them (shard.h). */
static int findMergedSubmissions(Batch *batch, BatchOptions *merged, char *error, size_t errorSize)
{
    const BatchOptions *options = batch->options;
    struct stat out, shard;
    for (int s = 0; s < options->mergeCount && stat(options->outDir, &out) == 0; s++)
        if (stat(options->mergeDirs[s], &shard) == 0 && shard.st_dev == out.st_dev && shard.st_ino == out.st_ino) {
            formatText(error, errorSize, "--out %s is one of the shards' folders: give the merge a folder of its own",
                       options->outDir);
            return -1;
        }
    BatchInfo *shards = allocateZeroed((size_t)options->mergeCount, sizeof *shards);
    if (readShards(options->mergeDirs, options->mergeCount, shards, error, errorSize) != 0) {
        free(shards);
        return -1;
    }
    if (options->mergeParts && options->mergeParts != shards[0].parts) {
        formatText(error, errorSize, "the shards graded another part than --part asks for: merge them without --part");
        for (int s = 0; s < options->mergeCount; s++)
            freeBatchInfo(&shards[s]);
        free(shards);
        return -1;
    }
    batch->parts = shards[0].parts;
    formatText(batch->classNames, sizeof batch->classNames, "%s", shards[0].classNames);
    batch->entries = allocateZeroed((size_t)shards[0].classSize + 1, sizeof(Entry));
    for (int s = 0; s < options->mergeCount; s++)
        for (int i = 0; i < shards[s].nameCount; i++) {
            Entry *entry = addEntry(batch, shards[s].names[i], options->mergeDirs[s]);
            entry->state = ENTRY_UP_TO_DATE;
            formatText(entry->studentId, sizeof entry->studentId, "%s", shards[s].studentIds[i]);
            formatText(entry->studentName, sizeof entry->studentName, "%s", shards[s].studentNames[i]);
        }
    qsort(batch->entries, (size_t)batch->count, sizeof(Entry), compareEntries);
    /* The summary names the class and seed the shards graded. */
    formatPath(batch->mergedClass, sizeof batch->mergedClass, "%s", shards[0].classPath);
    *merged = *options;
    merged->dir = batch->mergedClass;
    merged->seed = shards[0].seed;
    batch->options = merged;
    formatText(batch->grading, sizeof batch->grading, "%s", shards[0].grading);
    for (int s = 0; s < options->mergeCount; s++)
        freeBatchInfo(&shards[s]);
    free(shards);
    return 0;
}

/* Removes what a killed run was writing when it died: files named NAME.partial-PID. */
static void removeStrayPartials(const char *dir)
{
    DIR *folder = opendir(dir);
    struct dirent *item;
    while (folder && (item = readdir(folder)) != NULL) {
        if (strstr(item->d_name, ".partial-")) {
            char path[PATH_LIMIT];
            joinPath(path, sizeof path, dir, item->d_name);
            unlink(path);
        }
    }
    if (folder)
        closedir(folder);
}

static int isUpToDate(const Entry *entry)
{
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/fingerprint", entry->out);
    char *stored = readWholeFile(path, 64, NULL);
    formatPath(path, sizeof path, "%s/marks.txt", entry->out);
    int current = stored && strncmp(stored, entry->fingerprint, 16) == 0 && access(path, R_OK) == 0;
    free(stored);
    return current;
}

/* Reads a worker's marks.txt back into the entry. */
static void readMarks(Entry *entry)
{
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/marks.txt", entry->out);
    char *record = readWholeFile(path, RECORD_LIMIT, NULL);
    if (!record)
        return;
    for (char *line = strtok(record, "\n"); line; line = strtok(NULL, "\n")) {
        char word[64];
        double score, max;
        if (sscanf(line, "status %31s", entry->status) == 1)
            continue;
        /* Who the student is comes from the class listing (or batch.txt, in a merge): whole, line breaks and all. */
        if (sscanf(line, "score %63s %lf %lf", word, &score, &max) == 3 && findStage(word) >= 0) {
            entry->scores[findStage(word)] = score;
            entry->maxes[findStage(word)] = max;
        }
        else if (sscanf(line, "total %lf %lf", &score, &max) == 2)
            entry->total = score, entry->max = max, entry->haveMarks = 1;
    }
    free(record);
}

/* TRUE for the stages of the parts being graded (--part), the columns of marks.csv. */
static int stageInBatch(const Batch *batch, int stage)
{
    return stageInParts(stage, batch->parts);
}

static int writeMarksTable(Batch *batch, char *error, size_t errorSize)
{
    Text csv = {0};
    textAppend(&csv, "submission");
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageInBatch(batch, s))
            textPrintf(&csv, ",%s", STAGES[s].id);
    /* The columns up to total are fixed (contracts, section 5); who the student is comes after the status. */
    textAppend(&csv, ",total,status,student_id,student_name\n");
    for (int i = 0; i < batch->count; i++) {
        Entry *entry = &batch->entries[i];
        textAppendCsvField(&csv, entry->name);
        for (int s = 0; s < STAGE_COUNT; s++) {
            if (stageInBatch(batch, s) && entry->haveMarks)
                textPrintf(&csv, ",%.2f", entry->scores[s]);
            else if (stageInBatch(batch, s))
                textAppend(&csv, ",");
        }
        if (entry->haveMarks)
            textPrintf(&csv, ",%.2f,%s,", entry->total, entry->status);
        else
            textAppend(&csv, ",,grader-error,");
        textAppendCsvField(&csv, entry->studentId);
        textAppend(&csv, ",");
        textAppendCsvField(&csv, entry->studentName);
        textAppend(&csv, "\n");
    }
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, batch->options->outDir, MARKS_TABLE_FILE);
    int failed = writeFileAtomically(path, csv.data, csv.length);
    if (failed)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&csv);
    return failed ? -1 : 0;
}

/* The class as summary.h reads it: each entry's marks and where its reports are. */
static ClassMember *classMembers(const Batch *batch)
{
    ClassMember *members = allocateZeroed((size_t)batch->count + 1, sizeof *members);
    for (int i = 0; i < batch->count; i++) {
        const Entry *entry = &batch->entries[i];
        ClassMember member = {entry->name, entry->source, entry->out, entry->status, entry->studentId,
                              entry->studentName, {0}, {0}, entry->total, entry->max, entry->haveMarks};
        memcpy(member.scores, entry->scores, sizeof member.scores);
        memcpy(member.maxes, entry->maxes, sizeof member.maxes);
        members[i] = member;
    }
    return members;
}

/* Fingerprints each entry, makes its report folder and sees what is up to date; returns 0, or -1. */
static int prepareEntries(Batch *batch, char *error, size_t errorSize)
{
    removeStrayPartials(batch->options->outDir);
    const BatchOptions *options = batch->options;
    uint64_t grading = fingerprintOfGrading(options->seed, options->schemePath, options->revealHidden, batch->set,
                                            batch->grade);
    snprintf(batch->grading, sizeof batch->grading, "%016llx", (unsigned long long)grading);
    for (int i = 0; i < batch->count; i++) {
        Entry *entry = &batch->entries[i];
        if (entry->problem[0]) {
            /* As a worker's failure is told; the others are graded all the same. */
            tellVisibly(stderr, "grade: could not grade ", entry->name, entry->problem);
            entry->state = ENTRY_FAILED;
            continue;
        }
        fingerprintSubmission(grading, entry->source, entry->studentId, entry->studentName,
                              entry->note ? entry->note : "", entry->fingerprint);
        if (makeDirectories(entry->out) != 0) {
            formatText(error, errorSize, "%s: cannot make the folder: %s", entry->out, strerror(errno));
            return -1;
        }
        removeStrayPartials(entry->out);
        if (!batch->options->force && isUpToDate(entry)) {
            entry->state = ENTRY_UP_TO_DATE;
            batch->upToDate++;
        }
    }
    return 0;
}

/* Writes OUT/batch.txt: what marks OUT as a batch's, and what --merge checks and joins. */
static int writeInfo(const Batch *batch, int merged, char *error, size_t errorSize)
{
    const BatchOptions *options = batch->options;
    BatchInfo info;
    memset(&info, 0, sizeof info);
    formatPath(info.classPath, sizeof info.classPath, "%s", options->dir);
    info.seed = options->seed;
    formatText(info.grading, sizeof info.grading, "%s", batch->grading);
    info.index = options->shardCount > 1 && !merged ? options->shardIndex : 1;
    info.count = options->shardCount > 1 && !merged ? options->shardCount : 1;
    info.classSize = merged ? batch->count : batch->classList.count;
    info.parts = batch->parts;
    formatText(info.classNames, sizeof info.classNames, "%s", batch->classNames);
    info.merged = merged;
    info.names = allocate(sizeof *info.names * (size_t)(batch->count + 1));
    info.studentIds = allocate(sizeof *info.studentIds * (size_t)(batch->count + 1));
    info.studentNames = allocate(sizeof *info.studentNames * (size_t)(batch->count + 1));
    for (int i = 0; i < batch->count; i++) {
        info.studentIds[info.nameCount] = batch->entries[i].studentId;
        info.studentNames[info.nameCount] = batch->entries[i].studentName;
        info.names[info.nameCount++] = batch->entries[i].name;
    }
    int failed = writeBatchInfo(options->outDir, &info) != 0;
    if (failed)
        formatText(error, errorSize, "cannot write %s/%s: %s", options->outDir, BATCH_INFO_FILE, strerror(errno));
    free(info.names);
    free(info.studentIds);
    free(info.studentNames);
    return failed ? -1 : 0;
}

int runBatch(const BatchOptions *options, const CheckSet *set, const GradeOptions *grade, char *error,
             size_t errorSize)
{
    Batch batch;
    memset(&batch, 0, sizeof batch);
    batch.options = options;
    batch.set = set;
    batch.grade = grade;
    batch.parts = grade->parts ? grade->parts : PART_1;
    batch.started = batchClock();
    batch.progress = isatty(STDERR_FILENO);
    int refused = options->mergeCount > 0 ? 0 : checkOutFolder(options->dir, options->outDir, error, errorSize);
    if (refused)
        return refused;
    if (makeDirectories(options->outDir) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", options->outDir, strerror(errno));
        return -1;
    }
    int merging = options->mergeCount > 0;
    BatchOptions merged;
    int found = merging ? findMergedSubmissions(&batch, &merged, error, errorSize)
                        : findSubmissions(&batch, error, errorSize);
    if (found != 0 || (!merging && prepareEntries(&batch, error, errorSize) != 0))
        return found > 0 ? found : -1;
    options = batch.options; /* a merge's names the class and seed of its shards */
    if (!merging) {
        watchForInterrupt(batch.workTemp, sizeof batch.workTemp);
        runWorkers(&batch);
        endInterruptWatch(batch.workTemp);
    }
    int failed = 0;
    for (int i = 0; i < batch.count; i++) {
        if (!batch.entries[i].problem[0])
            readMarks(&batch.entries[i]);
        failed += batch.entries[i].state == ENTRY_FAILED;
    }
    int status = writeMarksTable(&batch, error, errorSize);
    Text summary = {0};
    ClassMember *members = classMembers(&batch);
    ClassSummary numbers;
    summarizeClass(members, batch.count, options->dir,
 options->seed, batch.upToDate, &numbers);
    numbers.parts = batch.parts;
    writeSummaryText(&numbers, &summary);
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, options->outDir, SUMMARY_FILE);
    if (status == 0 && writeFileAtomically(path, summary.data, summary.length) != 0) {
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
        status = -1;
    }
    if (status == 0)
        status = writeInfo(&batch, merging, error, errorSize);
    if (status == 0) {
        fwrite(summary.data, 1, summary.length, stdout);
        if (merging)
            printf("\nJoined %d shards: wrote %s/marks.csv and %s/summary.txt; the reports stay in the shards' "
                   "folders.\n", options->mergeCount, options->outDir, options->outDir);
        else
            printf("\nWrote %s/marks.csv and %s/summary.txt; a report per submission beside them (%.1f s).\n",
                   options->outDir, options->outDir, batchClock() - batch.started);
    }
    if (status == 0)
        status = writeClassInsight(&numbers, set, grade, &options->insight, options->jobs, options->outDir, error,
                                   errorSize);
    freeClassSummary(&numbers);
    free(members);
    if (status == 0 && failed) {
        formatText(error, errorSize, "%d submission%s could not be graded (see the messages above)", failed,
                   failed == 1 ? "" : "s");
        status = -1;
    }
    textFree(&summary);
    for (int i = 0; i < batch.count; i++)
        free(batch.entries[i].name);
    free(batch.entries);
    freeClassList(&batch.classList);
    return status;
}

/*
 * shard.c - slices by a hash of the name, and batch.txt: a line a fact,
 * names escaped so that any folder name (a newline even) fits on one line.
 *
 *   raycaster-batch 1
 *   class PATH
 *   seed N
 *   grading HEX
 *   parts N
 *   shard K/N
 *   class-size N
 *   class-names HEX
 *   merged 0|1
 *   submission NAME        (one a submission; \\ \n \r \t escaped)
 *   student-id ID          (after its submission, when known; escaped too)
 *   student-name NAME      (likewise)
 *   end N                  (the count of submissions: a file cut short has none)
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "intake/classlayout.h"
#include "core/files.h"
#include "batch/shard.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"
#include "batch/outfolder.h"

int parseShard(const char *text, int *index, int *count)
{
    char *end;
    long k = strtol(text, &end, 10);
    if (end == text || *end != '/')
        return -1;
    const char *rest = end + 1;
    long n = strtol(rest, &end, 10);
    if (end == rest || *end || k < 1 || n < 1 || k > n || n > SHARD_LIMIT)
        return -1;
    *index = (int)k;
    *count = (int)n;
    return 0;
}

int inShard(const char *name, int index, int count)
{
    uint64_t hash = 1469598103934665603ull; /* FNV-1a */
    for (const unsigned char *c = (const unsigned char *)name; *c; c++)
        hash = (hash ^ *c) * 1099511628211ull;
    return (int)(hash % (uint64_t)count) == index - 1;
}

static void appendEscaped(Text *out, const char *text)
{
    for (const char *c = text; *c; c++) {
        switch (*c) {
        case '\\': textAppend(out, "\\\\"); break;
        case '\n': textAppend(out, "\\n"); break;
        case '\r': textAppend(out, "\\r"); break;
        case '\t': textAppend(out, "\\t"); break;
        default: textAppendBytes(out, c, 1);
        }
    }
}

static char *unescape(const char *text)
{
    char *out = allocate(strlen(text) + 1), *at = out;
    for (const char *c = text; *c; c++) {
        if (*c == '\\' && c[1]) {
            c++;
            *at++ = *c == 'n' ? '\n' : *c == 'r' ? '\r' : *c == 't' ? '\t' : *c;
        } else {
            *at++ = *c;
        }
    }
    *at = '\0';
    return out;

}

void classNamesHash(char *const *names, int count, char out[17])
{
    uint64_t hash = 1469598103934665603ull; /* FNV-1a, each name with its NUL */
    for (int i = 0; i < count; i++)
        for (const unsigned char *c = (const unsigned char *)names[i];; c++) {
            hash = (hash ^ *c) * 1099511628211ull;
            if (!*c)
                break;
        }
    snprintf(out, 17, "%016llx", (unsigned long long)hash);
}

static void appendLine(Text *out, const char *key, const char *value)
{
    if (!value || !value[0])
        return;
    textPrintf(out, "%s ", key);
    appendEscaped(out, value);
    textAppend(out, "\n");
}

int writeBatchInfo(const char *outDir, const BatchInfo *info)
{
    Text text = {0};
    textPrintf(&text, "%s\n", BATCH_INFO_MARK);
    appendLine(&text, "class", info->classPath);
    textPrintf(&text, "seed %llu\ngrading %s\nparts %d\nshard %d/%d\nclass-size %d\nclass-names %s\nmerged %d\n",
               info->seed, info->grading, info->parts, info->index, info->count, info->classSize, info->classNames,
               info->merged);
    for (int i = 0; i < info->nameCount; i++) {
        appendLine(&text, "submission", info->names[i]);
        appendLine(&text, "student-id", info->studentIds ? info->studentIds[i] : NULL);
        appendLine(&text, "student-name", info->studentNames ? info->studentNames[i] : NULL);
    }
    textPrintf(&text, "end %d\n", info->nameCount);
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, outDir, BATCH_INFO_FILE);
    int failed = writeFileAtomically(path, text.data, text.length);
    textFree(&text);
    return failed;
}

/* Sets the identity of the submission read last (its id or name) to the escaped value. */
static void setIdentity(BatchInfo *info, char **of, const char *value)
{
    if (!info->nameCount)
        return;
    free(of[info->nameCount - 1]);
    of[info->nameCount - 1] = unescape(value);
}

int readBatchInfo(const char *outDir, BatchInfo *info, char *error, size_t errorSize)
{
    memset(info, 0, sizeof *info);
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, outDir, BATCH_INFO_FILE);
    char *text = readWholeFile(path, 64u << 20, NULL);
    if (!text || strncmp(text, BATCH_INFO_MARK "\n", strlen(BATCH_INFO_MARK) + 1) != 0) {
        formatText(error, errorSize, "%s is not a batch's output folder (no %s from this grader)", outDir,
                   BATCH_INFO_FILE);
        free(text);
        return -1;
    }
    int capacity = 0, fields = 0, end = -1;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        if (end >= 0) {
            end = -2; /* something after the end: not what a batch writes */
        } else if (strncmp(line, "class ", 6) == 0) {
            char *value = unescape(line + 6);
            formatPath(info->classPath, sizeof info->classPath, "%s", value);
            free(value);
            fields++;
        } else if (sscanf(line, "seed %llu", &info->seed) == 1 || sscanf(line, "grading %16s", info->grading) == 1 ||
                   sscanf(line, "parts %d", &info->parts) == 1 ||
                   sscanf(line, "shard %d/%d", &info->index, &info->count) == 2 ||
                   sscanf(line, "class-size %d", &info->classSize) == 1 ||
                   sscanf(line, "class-names %16s", info->classNames) == 1 ||
                   sscanf(line, "merged %d", &info->merged) == 1) {
            fields++;
        } else if (strncmp(line, "submission ", 11) == 0) {
            if (info->nameCount == capacity) {
                capacity = GROW_CAPACITY(capacity, 64);
                info->names = reallocate(info->names, (size_t)capacity, sizeof *info->names);
                info->studentIds = reallocate(info->studentIds, (size_t)capacity, sizeof *info->studentIds);
                info->studentNames = reallocate(info->studentNames, (size_t)capacity, sizeof *info->studentNames);
            }
            info->studentIds[info->nameCount] = copyText("");
            info->studentNames[info->nameCount] = copyText("");
            info->names[info->nameCount++] = unescape(line + 11);
        } else if (strncmp(line, "student-id ", 11) == 0) {
            setIdentity(info, info->studentIds, line + 11);
        } else if (strncmp(line, "student-name ", 13) == 0) {
            setIdentity(info, info->studentNames, line + 13);
        } else if (sscanf(line, "end %d", &end) != 1 || end < 0) {
            end = -2;
        }
    }
    free(text);
    if (fields < 8 || info->count < 1 || end != info->nameCount) {
        formatText(error, errorSize, "%s/%s is damaged (cut short, or written by another grader): grade that batch "
                   "again", outDir, BATCH_INFO_FILE);
        freeBatchInfo(info);
        return -1;
    }
    return 0;
}

void freeBatchInfo(BatchInfo *info)
{
    for (int i = 0; i < info->nameCount; i++) {
        free(info->names[i]);
        free(info->studentIds[i]);
        free(info->studentNames[i]);
    }
    free(info->names);
    free(info->studentIds);
    free(info->studentNames);
    info->names = info->studentIds = info->studentNames = NULL;
    info->nameCount = 0;
}

/* Checks one shard against the first and those before it; returns 0, or -1 with a message. */
static int checkShard(const char *const *outDirs, const BatchInfo *shards, int i, int count, char *error,
                      size_t errorSize)
{
    const BatchInfo *shard = &shards[i], *first = &shards[0];
    if (shard->merged) {
        formatText(error, errorSize, "%s is itself a merge: merge the shards' own folders", outDirs[i]);
        return -1;
    }
    if (strcmp(shard->classPath, first->classPath) != 0) {
        formatText(error, errorSize, "%s graded %s, but %s graded %s", outDirs[i], shard->classPath, outDirs[0],
                   first->classPath);
        return -1;
    }
    if (shard->classSize != first->classSize || strcmp(shard->classNames, first->classNames) != 0) {
        formatText(error, errorSize, "%s graded a class of %d submissions, but %s one of %d%s: was the class changed "
                   "between shards? regrade them", outDirs[i], shard->classSize, outDirs[0], first->classSize,
                   shard->classSize == first->classSize ? " with other names" : "");
        return -1;
    }
    if (shard->parts != first->parts) {
        formatText(error, errorSize, "%s graded other parts than %s (--part): regrade one of them", outDirs[i],
                   outDirs[0]);
        return -1;
    }
    if (strcmp(shard->grading, first->grading) != 0 || shard->seed != first->seed) {
        formatText(error, errorSize, "%s and %s were graded differently (another seed, scheme or grader): "
                   "regrade one of them", outDirs[i], outDirs[0]);
        return -1;
    }
    if (shard->index < 1 || shard->index > shard->count) {
        formatText(error, errorSize, "%s/%s is damaged (slice %d of %d)", outDirs[i], BATCH_INFO_FILE, shard->index,
                   shard->count);
        return -1;
    }
    if (shard->count != count) {
        formatText(error, errorSize, "%s is slice %d of %d, but %d folders were given", outDirs[i], shard->index,
                   shard->count, count);
        return -1;
    }
    for (int j = 0; j < i; j++)
        if (shards[j].index == shard->index) {
            formatText(error, errorSize, "%s and %s are both slice %d", outDirs[j], outDirs[i], shard->index);
            return -1;
        }
    return 0;
}

/* Checks that each of the shard's names is of its slice and has its reports; returns 0, or -1 with a message. */
static int checkShardNames(const char *outDir, const BatchInfo *shard, char *error, size_t errorSize)
{
    for (int n = 0; n < shard->nameCount; n++) {
        char folder[PATH_LIMIT], marks[PATH_LIMIT];
        const char *name = shard->names[n];
        if (!inShard(name, shard->index, shard->count)) {
            formatText(error, errorSize, "%s holds %s, which is not of slice %d of %d: its %s is not this grader's",
                       outDir, name, shard->index, shard->count, BATCH_INFO_FILE);
            return -1;
        }
        if (reportFolderFor(outDir, name, folder, sizeof folder) != 0 ||
            joinPath(marks, sizeof marks, folder, "marks.txt") != 0 || access(marks, R_OK) != 0) {
            formatText(error, errorSize, "%s has no reports for %s (%s is gone): grade that shard again", outDir,
                       name, marks);
            return -1;
        }
    }
    return 0;
}

static int byText(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* TRUE when the shards' names together are the class's (classNamesHash of them all, in order). */
static int namesAreTheClass(const BatchInfo *shards, int count, int total)
{
    char **all = allocate(sizeof *all * (size_t)(total + 1));
    int at = 0;
    for (int s = 0; s < count; s++)
        for (int n = 0; n < shards[s].nameCount; n++)
            all[at++] = shards[s].names[n];
    qsort(all, (size_t)at, sizeof *all, byText);
    char hash[17];
    classNamesHash(all, at, hash);
    free(all);
    return strcmp(hash, shards[0].classNames) == 0;
}

int readShards(const char *const *outDirs, int count, BatchInfo *shards, char *error, size_t errorSize)
{
    int read = 0, failed = 0, total = 0;
    while (read < count && !failed) {
        failed = readBatchInfo(outDirs[read], &shards[read], error, errorSize) != 0;
        if (!failed) {
            total += shards[read].nameCount;
            failed = checkShard(outDirs, shards, read++, count, error, errorSize) != 0 ||
                     checkShardNames(outDirs[read - 1], &shards[read - 1], error, errorSize) != 0;
        }
    }
    if (!failed && (total != shards[0].classSize || !namesAreTheClass(shards, count, total))) {
        formatText(error, errorSize, "the shards hold %d submissions, but the class has %d%s: was the class changed "
                   "between shards?", total, shards[0].classSize, total == shards[0].classSize ? " others" : "");
        failed = 1;
    }
    if (failed)
        for (int i = 0; i < read; i++)
            freeBatchInfo(&shards[i]);
    return failed ? -1 : 0;
}

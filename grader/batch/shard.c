/*
 * shard.c - slices by a hash of the name, and batch.txt: a line a fact,
 * names escaped so that any folder name (a newline even) fits on one line.
 *
 *   raycaster-batch 1
 *   class PATH
 *   seed N
 *   grading HEX
 *   shard K/N
 *   class-size N
 *   merged 0|1
 *   part 1|2|all
 *   submission NAME        (one a submission; \\ \n \r \t escaped)
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "intake/classlayout.h"
#include "core/files.h"
#include "core/functions.h"
#include "batch/shard.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"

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

/* The parts (PART_ flags) as --part names them: "1", "2" or "all". */
static const char *partName(int parts)
{
    return parts == PARTS_ALL ? "all" : parts == PART_2 ? "2" : "1";
}

int writeBatchInfo(const char *outDir, const BatchInfo *info)
{
    Text text = {0};
    textPrintf(&text, "%s\nclass ", BATCH_INFO_MARK);
    appendEscaped(&text, info->classPath);
    textPrintf(&text, "\nseed %llu\ngrading %s\nshard %d/%d\nclass-size %d\nmerged %d\npart %s\n", info->seed,
               info->grading, info->index, info->count, info->classSize, info->merged, partName(info->parts));
    for (int i = 0; i < info->nameCount; i++) {
        textAppend(&text, "submission ");
        appendEscaped(&text, info->names[i]);
        textAppend(&text, "\n");
    }
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, outDir, BATCH_INFO_FILE);
    int failed = writeFileAtomically(path, text.data, text.length);
    textFree(&text);
    return failed;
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
    int capacity = 0, fields = 0;
    info->parts = PART_1; /* what every batch graded before batch.txt said */
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        if (strncmp(line, "part ", 5) == 0 && parsePart(line + 5) > 0) {
            info->parts = parsePart(line + 5);
        } else if (strncmp(line, "class ", 6) == 0) {
            char *value = unescape(line + 6);
            formatPath(info->classPath, sizeof info->classPath, "%s", value ? value : "");
            free(value);
            fields++;
        } else if (sscanf(line, "seed %llu", &info->seed) == 1 || sscanf(line, "grading %16s", info->grading) == 1 ||
                   sscanf(line, "shard %d/%d", &info->index, &info->count) == 2 ||
                   sscanf(line, "class-size %d", &info->classSize) == 1 || sscanf(line, "merged %d", &info->merged) == 1) {
            fields++;
        } else if (strncmp(line, "submission ", 11) == 0) {
            if (info->nameCount == capacity) {
                capacity = GROW_CAPACITY(capacity, 64);
                info->names = reallocate(info->names, (size_t)capacity, sizeof *info->names);

            }
            info->names[info->nameCount++] = unescape(line + 11);
        }
    }
    free(text);
    if (fields < 6 || info->count < 1) {
        formatText(error, errorSize, "%s/%s is damaged", outDir, BATCH_INFO_FILE);
        freeBatchInfo(info);
        return -1;
    }
    return 0;
}

int holdsOtherParts(const char *outDir, int parts, char *error, size_t errorSize)
{
    BatchInfo earlier;
    char unread[300];
    if (readBatchInfo(outDir, &earlier, unread, sizeof unread) != 0)
        return 0;
    freeBatchInfo(&earlier);
    if (earlier.parts == parts)
        return 0;
    formatText(error, errorSize, "%s holds the marks of a --part %s batch, which this --part %s one would replace: "
               "give another --out, or add --force to replace them", outDir, partName(earlier.parts), partName(parts));
    return 1;
}

void freeBatchInfo(BatchInfo *info)
{
    for (int i = 0; i < info->nameCount; i++)
        free(info->names[i]);
    free(info->names);
    info->names = NULL;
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

int readShards(const char *const *outDirs, int count, BatchInfo *shards, char *error, size_t errorSize)
{
    int read = 0, failed = 0, total = 0;
    while (read < count && !failed) {
        failed = readBatchInfo(outDirs[read], &shards[read], error, errorSize) != 0;
        if (!failed) {
            total += shards[read].nameCount;
            failed = checkShard(outDirs, shards, read++, count, error, errorSize) != 0;
        }
    }
    if (!failed && total != shards[0].classSize) {
        formatText(error, errorSize, "the shards hold %d submissions, but the class has %d: was the class changed "
                   "between shards?", total, shards[0].classSize);
        failed = 1;
    }
    if (failed)
        for (int i = 0; i < read; i++)
            freeBatchInfo(&shards[i]);
    return failed ? -1 : 0;
}

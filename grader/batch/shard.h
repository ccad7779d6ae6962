/*
 * shard.h - a large class graded in slices (--shard K/N), as a Slurm job
 * array or GNU parallel runs it, and the slices' outputs joined into one
 * (--merge).
 *
 * A submission's slice depends on its name alone, so every shard agrees on
 * the slices without talking to the others, and a late submission moves no
 * other. Each batch writes batch.txt into its output folder: the class, the
 * seed, a fingerprint of the grading (seed, scheme, grader), its slice and
 * the names it graded (with who each student is); --merge checks that the
 * shards fit together (the same class and grading, every slice once, every
 * report there) before it joins them, or refuses, saying why.
 */
#ifndef GRADER_SHARD_H
#define GRADER_SHARD_H

#include <stddef.h>
#include <stdint.h>
#include "core/paths.h"

#define SHARD_LIMIT 10000

/* Reads "K/N" (1 <= K <= N <= SHARD_LIMIT). Returns 0, or -1. */
int parseShard(const char *text, int *index, int *count);

/* TRUE when the submission of this name is in slice index (1-based) of count. */
int inShard(const char *name, int index, int count);

typedef struct {
    char classPath[PATH_LIMIT];
    unsigned long long seed;
    char grading[17];          /* the fingerprint of what marks depend on, but the files */
    int parts;                 /* the parts graded (PART_ flags): marks.csv's columns */
    int index, count;          /* the slice, 1/1 for a whole batch */
    int classSize;             /* submissions in the whole class */
    char classNames[17];       /* classNamesHash of the whole class's names */
    int merged;                /* written by --merge (its reports are in the shards') */
    char **names;              /* the submissions this batch holds, in name order */
    char **studentIds, **studentNames; /* who each is, as the class listing said ("" if unknown) */
    int nameCount;
} BatchInfo;

/* Takes names in byte order; returns their hash as 16 hex digits in out (the class's, to check a merge by). */
void classNamesHash(char *const *names, int count, char out[17]);

/* Writes OUT/batch.txt. Returns 0, or -1 with errno set. */
int writeBatchInfo(const char *outDir, const BatchInfo *info);

/* Reads OUT/batch.txt. Returns 0, or -1 with a message. */
int readBatchInfo(const char *outDir, BatchInfo *info, char *error, size_t errorSize);

void freeBatchInfo(BatchInfo *info);

/*
 * Reads the shards' batch.txt files and checks that they fit together: one
 * class (its path, size and names) and one grading (seed, parts, scheme,
 * grader), slices 1..N each once, each name in its own slice, together
 * every submission of the class, each with its reports in its shard. Fills
 * shards (count of them). Returns 0, or -1 with a message.
 */
int readShards(const char *const *outDirs, int count, BatchInfo *shards, char *error, size_t errorSize);

#endif

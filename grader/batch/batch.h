/*
 * batch.h - grading a whole class: every submission in DIR (a folder or a
 * download of one, laid out as the learning systems do: classlayout.h), or
 * one slice of them (--shard), or joining the slices' outputs (--merge).
 */
#ifndef GRADER_BATCH_H
#define GRADER_BATCH_H

#include "grading/grading.h"
#include "batch/insight.h"

typedef struct {
    const char *dir;          /* holds one folder per submission */
    const char *outDir;
    int jobs;                 /* submissions graded at once; 0 for the number of cores */
    int force;                /* regrade what is already graded */
    unsigned long long seed;
    const char *schemePath;   /* the scheme's file (part of what a submission's marks depend on), or NULL */
    int revealHidden;         /* each results.json shows hidden cases' inputs and answers too */
    int shardIndex, shardCount; /* grade slice shardIndex (1-based) of shardCount; 0 and 0 for all */
    const char *const *mergeDirs; /* instead of grading: join these shards' outputs into outDir */
    int mergeCount;
    int mergeParts;           /* a merge: the parts (PART_ flags) given with --part, which the shards' must be; 0 if none */
    ClassInsightOptions insight; /* what the instructor's pages show (index.html, frames, similarity) */
} BatchOptions;

/*
 * Returns 0 when the batch finished (whatever the marks), 2 with a message when
 * DIR holds no submission (a usage error, like a DIR that is not a folder), -1
 * with a message otherwise.
 */
int runBatch(const BatchOptions *options, const CheckSet *set, const GradeOptions *grade, char *error,
             size_t errorSize);

#endif

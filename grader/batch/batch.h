/*
 * batch.h - grading a whole class: every folder of DIR is one submission.
 */
#ifndef GRADER_BATCH_H
#define GRADER_BATCH_H

#include "grade.h"
#include "insight.h"

typedef struct {
    const char *dir;          /* holds one folder per submission */
    const char *outDir;
    int jobs;                 /* submissions graded at once; 0 for the number of cores */
    int force;                /* regrade what is already graded */
    unsigned long long seed;
    const char *schemePath;   /* the scheme's file (part of what a submission's marks depend on), or NULL */
    ClassInsightOptions insight; /* what the instructor's pages show (index.html, frames, similarity) */
} BatchOptions;

/* Returns 0 when the batch finished (whatever the marks), -1 with a message otherwise. */
int runBatch(const BatchOptions *options, const CheckSet *set, const GradeOptions *grade, char *error,
             size_t errorSize);

#endif

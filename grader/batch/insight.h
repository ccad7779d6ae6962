/*
 * insight.h - what a batch adds for the instructor once every submission is
 * graded: the class page (OUT/index.html), each student's frame beside the
 * reference's (--frames), and the similar pairs (--similarity).
 */
#ifndef GRADER_BATCH_INSIGHT_H
#define GRADER_BATCH_INSIGHT_H

#include <stddef.h>
#include "grading/grading.h"
#include "batch/summary.h"

typedef struct {
    int frames;                 /* render each student's frame beside the reference's */
    int similarity;             /* compare the submissions with each other */
    double similarityThreshold; /* similarity.html shows the pairs from here up */
    const char *programDir;     /* where the grader's own files are */
} ClassInsightOptions;

/*
 * Takes the batch's numbers and writes OUT/index.html, after the frames and
 * the similarity report when asked for. jobs: as many at once (0: the cores).
 * Returns 0, or -1 with a message.
 */
int writeClassInsight(const ClassSummary *summary, const CheckSet *set, const GradeOptions *grade,
                      const ClassInsightOptions *options, int jobs, const char *outDir, char *error,
                      size_t errorSize);

#endif

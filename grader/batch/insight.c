/*
 * insight.c - the instructor's pages after a batch, in the order they link.
 */
#include <stdio.h>
#include <stdlib.h>
#include "batch/classpage.h"
#include "batch/frames.h"
#include "batch/insight.h"
#include "similarity/similarity.h"
#include "core/memory.h"
#include "core/paths.h"

int writeClassInsight(const ClassSummary *summary, const CheckSet *set, const GradeOptions *grade,
                      const ClassInsightOptions *options, int jobs, const char *outDir, char *error,
                      size_t errorSize)
{
    if (options->frames)
        writeClassFrames(summary, &grade->build, options->programDir, jobs);
    int status = 0;
    if (options->similarity) {
        SimilaritySubmission *submissions = allocateZeroed((size_t)summary->count + 1, sizeof *submissions);

        for (int i = 0; i < summary->count; i++)
            submissions[i] = (SimilaritySubmission){summary->members[i].name, summary->members[i].source};
        SimilarityOptions similarity = {grade->build.kitDir, outDir, options->similarityThreshold,
                                        grade->build.sourceLimit, 0};
        status = findSimilarities(submissions, summary->count, &similarity, error, errorSize);
        free(submissions);
    }
    char reference[PATH_LIMIT];
    formatPath(reference, sizeof reference, "%s/../reference", grade->build.kitDir);
    if (status == 0)
        status = writeClassPage(summary, set, options->frames, options->similarity, reference, outDir, error,
                                errorSize);
    if (status == 0)
        printf("Wrote %s/index.html, the class at a glance.\n", outDir);
    return status;
}

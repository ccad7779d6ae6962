/*
 * classpage.h - OUT/index.html: the class at a glance, a static page that
 * works from the file system (no scripts, nothing fetched). Its numbers are
 * the batch's own (summary.h), the ones marks.csv and summary.txt show.
 */
#ifndef GRADER_BATCH_CLASSPAGE_H
#define GRADER_BATCH_CLASSPAGE_H

#include <stddef.h>
#include "grading/check_set.h"
#include "batch/summary.h"

/*
 * Writes outDir/index.html: the marks histogram, each stage's and each
 * check's pass rate, the most common failing checks with their hints, each
 * student's marks with links to the reports, and with withFrames their frame
 * beside the reference's. Links to similarity.html when it is there
 * (similarityNow: this run made it). Returns 0, or -1 with a message.
 */
int writeClassPage(const ClassSummary *summary, const CheckSet *set, int withFrames, int similarityNow,
                   const char *outDir, char *error, size_t errorSize);

#endif

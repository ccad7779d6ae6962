/*
 * frames.h - each student's frame beside the reference's, for the class page:
 * the comparison --compare makes (compare.h), run for every submission of a
 * batch into OUT/SUBMISSION/frames/, several at a time. A submission whose
 * frames are as new as its marks (the same fingerprint) is not rendered
 * again.
 */
#ifndef GRADER_BATCH_FRAMES_H
#define GRADER_BATCH_FRAMES_H

#include "compile/compile.h"
#include "batch/summary.h"

#define FRAMES_FOLDER "frames"
#define FRAMES_ERROR_FILE "error.txt"   /* in FRAMES_FOLDER when the frame could not be made: why */

/* Renders every member's frames; jobs at once (0: the cores). What fails is said in its error file. */
void writeClassFrames(const ClassSummary *summary, const BuildOptions *build, const char *programDir, int jobs);

#endif

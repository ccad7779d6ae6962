/*
 * scheme.h - the mark scheme: what each stage is worth, and optionally the
 * relative weight of single checks within their stage.
 *
 * The default gives each part 10 marks: linalg 2, setup 1, rotation 1,
 * rayinit 2, steps 2, raycast 2 (Part 1); height 3, untextured 2, textured 3,
 * texcol 2 (Part 2). A scheme file holds lines of the form
 *     linalg = 3            a stage's marks
 *     check linalg.dot.ignores-z = 0.1   a check's weight within its stage
 * with '#' starting a comment. Unknown names are errors, so that a typo in a
 * scheme never grades silently with the default.
 */
#ifndef GRADER_SCHEME_H
#define GRADER_SCHEME_H

#include <stddef.h>
#include "grading/check_set.h"

#define MAX_CHECK_WEIGHTS 256

typedef struct {
    double stageMarks[STAGE_COUNT];
    int weightCount;
    char *weightIds[MAX_CHECK_WEIGHTS];
    double weights[MAX_CHECK_WEIGHTS];
} MarkScheme;

void defaultMarkScheme(MarkScheme *scheme);

/* Reads a scheme file over the default. Checks are validated against set. Returns 0, or -1 with
   "FILE:LINE: message" in error. */
int readMarkScheme(const char *path, const CheckSet *set, MarkScheme *scheme, char *error, size_t errorSize);

/* The weight of a check under the scheme. */
double checkWeight(const MarkScheme *scheme, const Check *check);

void freeMarkScheme(MarkScheme *scheme);

#endif

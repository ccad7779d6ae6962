/*
 * vectors.h - the public checks as a file: cases and expected answers that
 * the student kit carries instead of the oracle and the reference.
 *
 * A text file, a fact a line, so that a diff of two versions is readable:
 *   raycaster-public-vectors 1
 *   check ID / name TEXT / function NAME / aspect NAME / weight W / depends ID|- / hint TEXT|- / cases N
 *   case / describe TEXT / input NUMBERS / grid NUMBERS / [draw NUMBERS] / answer INTERVALS / mistake HINT /
 *   values INTERVALS / end    (draw: the drawing functions' DrawCase, canvas.h)
 * INTERVALS is a list of midpoints; "t=H" sets the half-width of those that
 * follow, "ge=L" is an interval from L up, "in=L:H" one from L to H (where an
 * end is too large for a midpoint to carry the other), "any" is any number at all.
 */
#ifndef GRADER_VECTORS_H
#define GRADER_VECTORS_H

#include "grading/check_set.h"
#include "core/text_buffer.h"

/* Appends the set in the format above. */
void formatPublicVectors(const CheckSet *set, Text *out);

/* Reads a set in that format. Returns 0, or -1 with "FILE:LINE: message". */
int readPublicVectors(const char *path, CheckSet *set, char *error, size_t errorSize);

#endif

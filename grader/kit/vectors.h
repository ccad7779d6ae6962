/*
 * vectors.h - the public checks as a file: cases and expected answers that
 * the student kit carries instead of the oracle and the reference.
 *
 * The grader writes them (from its own generators and oracle, with the
 * public seed), and before writing checks that the reference passes every
 * one of them as the file will store them. The kit reads them back.
 */
#ifndef GRADER_VECTORS_H
#define GRADER_VECTORS_H

#include "check.h"
#include "grade.h"

/* Writes the set to path after grading the reference (in repoRoot/reference) against it. */
int writePublicVectors(const char *path, const CheckSet *set, const GradeOptions *grade, const char *repoRoot,
                       char *error, size_t errorSize);

/* Reads a set written by writePublicVectors. Returns 0, or -1 with "FILE:LINE: message". */
int readPublicVectors(const char *path, CheckSet *set, char *error, size_t errorSize);

#endif

/*
 * publish.h - the public vectors, written by the grader for the student kit.
 */
#ifndef GRADER_PUBLISH_H
#define GRADER_PUBLISH_H

#include "grading/check_set.h"
#include "grading/grading.h"

/* Writes the set to path once the reference (repoRoot/reference) passes it as written. */
int writePublicVectors(const char *path, const CheckSet *set, const GradeOptions *grade, const char *repoRoot,
                       char *error, size_t errorSize);

#endif

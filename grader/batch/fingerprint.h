/*
 * fingerprint.h - what decides that a graded submission is unchanged, so
 * that a rerun of a batch skips it: everything its marks depend on. That is
 * how it is graded (the seed, the stage and parts asked for, the mark
 * scheme's file, whether hidden cases are shown, the checks, and the grader
 * itself: its program, its probes, the skeleton libraries and the kit it
 * builds against) and what the student handed in (the four files, who they
 * are and where the files were found).
 */
#ifndef GRADER_BATCH_FINGERPRINT_H
#define GRADER_BATCH_FINGERPRINT_H

#include <stdint.h>
#include "grading/grading.h"

/* Takes the batch's settings; returns the hash of how every submission is graded. */
uint64_t fingerprintOfGrading(unsigned long long seed, const char *schemePath, int revealHidden, const CheckSet *set,
                              const GradeOptions *grade);

/*
 * Takes that hash and one submission (the folder graded, its id, name and
 * note, each "" when none); writes its fingerprint as 16 hex digits into out.
 * Opens only regular files: a FIFO or device counts by its kind alone.
 */
void fingerprintSubmission(uint64_t grading, const char *source, const char *studentId, const char *studentName,
                           const char *note, char out[17]);

#endif

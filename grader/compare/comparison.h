/*
 * comparison.h - the student's ray caster beside the reference's, in pictures
 * and numbers.
 */
#ifndef GRADER_COMPARE_H
#define GRADER_COMPARE_H

#include "compile/compile.h"

typedef struct {
    const char *dir;          /* the student's files */
    const char *outDir;
    const char *keys;         /* key script, or NULL */
    const char *mapPath;      /* map file, or NULL */
    const char *programDir;   /* where the grader's own files are */
    int parts;                /* PART_1: the reference's renderer draws the student's rays; PART_2: the student's
                                 renderer draws the reference's rays; both: the student's files throughout */
} CompareOptions;

/* Returns 0 when the comparison was written, 2 for a bad key script or map, -1 with a message otherwise. */
int runComparison(const CompareOptions *options, const BuildOptions *build, char *error, size_t errorSize);

/* Writes the reference's runs of the kit's key scripts (stored.h) into folder/NAME/. */
int writeCompareFixtures(const char *folder, const char *programDir, const BuildOptions *build, char *error,
                         size_t errorSize);

#endif

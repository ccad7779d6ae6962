/*
 * similarity.h - build/grade --similarity: which submissions are suspiciously
 * alike, found on the machine (no code leaves it), function by function, on
 * what the students wrote only (corpus.h says what is taken out).
 *
 * Writes OUT/similarity.csv (every pair scoring SIMILARITY_FLOOR or more) and
 * OUT/similarity.html (the pairs from the threshold up, each with the two
 * students' matching functions side by side and the matching lines marked).
 */
#ifndef GRADER_SIMILARITY_H
#define GRADER_SIMILARITY_H

#include <stddef.h>
#include "similarity/thresholds.h"

/* The files it writes into OUT. */
#define SIMILARITY_TABLE_FILE "similarity.csv"
#define SIMILARITY_PAGE_FILE "similarity.html"

typedef struct {
    const char *name;         /* as the reports show it */
    const char *dir;          /* its files */
} SimilaritySubmission;

typedef struct {
    const char *kitDir;       /* the kit's skeleton/; the reference is found beside it */
    const char *outDir;
    double threshold;         /* similarity.html shows the pairs scoring this or more */
    long sourceLimit;         /* a larger file is not compared (the grader's own limit) */
    int quiet;                /* no line on stdout */
} SimilarityOptions;

/* Compares the submissions and writes both files. Returns 0, or -1 with a message. */
int findSimilarities(const SimilaritySubmission *submissions, int count, const SimilarityOptions *options,
                     char *error, size_t errorSize);

/*
 * grade --similarity DIR...: each DIR is one submission when it holds any of
 * the student files at its top, and otherwise a class, whose every folder is
 * one (as --batch takes it). Returns 0, 2 for a DIR that is not a folder,
 * or -1 with a message.
 */
int runSimilarityCommand(const char *const *dirs, int count, const SimilarityOptions *options, char *error,
                         size_t errorSize);

/* Reads a threshold, a number from 0 to 1. Returns 0, or -1. */
int parseSimilarityThreshold(const char *text, double *threshold);

#endif

/*
 * corpus.h - what similarity detection compares: every submission's own
 * functions, each as winnowed fingerprints of its normalised tokens.
 *
 * What a student did not write is taken out first. The kit's base code (the
 * skeleton's student files, with their stubs, and the reference's) gives
 * every k-gram it holds to a base set, and a student's fingerprint in that
 * set counts for nothing; a function left as the skeleton had it is not
 * compared at all; one token-identical to a reference function after
 * normalisation is marked as the reference's and never matched between two
 * students; a function with a provided name (isProvidedName: code 2015-style
 * files carry) is left out.
 */
#ifndef GRADER_SIMILARITY_CORPUS_H
#define GRADER_SIMILARITY_CORPUS_H

#include <stddef.h>
#include <stdint.h>
#include "core/functions.h"
#include "similarity/split.h"
#include "core/text_buffer.h"
#include "similarity/winnow.h"

typedef struct {
    char name[FUNCTION_NAME_LIMIT];
    int submission;
    int file;                 /* its StudentFileId */
    int firstLine, lastLine;  /* from its declaration to its closing brace */
    int isReference;          /* identical to one of the reference's: not compared */
    int tokenCount;
    int *lines;               /* the line of each token, in canonical order (reorder.h) */
    Fingerprint *prints;      /* its winnowed fingerprints, base code taken out */
    int printCount;
    uint64_t *hashes;         /* the distinct hashes of prints, sorted */
    int hashCount;
} CorpusFunction;

typedef struct {
    const char *name;         /* as reports show it */
    const char *dir;
    char *text[STUDENT_FILE_COUNT];
    size_t length[STUDENT_FILE_COUNT];
    int firstFunction, functionCount;
    Text notes;               /* files that were not compared, and why */
} CorpusSubmission;

typedef struct {
    uint64_t *hashes;         /* sorted */
    int count, capacity;
} HashSet;

typedef struct {
    CorpusSubmission *submissions;
    int count, capacity;
    CorpusFunction *functions;
    int functionCount, functionCapacity;
    HashSet base;             /* every k-gram of the kit's base code */
    HashSet skeletonBodies;   /* the whole-body hashes of the skeleton's functions */
    HashSet referenceBodies;  /* ...and of the reference's */
    long sourceLimit;         /* a larger file is not compared */
} Corpus;

/*
 * Reads the kit's base code: kitDir's student files (the skeleton) and those
 * of the reference beside it (kitDir/../reference). A missing folder or file
 * only leaves less to take out.
 */
void loadBaseCode(Corpus *corpus, const char *kitDir);

/* Reads, splits and fingerprints one submission's files. */
void addSubmission(Corpus *corpus, const char *name, const char *dir);


void freeCorpus(Corpus *corpus);

/* TRUE if the sorted set holds the hash. */
int hashSetHas(const HashSet *set, uint64_t hash);

#endif

/*
 * pairs.h - scoring every pair of submissions through an inverted index from
 * fingerprint to the functions that hold it, so that the work grows with the
 * fingerprints two submissions share, never with the number of pairs.
 *
 * A fingerprint found in more than commonLimit submissions (COMMON_FRACTION
 * of the class, and never fewer than COMMON_FLOOR) counts for nothing, as in
 * MOSS: it is a phrase the assignment makes everyone write. So does one found
 * in more than REPEATS_LIMIT functions of one submission: that student's own
 * boilerplate, and (as every function holding it would match every other) the
 * one way a hostile file could make the work grow with the square of its size.
 *
 * Two functions score the fingerprints they share over the smaller one's
 * fingerprints (at least MIN_FUNCTION_PRINTS, so that a function of two
 * fingerprints cannot score 100% by one coincidence). Two submissions are
 * matched function to function (greedily, the best-sharing pair first; any
 * function may match any other, so renamed and moved functions are found);
 * the pairs scoring FUNCTION_MATCH_FLOOR or more are their matching
 * functions. The pair's score is the larger of
 *   - the share of the smaller submission's fingerprints that its matching
 *     functions hold (at least MIN_SUBMISSION_PRINTS): a whole copy, and
 *   - the best matching function's score, when that function shares at least
 *     MIN_FUNCTION_EVIDENCE fingerprints: one substantial function copied.
 */
#ifndef GRADER_SIMILARITY_PAIRS_H
#define GRADER_SIMILARITY_PAIRS_H

#include "similarity/corpus.h"
#include "similarity/thresholds.h"

#define COMMON_FRACTION 0.10
#define COMMON_FLOOR 5
#define REPEATS_LIMIT 4
#define MIN_FUNCTION_PRINTS 6
#define MIN_SUBMISSION_PRINTS 20
#define MIN_FUNCTION_EVIDENCE 12
#define FUNCTION_MATCH_FLOOR 0.5

typedef struct {
    int f, g;           /* the functions (corpus indices): f of the pair's first submission, g of its second */
    int shared;         /* fingerprints both hold that count */
    double score;
} FunctionMatch;

typedef struct {
    int a, b;           /* the submissions, a < b */
    double score;
    int shared;         /* fingerprints their matching functions share */
    FunctionMatch *matches;   /* best first */
    int matchCount;
} PairScore;

typedef struct {
    PairScore *pairs;   /* every pair scoring SIMILARITY_FLOOR or more, best first */
    int count;
    long long comparedPairs;
    int commonLimit;
    int commonPrints;   /* distinct fingerprints left out as common */
    int *functionPrints;    /* per function: its fingerprints that count */
    int *submissionPrints;  /* per submission: the sum over its functions */
    uint64_t *commonHashes; /* sorted; for marking lines */
} PairTable;

/* Scores the corpus's pairs into table. */
void scorePairs(const Corpus *corpus, PairTable *table);

/* TRUE if the hash was left out as common. */
int isCommonHash(const PairTable *table, uint64_t hash);

void freePairTable(PairTable *table);

#endif

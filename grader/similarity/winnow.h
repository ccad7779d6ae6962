/*
 * winnow.h - fingerprints of a token sequence by winnowing (Schleimer,
 * Wilkerson and Aiken, 2003, the method behind MOSS): hash every run of
 * KGRAM_TOKENS consecutive tokens (a k-gram), then keep, from every window
 * of WINNOW_WINDOW consecutive k-gram hashes, the smallest (the rightmost
 * of equals). Any stretch of at least KGRAM_TOKENS + WINNOW_WINDOW - 1
 * tokens that two sequences share is guaranteed a shared fingerprint, and
 * nothing shorter than KGRAM_TOKENS tokens can make one.
 *
 * Why these sizes: the functions of this assignment are short (a linalg
 * function's body is 15 to 40 tokens, raycast's 100 to 300), so k must stay
 * near one statement for copies of the small functions to leave any
 * fingerprint, and the guarantee (k + w - 1 = 14 tokens) must hold for one
 * copied statement. Measured on generated classes (tests/similarity): every
 * planted copy scores 1.0 for any k from 8 to 12, and unrelated submissions
 * score no higher with k = 10 than with 8, while more of the copies that are
 * hidden under many edits are found (k = 5 or 6 lose planted copies: short
 * k-grams are mostly the kit's own and are taken out with it).
 */
#ifndef GRADER_SIMILARITY_WINNOW_H
#define GRADER_SIMILARITY_WINNOW_H

#include <stdint.h>

#define KGRAM_TOKENS 10
#define WINNOW_WINDOW 5

typedef struct {
    uint64_t hash;
    int at;         /* where its k-gram starts in the sequence */
} Fingerprint;

/* Writes the hash of each k-gram of kinds[0..count) into hashes (room for count). Returns how many: count - k + 1, or 0. */
int kgramHashes(const int *kinds, int count, uint64_t *hashes);

/* Writes the winnowed fingerprints of the hashes into prints (room for count). Returns how many. */
int winnowHashes(const uint64_t *hashes, int count, Fingerprint *prints);

/* A hash of the whole sequence, for telling identical function bodies apart from the rest. */
uint64_t sequenceHash(const int *kinds, int count);

#endif

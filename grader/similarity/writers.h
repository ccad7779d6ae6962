/*
 * writers.h - similarity.csv and similarity.html, from the scored pairs.
 */
#ifndef GRADER_SIMILARITY_WRITERS_H
#define GRADER_SIMILARITY_WRITERS_H

#include <stddef.h>
#include "similarity/pairs.h"
#include "core/text_buffer.h"

/* The most pairs similarity.html shows in full; the rest are in similarity.csv. */
#define HTML_PAIR_LIMIT 200
/* The most matching functions it shows of one pair. */
#define HTML_MATCH_LIMIT 40

/* Appends a pair's matching functions as similarity.csv says them: "raycast~castRay 97%; ...". */
void describeMatches(const Corpus *corpus, const PairScore *pair, Text *out);

/* Writes similarity.csv: a header, then a row per pair (a, b, score, matching functions), best first. */
int writeSimilarityCsv(const Corpus *corpus, const PairTable *table, const char *path, char *error,
                       size_t errorSize);

/* Writes similarity.html: the pairs scoring threshold or more, side by side. */
int writeSimilarityHtml(const Corpus *corpus, const PairTable *table, double threshold, const char *path,
                        char *error, size_t errorSize);

#endif

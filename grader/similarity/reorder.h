/*
 * reorder.h - the order of independent statements, taken away where it is
 * cheap to: inside every block, each run of plain statements (declarations
 * and expressions, no control flow, no return) is sorted by its tokens'
 * kinds, so that swapping two such statements changes nothing that is
 * compared. Control statements, blocks, labels and jumps stay where they
 * are and break runs. Dependencies are not checked: two orders of dependent
 * statements are rarely both what two students wrote, and a detector only
 * needs copies to look alike, not code to stay runnable.
 */
#ifndef GRADER_SIMILARITY_REORDER_H
#define GRADER_SIMILARITY_REORDER_H

#include "similarity/tokens.h"

/*
 * Takes tokens[open..close], a function body from its opening brace to its
 * closing one. Writes the indices of those tokens, in canonical order, into
 * order (room for close - open + 1). Returns how many it wrote.
 */
int canonicalOrder(const Token *tokens, int open, int close, int *order);

#endif

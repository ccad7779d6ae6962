/*
 * thresholds.h - the scores that decide which pairs of submissions are shown
 * (similarity.html) and which are written at all: shared by the command
 * (similarity.h) and the pair scorer (pairs.h), which need not include each other.
 */
#ifndef GRADER_SIMILARITY_THRESHOLDS_H
#define GRADER_SIMILARITY_THRESHOLDS_H

/* The default threshold of similarity.html, from the measurements in handout/instructors.md. */
#define SIMILARITY_THRESHOLD 0.60
#define SIMILARITY_QUOTE(x) #x
#define SIMILARITY_TEXT(x) SIMILARITY_QUOTE(x)
#define SIMILARITY_THRESHOLD_TEXT SIMILARITY_TEXT(SIMILARITY_THRESHOLD)
/* Pairs scoring less are not written at all. */
#define SIMILARITY_FLOOR 0.10
#define SIMILARITY_FLOOR_TEXT SIMILARITY_TEXT(SIMILARITY_FLOOR)

#endif

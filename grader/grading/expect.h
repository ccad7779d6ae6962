/*
 * expect.h - what a correct answer looks like, and how an answer is judged.
 *
 * The oracle (grader) or the stored public vectors (student kit) give, for
 * each case, one or more accepted answers. An answer is a short list of
 * numbers observed in what the student's function returned or changed
 * (its "aspect"), and each accepted answer is a list of intervals, so that
 * tolerances, "any value this large" and "either of two hits" are all the
 * same kind of thing. Known mistakes are answers too, each with the hint a
 * student needs when their result matches it.
 */
#ifndef GRADER_EXPECT_H
#define GRADER_EXPECT_H

#include "core/arena.h"
#include "core/functions.h"
#include "grading/interval.h"
#include "probe/protocol.h"

#define MAX_ACCEPTED 16
#define MAX_MISTAKES 12

typedef enum {
    ASPECT_VECTOR,          /* the returned vector's x, y, z */
    ASPECT_VECTOR_XY,       /* its x and y */
    ASPECT_VECTOR_Z,        /* its z */
    ASPECT_SCALAR,          /* the returned float */
    ASPECT_VECTOR_ARGUMENT, /* matrixVectorMultiply's *v after the call */
    ASPECT_VIEWPLANE_DISTANCE,
    ASPECT_CLOCKWISE,       /* clockwiseRotation, row by row */
    ASPECT_COUNTER_CLOCKWISE,
    ASPECT_PLAYER_DIRECTIONS, /* playerDir x, y, viewplaneDir x, y */
    ASPECT_UNCHANGED_STATE,   /* playerPos x, y and the matrix argument, row by row */
    ASPECT_RAYS,              /* rays[n].vec x, y for every n */
    ASPECT_RAYS_Z,            /* rays[n].vec.z for every n */
    ASPECT_FAR_ALONG_RAY,     /* 1 if finite; cosine to the ray; log10 of the length */
    ASPECT_HIT,               /* the returned ray's vec x, y */
    ASPECT_HIT_TYPE,          /* its intersectionType (0 HORIZONTAL, 1 VERTICAL) */
    ASPECT_WALL_COLUMN,       /* a flat wall column drawn: pixels.h */
    ASPECT_TEXTURED_COLUMN,   /* a textured one: the same values, the wall's read as texel rows */
    ASPECT_COUNT
} Aspect;

typedef struct {
    const char *hint;
    Interval *values;
} Mistake;

/* Everything here stays on the grader's side: the probe is sent a case's input (ProbeCase) alone. */
typedef struct {
    int accepted;                       /* how many accepted answers */
    Interval *answers[MAX_ACCEPTED];    /* each aspectSize(aspect) intervals */
    int mistakeCount;
    Mistake mistakes[MAX_MISTAKES];
    /* A drawing case's colours, which its pixels are read against (pixels.h); unused by the others. */
    uint32_t palette[CANVAS_PALETTE_SIZE];
    /* The known mistake that never returns on this case (a loop that cannot end here), or NULL: a case that
       times out gets this hint. */
    const char *hangHint;
} Expectation;

/* How many numbers an aspect observes. */
int aspectSize(Aspect aspect);
const char *aspectName(Aspect aspect);
int aspectFromName(const char *name);

/* Fills values (aspectSize numbers) from what a call on input returned, and what came after it (CaseOutcome's
   extra); a drawn column is read against expect's palette. */
void observe(Aspect aspect, const ProbeCase *input, const Expectation *expect, const ProbeResult *result,
             const void *extra, double *values);

/* Returns TRUE when every value lies in its interval (NaN lies in none). */
int valuesFit(const Interval *intervals, const double *values, int count);

/* Returns TRUE when the values fit one of the accepted answers. */
int answerAccepted(const Expectation *expect, Aspect aspect, const double *values);

/* Helpers for writing expectations. */
Interval *newIntervals(Arena *arena, int count);
Interval around(double value, double tolerance);
Interval exactly(double value);
Interval atLeast(double value);
void addAccepted(Expectation *expect, Interval *answer);
void addMistake(Expectation *expect, Interval *values, const char *hint);

/*
 * Describes values for a message: "(1, 2, 1)" for a vector, the matrix row by
 * row, and for the rays only the one at index focus ("rays[12].vec = (...)").
 * The midpoint of each interval describes an expected answer.
 */
void describeValues(Aspect aspect, const double *values, int focus, char *text, size_t size);

/* Describes an accepted answer; parts it leaves free (any number at all) are left out. */
void describeExpected(Aspect aspect, const Interval *intervals, int focus, char *text, size_t size);
void midpoints(const Interval *intervals, int count, double *values);

/*
 * When what an aspect shows at focus is all NaN and the probe fills that
 * global with NaN before the call (rays[]), the hint that the function never
 * set it; NULL otherwise.
 */
const char *unsetGlobalHint(Aspect aspect, const double *values, int focus);

/* The first index where values leave the intervals, grouped as the aspect displays them (for a drawn
   column, the row that misses by the most: pixels.h). */
int firstMisfit(Aspect aspect, const Interval *intervals, const double *values);

#endif

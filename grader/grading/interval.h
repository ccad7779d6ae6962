/*
 * interval.h - the range an observed number may take: what an accepted answer
 * is made of (expect.h) and what a drawn column's rows are judged against
 * (pixels.h). A header of its own, so that those two need not include each other.
 */
#ifndef GRADER_INTERVAL_H
#define GRADER_INTERVAL_H

/* The numbers from low to high, both included; NaN lies in none. */
typedef struct {
    double low, high;
} Interval;

#endif

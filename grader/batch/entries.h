/*
 * entries.h - what batch.c and workers.c share: a submission's entry (where
 * it is, where its reports go, how its grading goes, its marks) and the
 * batch of them.
 */
#ifndef GRADER_BATCH_ENTRIES_H
#define GRADER_BATCH_ENTRIES_H

#include <stdio.h>
#include <sys/types.h>
#include "batch/batch.h"
#include "core/paths.h"
#include "intake/classlayout.h"

typedef enum { ENTRY_PENDING, ENTRY_RUNNING, ENTRY_DONE, ENTRY_UP_TO_DATE, ENTRY_FAILED } EntryState;

typedef struct {
    char *name;
    char source[PATH_LIMIT], out[PATH_LIMIT];
    char studentId[200], studentName[300]; /* from the platform's names or metadata */
    const char *note;                      /* how its files were found, or NULL */
    char problem[300];                     /* why it cannot be graded at all, or "" */
    char fingerprint[17];
    EntryState state;
    pid_t pid;
    double started;
    char status[32];
    double scores[STAGE_COUNT], maxes[STAGE_COUNT], total, max;
    int haveMarks;
} Entry;

typedef struct {
    const BatchOptions *options;
    const CheckSet *set;
    const GradeOptions *grade;
    Entry *entries;
    int count;
    ClassList classList;      /* the whole class, as found */
    char grading[17];         /* fingerprintOfGrading, for batch.txt */
    char classNames[17];      /* classNamesHash of the whole class (shard.h) */
    int parts;                /* the parts graded: marks.csv's columns */
    char mergedClass[PATH_LIMIT];   /* a merge: the class its shards graded */
    int running, finished, upToDate;
    double started;
    int progress;
    char workTemp[PATH_LIMIT];      /* the workers' temporary files (interrupt.h) */
} Batch;

/* The monotonic clock, in seconds. */
double batchClock(void);

/* Prints start, then "what: why" on a line: what a student named shows on the terminal, never acts on it. */
void tellVisibly(FILE *to, const char *start, const char *what, const char *why);

/*
 * Grades every pending entry, jobs at a time, each in a worker of its own,
 * with the progress on a terminal; a worker that fails or takes too long
 * fails its entry alone. On Ctrl-C it stops them all (interrupt.h).
 */
void runWorkers(Batch *batch);

#endif

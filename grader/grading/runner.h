/*
 * runner.h - running a function's cases in a probe, whatever the student's
 * code does: crash, hang, exit, print, or write garbage to the channel.
 *
 * One probe process answers the cases in order. When it dies or stops
 * answering, the case it was on is recorded as such and a new probe carries
 * on from the next case, within limits (a check that keeps crashing or
 * hanging is given up on, and so is a function), so that one bad case costs
 * one case, and a hostile submission still finishes quickly.
 */
#ifndef GRADER_RUNNER_H
#define GRADER_RUNNER_H

#include "grading/check_set.h"
#include "sandbox/sandbox.h"

typedef enum {
    CASE_ANSWERED,
    CASE_CRASHED,    /* the probe died on this case */
    CASE_TIMED_OUT,  /* no answer within the case time limit */
    CASE_NOT_RUN     /* skipped: see the note */
} CaseStatus;

typedef struct {
    CaseStatus status;
    ProbeResult result;
    void *extra;        /* what came after the result (resultExtraBytes): rays[], a column's pixels, or NULL */
    const char *note;   /* why it crashed or was not run */
} CaseOutcome;

/* A stage's budget of processor time, shared by the probes of all its functions. Counting the probes'
   processor time, not the clock's, makes a slow or endless function lose the same cases on a busy
   machine as on an idle one: the same submission and seed, the same marks. */
typedef struct {
    double budget;           /* seconds of processor time the stage's probes may use together */
    double spent;            /* what its finished probes used */
} StageClock;

typedef struct {
    const char *probePath;
    const char *const *libraries;
    int libraryCount;
    const char *workDir;     /* where request files go */
    double caseSeconds;      /* wall time one case may take (default 0.5 s) */
    StageClock *clock;       /* the stage's processor time; its probes add what they use */
    double reserveSeconds;   /* of it, what is kept for the stage's later functions */
    double deadline;         /* absolute time (monotonicSeconds): the backstop on the clock, for probes that
                                wait instead of running; nothing runs past it */
    double stageSeconds;     /* the stage's budget, for the report's words */
    int crashesPerCheck;     /* restarts allowed within one check after crashes (default 5) */
    int timeoutsPerFunction; /* timed-out checks before the function is given up (default 2) */
} RunOptions;

typedef struct {
    int restarts;            /* probes started beyond the first */
    int crashes, timeouts;
    double seconds;
    char loadFailure[PROBE_MESSAGE_LIMIT + 64]; /* set when the code could not be loaded at all */
} RunSummary;

/*
 * Runs every case of the given checks (all of one function) in order, filling
 * outcomes (one per case, in check order). What the child printed is
 * appended to output (capped). Returns 0, or -1 when the grader itself could
 * not run the probe (message in error).
 */
int runFunctionCases(const RunOptions *options, FunctionId function, const Check *const *checks, int checkCount,
                     CaseOutcome *outcomes, Capture *output, RunSummary *summary, Arena *arena, char *error,
                     size_t errorSize);

#endif

/*
 * grading.h - grading one submission: build it, run every check's cases in
 * probes, judge the answers, and add up the marks.
 *
 * The same code serves the instructor's grader (hidden cases from the oracle,
 * one probe per function holding the reference for everything else) and the
 * student kit's self-check (public cases from a file, one probe holding no
 * reference, so that a stage leans on the student's own earlier stages).
 */
#ifndef GRADER_GRADE_H
#define GRADER_GRADE_H

#include <stdint.h>
#include "grading/check_set.h"
#include "core/limits.h"
#include "compile/compile.h"
#include "grading/runner.h"
#include "grading/scheme.h"

/*
 * Each stage has a time budget of its own, so that a function that hangs or
 * floods output costs its own stage's checks only: STAGE_BASE_SECONDS and
 * FUNCTION_SECONDS for each of its functions (core/limits.h; linalg's seven
 * get 2.0 s, setup 0.8 s). While a function runs, FUNCTION_SECONDS are kept
 * back for each of the stage's functions still to run, so that one
 * function's hang costs its own checks and not its neighbours'.
 */
#define STAGE_BASE_SECONDS (STAGE_BASE_MILLISECONDS / 1000.0)
#define FUNCTION_SECONDS (FUNCTION_MILLISECONDS / 1000.0)

typedef struct {
    BuildOptions build;
    const char *probeDir;      /* grader: probes named after the functions; NULL with probePath */
    const char *probePath;     /* the kit: one probe for every function */
    int isolated;              /* TRUE: each function runs against the reference's others (the grader) */
    const MarkScheme *scheme;
    int onlyStage;             /* -1 for all; the others count for nothing (maximum 0). In the self-check
                                  the functions that stage calls run too, unreported, so that "fix X
                                  first" rests on X's own checks */
    int parts;                 /* the parts graded (PART_ flags); 0 means PART_1 */
    double caseSeconds;
} GradeOptions;

typedef struct {
    const Check *check;
    double weight, maxScore, score;
    int total, passedCases;
    int passed;
    int skipped;                /* not run: a dependency failed, or the stage was not asked for */
    int notAsked;               /* not run because only another stage was asked for (--stage): counts for nothing */
    const char *message;        /* for a failed check: input, expected, got, hint */
    const char *studentMessage; /* the same without inputs or answers, for a student when the cases are hidden */
    const char *hint;           /* the hint alone, when one applied */
} CheckResult;

typedef struct {
    double score, maxScore;
    int checkCount;
    CheckResult *checks;
    int passed;                 /* every check passed */
} StageResult;

typedef enum {
    STATUS_GRADED,
    STATUS_NO_FILES,            /* none of the four files was there */
    STATUS_COMPILE_ERROR,       /* a submitted file did not compile, or was refused */
    STATUS_TIMEOUT,             /* some code hung */
    STATUS_CRASHED              /* some code crashed */
} SubmissionStatus;

/* How a function's own checks went, as a whole. */
typedef enum {
    FUNCTION_NOT_RUN,           /* its stage was not asked for, nor needed by the one that was */
    FUNCTION_PASSED,            /* every check passed */
    FUNCTION_FAILED             /* some check failed */
} FunctionVerdict;

typedef struct {
    const char *submission;
    uint64_t seed;
    double score, maxScore;
    StageResult stages[STAGE_COUNT];
    Build build;
    Capture output[FUNCTION_COUNT];  /* what the student's code printed, per function */
    RunSummary runs[FUNCTION_COUNT];
    FunctionVerdict verdicts[FUNCTION_COUNT];
    SubmissionStatus status;
    int onlyStage;                   /* the one stage checked, or -1 */
    /* Set by the caller, for the reports: */
    const char *note;                /* where the files were found when not plainly, or why none was; or NULL */
    const char *studentId, *studentName; /* who the platform says the student is; NULL or "" if unknown */
    int parts;                       /* the parts graded: only their stages are in the result */
    double buildSeconds, runSeconds, totalSeconds;
} GradeResult;

/* The wall time a stage's code may take in all, with the checks of the set. */
double stageBudget(const CheckSet *set, StageId stage);

/* Grades the submission in dir. Returns 0, or -1 with a message when the grader itself failed. */
int gradeSubmission(const char *dir, const CheckSet *set, const GradeOptions *options, uint64_t seed,
                    GradeResult *result, Arena *arena, char *error, size_t errorSize);

void freeGradeResult(GradeResult *result);

const char *statusName(SubmissionStatus status);

/* TRUE when the stage is one the result grades (its part was asked for). */
int stageGraded(const GradeResult *result, int stage);

/* Rounds a mark to hundredths, as every report shows it. */
double roundMarks(double marks);

#endif

/*
 * grade.h - grading one submission: build it, run every check's cases in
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
#include "check.h"
#include "compile.h"
#include "runner.h"
#include "scheme.h"

typedef struct {
    BuildOptions build;
    const char *probeDir;      /* grader: probes named after the functions; NULL with probePath */
    const char *probePath;     /* the kit: one probe for every function */
    int isolated;              /* TRUE: each function runs against the reference's others (the grader) */
    const MarkScheme *scheme;
    int onlyStage;             /* -1 for all */
    int parts;                 /* the parts graded (PART_ flags); 0 means PART_1 */
    double caseSeconds;
    double submissionSeconds;  /* wall time budget for running one submission's code */
} GradeOptions;

typedef struct {
    const Check *check;
    double weight, maxScore, score;
    int total, passedCases;
    int passed;
    int skipped;                /* not run: a dependency failed, or the stage was not asked for */
    const char *message;        /* for a failed check: input, expected, got, hint */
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

typedef struct {
    const char *submission;
    uint64_t seed;
    double score, maxScore;
    StageResult stages[STAGE_COUNT];
    Build build;
    Capture output[FUNCTION_COUNT];  /* what the student's code printed, per function */
    RunSummary runs[FUNCTION_COUNT];
    SubmissionStatus status;
    int onlyStage;                   /* the one stage checked, or -1 */
    int parts;                       /* the parts graded: only their stages are in the result */
    double buildSeconds, runSeconds, totalSeconds;
} GradeResult;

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

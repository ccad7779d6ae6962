/*
 * together.h - the student's own functions run together.
 *
 * The grader marks each function against the reference's versions of all
 * the others, so that a bug costs marks in its own stage only. That alone
 * would give full marks to functions that only call each other:
 * homogeneousVectorScale calling matrixVectorMultiply, which multiplies by
 * calling homogeneousVectorScale, is right against the reference's other
 * one each time, and endless in the student's own program.
 *
 * So the call graph is read from the student's objects (their relocations:
 * objectfile.h), and each graded function on a cycle with another graded
 * function, in any stage, is called once more on its first case in a probe
 * that holds none of the reference, where every call reaches the student's
 * own code. One that does not finish there (endless recursion overflows the
 * stack; or it hangs), or that finishes with a wrong answer (code that
 * catches its own stack overflow, or tells the two probes apart, gains
 * nothing), loses its marks, with a hint naming the functions that call
 * each other. A function on no such cycle is never run this way, so a
 * neighbour's bug still costs the neighbour's stage only, and a right cycle
 * that ends (recursion with a base case) costs nothing.
 */
#ifndef GRADER_TOGETHER_H
#define GRADER_TOGETHER_H

#include "compile/compile.h"
#include "grading/check_set.h"
#include "grading/runner.h"

/* The wall time the calls together may take in all, per submission, at most: they spend what the stages
   left of their budgets, so that a grade stays within the build's and the stages' budgets (core/limits.h). */
#define TOGETHER_SECONDS 1.5
/* The probe beside the grader's per-function ones that holds none of the reference (the Makefile builds it). */
#define TOGETHER_PROBE_NAME "together"

typedef struct {
    int onCycle[FUNCTION_COUNT];     /* TRUE: on a call cycle with another graded function */
    unsigned long partners[FUNCTION_COUNT]; /* bit per FunctionId on that cycle with it */
    int endless[FUNCTION_COUNT];     /* TRUE: on such a cycle, and the call did not finish */
    int wrong[FUNCTION_COUNT];       /* TRUE: on such a cycle, and the call finished with a wrong answer */
    const char *hint[FUNCTION_COUNT]; /* for each endless or wrong one: which functions call each other */
} TogetherVerdict;

/*
 * Finds the graded functions of the build that are on call cycles with
 * other graded functions (those with a build problem, or with no check in
 * the set, left out), and fills *verdict. Returns how many there are.
 */
int findCallCycles(const Build *build, const CheckSet *set, TogetherVerdict *verdict, Arena *arena);

/*
 * Calls each function findCallCycles found, on its first case, in the
 * probe at probePath (one holding no reference), within TOGETHER_SECONDS and
 * secondsLeft, and judges the answer; sets verdict->endless, ->wrong and
 * ->hint (one not run for want of time counts as endless).
 * What the code printed goes to the function's output. The verdict is the
 * checks' to carry: a crash here is not one of the function's own cases, so
 * it leaves the submission's status as it is. Returns 0, or -1 when the
 * grader itself could not run the probe.
 */
int runCyclesTogether(const char *probePath, const Build *build, const CheckSet *set, double caseSeconds,
                      double secondsLeft, TogetherVerdict *verdict, Capture *outputs, Arena *arena, char *error,
                      size_t errorSize);

#endif

/*
 * check_set.h - a check: one named thing a student function must do, with the
 * cases that test it. The grader makes checks from its seeded generators and
 * oracle (grader/checks); the student kit reads the public ones from a file
 * (grader/kit). Both judge answers the same way (expect.h).
 */
#ifndef GRADER_CHECK_H
#define GRADER_CHECK_H

#include "core/arena.h"
#include "grading/expect.h"
#include "core/functions.h"
#include "probe/protocol.h"

typedef struct {
    ProbeCase input;
    Expectation expect;
    const char *description; /* the input in words: "v1 = (1, 2, 1), v2 = (3, 4, 1)" */
} TestCase;

/*
 * Whether a student may see a check's cases: the public vectors' are in the
 * student kit already; those drawn from the instructor's seed are hidden, so
 * a student's report gives their check's name, marks and hint, not their
 * inputs and answers. Hidden is the default (zero): only the code that makes
 * public cases says so.
 */
typedef enum { CASES_HIDDEN, CASES_PUBLIC } CaseVisibility;

typedef struct {
    const char *id;          /* stable and unique: "linalg.dot.ignores-z"; the mark scheme names checks by it */
    const char *name;        /* what it checks, as the report says it */
    FunctionId function;
    Aspect aspect;
    double weight;           /* relative to the other checks of its stage */
    const char *dependsOn;   /* a check of the same function that must pass first, or NULL */
    const char *hint;        /* said when a case fails and no known mistake matches; may be NULL */
    int caseCount;
    TestCase *cases;
    CaseVisibility visibility;
} Check;

typedef struct {
    Check *checks;
    int count, capacity;
    Arena *arena;
} CheckSet;

void initCheckSet(CheckSet *set, Arena *arena);
Check *addCheck(CheckSet *set);
const Check *findCheck(const CheckSet *set, const char *id);

/* Fills `into` (initialised) with the checks of `from` whose stages are in the parts (PART_ flags);
   the cases are shared, not copied. */
void keepChecksOfParts(const CheckSet *from, int parts, CheckSet *into);

#endif

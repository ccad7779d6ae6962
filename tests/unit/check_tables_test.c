/*
 * check_tables_test.c - the stages' tables of checks (grader/checks/) are
 * well formed, and checkSpecFault finds each fault a table can have: a
 * misspelt or later dependency, a repeated id, no weight, no public case, a
 * function of another stage, a missing fill.
 *
 * Each check prints "ok ..." or "FAIL ..."; the exit status is the number of
 * failures. Built with the sanitizers by tests/suites/check-tables.sh.
 */
#include <stdio.h>
#include <string.h>
#include "checks/generate.h"

static int failures;

static void check(int passed, const char *what)
{
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    failures += !passed;
}

static void fillNothing(Generator *generator, Check *check)
{
    (void)generator;
    (void)check;
}

/* A small table of two checks; `second` replaces its second entry, whose fault is then asked for. */
static const char *faultOfSecond(CheckSpec second)
{
    CheckSpec specs[2] = {
        {.id = "linalg.dot", .name = "dot", .function = FN_DOT, .aspect = ASPECT_SCALAR, .weight = 1, .cases = 4,
         .publicCases = 2, .fill = fillNothing},
        second,
    };
    StageChecks stage = STAGE_CHECKS(specs);
    return checkSpecFault(&stage, 1);
}

static void expectFault(CheckSpec second, const char *fault, const char *what)
{
    const char *found = faultOfSecond(second);
    check(found && strcmp(found, fault) == 0, what);
    if (found && strcmp(found, fault) != 0)
        printf("    said: %s\n", found);
}

int main(void)
{
    const StageChecks *const *tables = STAGE_TABLES;
    int total = 0, wellFormed = 1, dependencies = 0, stagesInOrder = STAGE_TABLE_COUNT == STAGE_COUNT;
    for (int t = 0; t < STAGE_TABLE_COUNT; t++) {
        stagesInOrder &= (int)STUDENT_FUNCTIONS[tables[t]->specs[0].function].stage == t;
        for (int at = 0; at < tables[t]->count; at++) {
            const char *fault = checkSpecFault(tables[t], at);
            if (fault) {
                printf("    %s %s\n", tables[t]->specs[at].id, fault);
                wellFormed = 0;
            }
            dependencies += tables[t]->specs[at].dependsOn != NULL;
        }
        total += tables[t]->count;
    }
    check(stagesInOrder, "there is one table for each stage, in the stages' order");
    check(wellFormed, "every entry of every stage's table is well formed");
    check(dependencies > 10, "the tables' dependencies were among what was checked");

    /* The grader makes exactly the tables' checks, in their order, in the kit's set and its own. */
    for (int publicOnly = 0; publicOnly <= 1; publicOnly++) {
        Arena arena = {0};
        CheckSet set;
        initCheckSet(&set, &arena);
        generateChecks(&set, 1, publicOnly, PARTS_ALL);
        int inOrder = set.count == total, at = 0;
        for (int t = 0; t < STAGE_TABLE_COUNT && inOrder; t++)
            for (int i = 0; i < tables[t]->count && inOrder; i++, at++)
                inOrder = strcmp(set.checks[at].id, tables[t]->specs[i].id) == 0 &&
                          set.checks[at].caseCount ==
                              (publicOnly ? tables[t]->specs[i].publicCases : tables[t]->specs[i].cases);
        check(inOrder, publicOnly ? "the kit's set has every table's checks in order, with their public cases"
                                  : "the grader's set has every table's checks in order, with their cases");
        arenaFree(&arena);
    }

    CheckSpec good = {.id = "linalg.dot.z", .name = "z", .function = FN_DOT, .aspect = ASPECT_SCALAR, .weight = 0.5,
                      .dependsOn = "linalg.dot", .cases = 3, .publicCases = 1, .fill = fillNothing};
    check(faultOfSecond(good) == NULL, "a check depending on an earlier one of its stage is well formed");

    CheckSpec bad = good;
    bad.dependsOn = "linalg.dott";
    expectFault(bad, "depends on no earlier check of its stage", "a misspelt dependency is found");
    bad.dependsOn = "linalg.dot.z";
    expectFault(bad, "depends on no earlier check of its stage", "a check depending on itself is found");
    bad = good;
    bad.id = "linalg.dot";
    bad.dependsOn = NULL;
    expectFault(bad, "repeats an earlier check's id", "a repeated id is found");
    bad = good;
    bad.weight = 0;
    expectFault(bad, "has no weight", "a check of no weight is found");
    bad = good;
    bad.publicCases = 0;
    expectFault(bad, "needs from 1 to .cases public cases", "a check with no public case is found");
    bad.publicCases = 4;
    expectFault(bad, "needs from 1 to .cases public cases", "more public cases than cases is found");
    bad = good;
    bad.function = FN_RAYCAST;
    expectFault(bad, "tests a function of another stage", "a check of another stage's function is found");
    bad = good;
    bad.fill = NULL;
    expectFault(bad, "needs an id, a name and a fill", "a check with no fill is found");

    printf("%d failed\n", failures);
    return failures;
}

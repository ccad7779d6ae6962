/*
 * setup.c - the checks of stage 2: setupRaycaster's three values.
 *
 * setupRaycaster reads no variable, only constants, so one call says it all,
 * from the globals as the program starts (startOfProgramGlobals).
 */
#include <math.h>
#include "checks/generate.h"

#define DEGREES (M_PI / 180)

static Interval *matrixAnswer(Arena *arena, const double m[3][3])
{
    Interval *answer = newIntervals(arena, 9);
    for (int i = 0; i < 9; i++)
        answer[i] = around(m[i / 3][i % 3], 2e-6);
    return answer;
}

/* One case: the call at the start of the program. */
static TestCase *setupCase(Generator *g, const char *id, const char *name, Aspect aspect, const char *hint)
{
    Check *check = beginCheck(g, id, name, FN_SETUP, aspect, 1, NULL, hint, 1, 1);
    TestCase *test = &check->cases[0];
    baseCase(&test->input);
    startOfProgramGlobals(&test->input);
    test->description = "a call to setupRaycaster() as the program starts (distFromViewplane 1, both matrices "
                        "the identity)";
    return test;
}

static void addRotationMatrixCheck(Generator *g, const char *id, const char *name, Aspect aspect, int clockwise)
{
    Arena *arena = g->set->arena;
    TestCase *test = setupCase(g, id, name, aspect,
                               clockwise ? "clockwiseRotation is {{c, s, 0}, {-s, c, 0}, {0, 0, 1}} with "
                                           "c = cos(PLAYER_ROT_SPEED), s = sin(PLAYER_ROT_SPEED)"
                                         : "counterClockwiseRotation is {{c, -s, 0}, {s, c, 0}, {0, 0, 1}} "
                                           "with c = cos(PLAYER_ROT_SPEED), s = sin(PLAYER_ROT_SPEED)");
    double m[3][3];
    oracleRotation(3 * DEGREES, clockwise, m);
    addAccepted(&test->expect, matrixAnswer(arena, m));
    oracleRotation(3 * DEGREES, !clockwise, m);
    addMistake(&test->expect, matrixAnswer(arena, m),
               "clockwiseRotation and counterClockwiseRotation are swapped: the clockwise one has +s "
               "in the top row (the names follow y-up mathematics)");
    oracleRotation(3, clockwise, m);
    addMistake(&test->expect, matrixAnswer(arena, m),
               "cos and sin take radians: use PLAYER_ROT_SPEED (3 degrees in radians), not the number 3");
    oracleRotation(3, !clockwise, m);
    addMistake(&test->expect, matrixAnswer(arena, m),
               "cos and sin take radians (use PLAYER_ROT_SPEED, not 3), and the two matrices are swapped");
    oracleRotation(3 * DEGREES * DEGREES, clockwise, m);
    addMistake(&test->expect, matrixAnswer(arena, m),
               "PLAYER_ROT_SPEED is already in radians: it was converted a second time");
    oracleRotation(0, clockwise, m);
    addMistake(&test->expect, matrixAnswer(arena, m),
               clockwise ? "clockwiseRotation was not filled: it is still the identity it starts as, and "
                           "setupRaycaster must fill it"
                         : "counterClockwiseRotation was not filled: it is still the identity it starts as, and "
                           "setupRaycaster must fill it");
}

void addSetupChecks(Generator *g)
{
    Arena *arena = g->set->arena;
    TestCase *test = setupCase(g, "setup.distance",
                               "setupRaycaster sets distFromViewplane to (VIEWPLANE_LENGTH / 2) / tan(FOV / 2)",
                               ASPECT_VIEWPLANE_DISTANCE,
                               "half the viewplane is opposite half the field of view: "
                               "(VIEWPLANE_LENGTH / 2) / tan(FOV / 2)");
    Interval *answer = newIntervals(arena, 1);
    double distance = oracleViewplaneDistance();
    answer[0] = around(distance, 1e-5 * distance);
    addAccepted(&test->expect, answer);
    double half = VIEWPLANE_LENGTH / 2.0, fov = M_PI / 3;
    double wrong[] = {half / tan(fov), 2 * half / tan(fov / 2), half / tan(60.0 / 2), half * tan(fov / 2),
                      half / atan(fov / 2), half / sin(fov / 2)};
    const char *hints[] = {"use half the field of view: tan(FOV / 2)",
                           "use half the viewplane: VIEWPLANE_LENGTH / 2",
                           "FOV is already in radians",
                           "divide by tan(FOV / 2), do not multiply",
                           "that is atan: the distance uses tan(FOV / 2)",
                           "that is sin: the distance uses tan(FOV / 2)"};
    Interval *unset = newIntervals(arena, 1);
    unset[0] = around(1.0, 1e-6);
    addMistake(&test->expect, unset, "distFromViewplane was not set: it is still 1, its value when the program "
                                     "starts, and setupRaycaster must set it");
    for (size_t i = 0; i < sizeof wrong / sizeof wrong[0]; i++) {
        Interval *mistake = newIntervals(arena, 1);
        mistake[0] = around(wrong[i], 1e-4 * fabs(wrong[i]));
        addMistake(&test->expect, mistake, hints[i]);
    }
    addRotationMatrixCheck(g, "setup.clockwise", "setupRaycaster fills clockwiseRotation", ASPECT_CLOCKWISE, 1);
    addRotationMatrixCheck(g, "setup.counter-clockwise", "setupRaycaster fills counterClockwiseRotation",
                           ASPECT_COUNTER_CLOCKWISE, 0);
}

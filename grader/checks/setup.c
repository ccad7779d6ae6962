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

/* A check's one case: the call at the start of the program. */
static TestCase *setupCase(Check *check)
{
    TestCase *test = &check->cases[0];
    baseCase(&test->input);
    startOfProgramGlobals(&test->input);
    test->description = "a call to setupRaycaster() as the program starts (distFromViewplane 1, both matrices "
                        "the identity)";
    return test;
}

/* Variant: which matrix. */
enum { COUNTER_CLOCKWISE, CLOCKWISE };

static void fillRotationMatrixCase(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    int clockwise = g->variant == CLOCKWISE;
    TestCase *test = setupCase(check);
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

static void fillDistanceCase(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    TestCase *test = setupCase(check);
    Interval *answer = newIntervals(arena, 1);
    double distance = oracleViewplaneDistance();
    answer[0] = around(distance, 1e-5 * distance);
    addAccepted(&test->expect, answer);
    double half = VIEWPLANE_LENGTH / 2.0, fov = M_PI / 3;
    /* tan(30) is half of 60 degrees taken as radians: the number 60 written in, or FOV turned into degrees. */
    double wrong[] = {half / tan(fov), 2 * half / tan(fov / 2), half / tan(60.0 / 2), half * tan(fov / 2),
                      half / atan(fov / 2), half / sin(fov / 2), half / tan(fov * DEGREES / 2)};
    const char *hints[] = {"use half the field of view: tan(FOV / 2)",
                           "use half the viewplane: VIEWPLANE_LENGTH / 2",
                           "tan takes radians, and this is the tangent of 30, half of 60 degrees taken as radians: "
                           "use FOV, which is the field of view in radians already, not the number 60 (nor FOV "
                           "turned into degrees)",
                           "divide by tan(FOV / 2), do not multiply",
                           "that is atan: the distance uses tan(FOV / 2)",
                           "that is sin: the distance uses tan(FOV / 2)",
                           "FOV is already in radians: it was converted a second time (FOV * PI / 180)"};
    Interval *unset = newIntervals(arena, 1);
    unset[0] = around(1.0, 1e-6);
    addMistake(&test->expect, unset, "distFromViewplane was not set: it is still 1, its value when the program "
                                     "starts, and setupRaycaster must set it");
    for (size_t i = 0; i < sizeof wrong / sizeof wrong[0]; i++) {
        Interval *mistake = newIntervals(arena, 1);
        mistake[0] = around(wrong[i], 1e-4 * fabs(wrong[i]));
        addMistake(&test->expect, mistake, hints[i]);
    }
}

static const CheckSpec CHECKS[] = {
    {.id = "setup.distance",
     .name = "setupRaycaster sets distFromViewplane to (VIEWPLANE_LENGTH / 2) / tan(FOV / 2)", .function = FN_SETUP,
     .aspect = ASPECT_VIEWPLANE_DISTANCE, .weight = 1,
     .hint = "half the viewplane is opposite half the field of view: (VIEWPLANE_LENGTH / 2) / tan(FOV / 2)",
     .cases = 1, .publicCases = 1, .fill = fillDistanceCase},
    {.id = "setup.clockwise", .name = "setupRaycaster fills clockwiseRotation", .function = FN_SETUP,
     .aspect = ASPECT_CLOCKWISE, .weight = 1,
     .hint = "clockwiseRotation is {{c, s, 0}, {-s, c, 0}, {0, 0, 1}} with c = cos(PLAYER_ROT_SPEED), "
             "s = sin(PLAYER_ROT_SPEED)",
     .cases = 1, .publicCases = 1, .variant = CLOCKWISE, .fill = fillRotationMatrixCase},
    {.id = "setup.counter-clockwise", .name = "setupRaycaster fills counterClockwiseRotation", .function = FN_SETUP,
     .aspect = ASPECT_COUNTER_CLOCKWISE, .weight = 1,
     .hint = "counterClockwiseRotation is {{c, -s, 0}, {s, c, 0}, {0, 0, 1}} with c = cos(PLAYER_ROT_SPEED), "
             "s = sin(PLAYER_ROT_SPEED)",
     .cases = 1, .publicCases = 1, .variant = COUNTER_CLOCKWISE, .fill = fillRotationMatrixCase},
};

const StageChecks SETUP_CHECKS = STAGE_CHECKS(CHECKS);

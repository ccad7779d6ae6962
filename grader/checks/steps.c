/*
 * steps.c - the checks of stage 5: the four step vectors.
 *
 * Rays point anywhere but near an axis for the main checks; rays exactly
 * along an axis, whose answer MAKE_NONZERO makes huge, and starts exactly on
 * a grid line, where two conventions are equally right, are small checks of
 * their own.
 */
#include <assert.h>
#include <math.h>
#include "checks/generate.h"

/* What sets the four functions apart. */
typedef struct {
    FunctionId function;
    int vertical;                /* crosses vertical lines (x = k * WALL_SIZE) */
    int initial;                 /* from rayStart to the first line, rather than line to line */
} StepFunction;

static const StepFunction STEP_FUNCTIONS[] = {
    {FN_INITIAL_VERTICAL, 1, 1},
    {FN_INITIAL_HORIZONTAL, 0, 1},
    {FN_VERTICAL_STEP, 1, 0},
    {FN_HORIZONTAL_STEP, 0, 0},
};

/* The step function a check tests: every check of this stage tests one of the four. */
static const StepFunction *stepFunction(FunctionId function)
{
    size_t i = 0;
    while (i + 1 < sizeof STEP_FUNCTIONS / sizeof STEP_FUNCTIONS[0] && STEP_FUNCTIONS[i].function != function)
        i++;
    assert(STEP_FUNCTIONS[i].function == function);
    return &STEP_FUNCTIONS[i];
}

/* S: the way across, along the axis the lines cross, signed by the ray (contracts, section 2). */
static double across(const StepFunction *f, Vec2 ray, Vec2 start, int flipSign)
{
    double direction = (f->vertical ? ray.x : ray.y) * (flipSign ? -1 : 1);
    if (!f->initial)
        return direction < 0 ? -WALL_SIZE : WALL_SIZE;
    return oracleAcrossToFirstLine(f->vertical ? start.x : start.y, direction);
}

/* The right answer, from the oracle's statement of the formula. */
static Vec2 expectedStep(const StepFunction *f, Vec2 ray, Vec2 start)
{
    switch (f->function) {
    case FN_INITIAL_VERTICAL: return oracleInitialVerticalStep(ray, start);
    case FN_INITIAL_HORIZONTAL: return oracleInitialHorizontalStep(ray, start);
    case FN_VERTICAL_STEP: return oracleVerticalStep(ray);
    default: return oracleHorizontalStep(ray);
    }
}

static Vec2 acrossVector(const StepFunction *f, double amount)
{
    return f->vertical ? vec2(amount, 0) : vec2(0, amount);
}

static Interval *stepAnswer(Arena *arena, Vec2 step)
{
    Interval *answer = newIntervals(arena, 2);
    double size = vec2Length(step);
    answer[0] = around(step.x, 1e-4 * (fabs(step.x) + 1e-3 * size) + 1e-4);
    answer[1] = around(step.y, 1e-4 * (fabs(step.y) + 1e-3 * size) + 1e-4);
    return answer;
}

static void describeStep(Arena *arena, const StepFunction *f, TestCase *test)
{
    if (f->initial)
        test->description = arenaPrintf(arena, "rayVec = (%.7g, %.7g), rayStart = (%.7g, %.7g)", test->input.v1.x,
                                        test->input.v1.y, test->input.v2.x, test->input.v2.y);
    else
        test->description = arenaPrintf(arena, "rayVec = (%.7g, %.7g)", test->input.v1.x, test->input.v1.y);
}

static void expectStep(Arena *arena, const StepFunction *f, TestCase *test)
{
    Vec2 ray = vec2FromFloat(test->input.v1), start = vec2FromFloat(test->input.v2);
    Vec2 s = acrossVector(f, across(f, ray, start, 0));
    addAccepted(&test->expect, stepAnswer(arena, expectedStep(f, ray, start)));
    /* The specific mistake first: for rays going east it gives the same answer as a swapped sign. */
    if (f->initial) {
        double coordinate = f->vertical ? start.x : start.y;
        double before = floor(coordinate / WALL_SIZE) * WALL_SIZE - coordinate;
        addMistake(&test->expect, stepAnswer(arena, oracleReciprocalProjection(acrossVector(f, before), ray)),
                   arenaPrintf(arena, "a ray going %s first meets %s + WALL_SIZE", f->vertical ? "east" : "south",
                               f->vertical ? "westX" : "northY"));
    }
    /* One text for every case, so that the hint that fits the most failures can be found. */
    addMistake(&test->expect, stepAnswer(arena, oracleReciprocalProjection(acrossVector(f, across(f, ray, start, 1)), ray)),
               !f->initial ? (f->vertical ? "S points the way the ray goes: -WALL_SIZE in x when rayVec.x < 0"
                                          : "S points the way the ray goes: -WALL_SIZE in y when rayVec.y < 0")
               : f->vertical ? "choose S by the sign of rayVec.x: the first line is westX going west (rayVec.x < 0), "
                               "westX + WALL_SIZE going east"
                             : "choose S by the sign of rayVec.y: the first line is northY going north (rayVec.y < 0), "
                               "northY + WALL_SIZE going south");
    addMistake(&test->expect, stepAnswer(arena, oracleProjection(s, ray)), "the step must use the reciprocal projection");
    addMistake(&test->expect, stepAnswer(arena, s),
               arenaPrintf(arena, "S only crosses to the line; stretch it along the ray with "
                                  "homogeneousReciprocalVectorProjection(S, rayVec)"));
}

/* A ray parallel to the lines the function looks for never meets one: a huge vector along the ray. */
static void expectFarAlongRay(Arena *arena, TestCase *test)
{
    Interval *answer = newIntervals(arena, 3);
    answer[0] = exactly(1);
    answer[1] = around(1, 1e-3);
    answer[2] = atLeast(4); /* at least 10^4 long: over ten times the size of the world */
    addAccepted(&test->expect, answer);
}

static void fillStepCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    const StepFunction *f = stepFunction(check->function);
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = randomSlantedRay(&g->random, 0.02, i);
        test->input.v2 = randomOpenPoint(&g->random, test->input.grid, 0.5);
        describeStep(arena, f, test);
        expectStep(arena, f, test);
    }
}

static void fillParallelCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    const StepFunction *f = stepFunction(check->function);
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        double sign = i % 2 ? -1 : 1;
        test->input.v1 = f->vertical ? floatVector(0, sign, 1) : floatVector(sign, 0, 1);
        test->input.v2 = randomOpenPoint(&g->random, test->input.grid, 0.5);
        describeStep(arena, f, test);
        expectFarAlongRay(arena, test);
    }
}

static void fillOnLineCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    const StepFunction *f = stepFunction(check->function);
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = randomSlantedRay(&g->random, 0.05, i);
        Vector3f start = randomOpenPoint(&g->random, test->input.grid, 0.5);
        double line = WALL_SIZE * (double)randomInt(&g->random, 1, 8);
        if (f->vertical)
            start.x = (float)line;
        else
            start.y = (float)line;
        test->input.v2 = start;
        describeStep(arena, f, test);
        /* On the line, "the first line the ray crosses" is that line (distance 0) or the next one:
           the formula gives 0 going west or north and a whole cell going east or south. */
        Vec2 ray = vec2FromFloat(test->input.v1);
        double direction = f->vertical ? ray.x : ray.y;
        addAccepted(&test->expect, stepAnswer(arena, vec2(0, 0)));
        addAccepted(&test->expect,
                    stepAnswer(arena, oracleReciprocalProjection(acrossVector(f, direction < 0 ? -WALL_SIZE : WALL_SIZE), ray)));
    }
}

/* What each function's main check shares: x and y, for slanted rays from random starts. */
#define MAIN_CHECK .aspect = ASPECT_VECTOR_XY, .weight = 1, .cases = 24, .publicCases = 8, .fill = fillStepCases
#define PARALLEL_CHECK(mainId, function_, functionName, lines)                                               \
    {.id = mainId ".parallel",                                                                              \
     .name = functionName " gives a huge, finite vector along a ray parallel to the " lines " lines",         \
     .function = function_, .aspect = ASPECT_FAR_ALONG_RAY, .weight = 0.25, .dependsOn = mainId,              \
     .hint = "the divisor (S . rayVec) is 0 here: divide through MAKE_NONZERO, so that the result is finite "   \
             "and points along the ray",                                                                    \
     .cases = 4, .publicCases = 2, .fill = fillParallelCases}
#define ON_LINE_CHECK(mainId, function_, functionName, lines)                                                \
    {.id = mainId ".on-line", .name = functionName " from a start exactly on a " lines " grid line",           \
     .function = function_, .aspect = ASPECT_VECTOR_XY, .weight = 0.25, .dependsOn = mainId, .cases = 6,       \
     .publicCases = 2, .fill = fillOnLineCases}

static const CheckSpec CHECKS[] = {
    {MAIN_CHECK, .id = "steps.initial-vertical", .function = FN_INITIAL_VERTICAL,
     .name = "findInitialVerticalRayStepVector reaches the first vertical grid line along the ray"},
    PARALLEL_CHECK("steps.initial-vertical", FN_INITIAL_VERTICAL, "findInitialVerticalRayStepVector", "vertical"),
    ON_LINE_CHECK("steps.initial-vertical", FN_INITIAL_VERTICAL, "findInitialVerticalRayStepVector", "vertical"),

    {MAIN_CHECK, .id = "steps.initial-horizontal", .function = FN_INITIAL_HORIZONTAL,
     .name = "findInitialHorizontalRayStepVector reaches the first horizontal grid line along the ray"},
    PARALLEL_CHECK("steps.initial-horizontal", FN_INITIAL_HORIZONTAL, "findInitialHorizontalRayStepVector",
                   "horizontal"),
    ON_LINE_CHECK("steps.initial-horizontal", FN_INITIAL_HORIZONTAL, "findInitialHorizontalRayStepVector",
                  "horizontal"),

    {MAIN_CHECK, .id = "steps.vertical", .function = FN_VERTICAL_STEP,
     .name = "findVerticalRayStepVector steps from one vertical grid line to the next"},
    PARALLEL_CHECK("steps.vertical", FN_VERTICAL_STEP, "findVerticalRayStepVector", "vertical"),

    {MAIN_CHECK, .id = "steps.horizontal", .function = FN_HORIZONTAL_STEP,
     .name = "findHorizontalRayStepVector steps from one horizontal grid line to the next"},
    PARALLEL_CHECK("steps.horizontal", FN_HORIZONTAL_STEP, "findHorizontalRayStepVector", "horizontal"),
};

const StageChecks STEP_CHECKS = STAGE_CHECKS(CHECKS);

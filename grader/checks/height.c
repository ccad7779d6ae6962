/*
 * height.c - the checks of Part 2's stage height: how tall a wall column is
 * (calculateWallColumnHeight) and the distance it is measured at
 * (getUndistortedRayLength), from the oracle's formulas in doubles.
 *
 * The hit vectors are those a cast gives: within the field of view of a
 * camera at any angle, whose playerDir and viewplaneDir are unit and
 * perpendicular, as rotatePlayer keeps them; so both ways of
 * measuring (along playerDir, or the hit less its part along viewplaneDir)
 * are right to within float rounding.
 */
#include <float.h>
#include <math.h>
#include "checks/generate.h"

#define VIEW_HALF_ANGLE (33 * M_PI / 180) /* a little beyond the field of view's 30 degrees either side */

static Interval *scalarAnswer(Arena *arena, double value)
{
    Interval *answer = newIntervals(arena, 1);
    answer[0] = around(value, floatTolerance(fabs(value)));
    return answer;
}

/* A mistake's value, unless it is 0 there: 0 is what the unedited stub returns, which no hint explains. */
static void addScalarMistake(Arena *arena, TestCase *test, double value, const char *hint)
{
    Interval *mistake = scalarAnswer(arena, value);
    if (isfinite(value) && !(mistake[0].low <= 0 && mistake[0].high >= 0))
        addMistake(&test->expect, mistake, hint);
}

/* The mistakes of calculateWallColumnHeight, as the height each would give. */
static void addHeightMistakes(Arena *arena, TestCase *test, double length, double distance, int anyDistance)
{
    addScalarMistake(arena, test, WALL_SIZE / length,
                     "that is WALL_SIZE / rayLength: multiply by distFromViewplane too (similar triangles: "
                     "height / distFromViewplane = WALL_SIZE / rayLength)");
    addScalarMistake(arena, test, distance / length,
                     "that is distFromViewplane / rayLength: the wall is WALL_SIZE tall, so multiply by WALL_SIZE");
    addScalarMistake(arena, test, WALL_SIZE * length / distance,
                     "the ratio is upside down: a farther wall looks shorter, "
                     "WALL_SIZE * distFromViewplane / rayLength");
    addScalarMistake(arena, test, length / (WALL_SIZE * distance),
                     "the ratio is upside down: WALL_SIZE * distFromViewplane / rayLength");
    addScalarMistake(arena, test, WINDOW_HEIGHT * distance / length,
                     "a wall is WALL_SIZE tall in the world, not WINDOW_HEIGHT: "
                     "WALL_SIZE * distFromViewplane / rayLength");
    if (anyDistance)
        addScalarMistake(arena, test, WALL_SIZE * oracleViewplaneDistance() / length,
                         "use the global distFromViewplane (setupRaycaster sets it), not a number of your own");
}

/* Variants: the camera as the start's (distFromViewplane as setupRaycaster sets it, playerDir north), or any. */
enum { START_CAMERA, ANY_CAMERA };

static void fillWallHeightCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    int anyDistance = g->variant == ANY_CAMERA;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        if (anyDistance)
            test->input.distFromViewplane = (float)uniform(&g->random, 50, 2000);
        /* From a wall beside the player to one across the map, and beyond. */
        test->input.s = (float)pow(10, uniform(&g->random, log10(8.0), log10(3000.0)));
        double length = test->input.s, distance = test->input.distFromViewplane;
        test->description = arenaPrintf(arena, "rayLength = %.7g, distFromViewplane = %.7g", length, distance);
        addAccepted(&test->expect, scalarAnswer(arena, oracleWallHeight(length, distance)));
        addHeightMistakes(arena, test, length, distance, anyDistance);
    }
}

/* A length of 0 must not divide by zero: any finite height that fills the screen is right. */
static void fillNearZeroCases(Generator *g, Check *check)
{
    static const float LENGTHS[] = {0.0f, 1e-9f, -1e-9f, 3e-12f};
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.s = LENGTHS[(i + (g->publicOnly ? 1 : 0)) % 4];
        test->description = arenaPrintf(arena, "rayLength = %.7g, distFromViewplane = %.7g (any finite height of at "
                                               "least WINDOW_HEIGHT is right)", test->input.s,
                                        test->input.distFromViewplane);
        Interval *answer = newIntervals(arena, 1);
        answer[0].low = WINDOW_HEIGHT;
        answer[0].high = FLT_MAX;
        addAccepted(&test->expect, answer);
    }
}

/* A camera at `angle` (playerDir), its viewplaneDir a quarter turn to its right, as rotatePlayer keeps them. */
static void setCamera(ProbeCase *input, double angle)
{
    input->playerDir = floatVector(cos(angle), sin(angle), 1);
    input->viewplaneDir = floatVector(-sin(angle), cos(angle), 1);
}

static void fillUndistortedCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    int anyCamera = g->variant == ANY_CAMERA;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        double facing = anyCamera ? uniform(&g->random, 0, 2 * M_PI) : M_PI / 2;
        setCamera(&test->input, facing);
        double angle = facing + (i == 0 ? 0 : uniform(&g->random, -VIEW_HALF_ANGLE, VIEW_HALF_ANGLE));
        double length = pow(10, uniform(&g->random, 1, log10(900.0)));
        test->input.ray.vec = floatVector(length * cos(angle), length * sin(angle), 1);
        test->input.ray.intersectionType = randomInt(&g->random, 0, 1) ? VERTICAL : HORIZONTAL;
        Vec2 hit = vec2FromFloat(test->input.ray.vec), playerDir = vec2FromFloat(test->input.playerDir);
        Vec2 viewplaneDir = vec2FromFloat(test->input.viewplaneDir);
        test->description = arenaPrintf(arena, "ray.vec = (%.7g, %.7g), playerDir = (%.7g, %.7g), viewplaneDir = "
                                               "(%.7g, %.7g)", hit.x, hit.y, playerDir.x, playerDir.y, viewplaneDir.x,
                                        viewplaneDir.y);
        double along = oracleUndistortedLength(hit, playerDir), size = vec2Length(hit);
        Interval *answer = newIntervals(arena, 1);
        answer[0] = around(along, floatTolerance(size));
        addAccepted(&test->expect, answer);
        addScalarMistake(arena, test, size,
                         "that is the ray's own length, |ray.vec|, which bends straight walls (the fisheye effect): "
                         "measure it along playerDir, ray.vec . playerDir");
        addScalarMistake(arena, test, fabs(vec2Dot(hit, viewplaneDir)),
                         "that is the length along viewplaneDir: the distance to the camera plane is along playerDir");
        addScalarMistake(arena, test, along / size,
                         "that is the cosine of the ray's angle: take the dot product with ray.vec itself, "
                         "not with it normalised");
        addScalarMistake(arena, test, size * size / along,
                         "that divides the ray's length by the cosine of its angle: the corrected length is "
                         "shorter, |ray.vec| times the cosine (ray.vec . playerDir)");
        if (anyCamera)
            addScalarMistake(arena, test, fabs(hit.y),
                             "that is the hit's y: playerDir turns with the player, so take the dot product with "
                             "the global playerDir rather than the start's (0, 1)");
    }
}

#define HEIGHT_HINT "by similar triangles, height / distFromViewplane = WALL_SIZE / rayLength"
#define UNDISTORTED_HINT                                                                                     \
    "the distance to measure is along playerDir: ray.vec . playerDir (its length perpendicular to the viewplane)"

static const CheckSpec CHECKS[] = {
    {.id = "height.wall.start-distance",
     .name = "calculateWallColumnHeight is WALL_SIZE * distFromViewplane / rayLength",
     .function = FN_WALL_HEIGHT, .aspect = ASPECT_SCALAR, .weight = 1, .hint = HEIGHT_HINT, .cases = 10,
     .publicCases = 3, .variant = START_CAMERA, .fill = fillWallHeightCases},
    {.id = "height.wall.any-distance",
     .name = "calculateWallColumnHeight uses the global distFromViewplane, whatever it is", .function = FN_WALL_HEIGHT,
     .aspect = ASPECT_SCALAR, .weight = 1, .hint = HEIGHT_HINT, .cases = 8, .publicCases = 2,
     .variant = ANY_CAMERA, .fill = fillWallHeightCases},
    {.id = "height.wall.near-zero", .name = "calculateWallColumnHeight stays finite for a ray of length 0 or nearly 0",
     .function = FN_WALL_HEIGHT, .aspect = ASPECT_SCALAR, .weight = 0.5, .dependsOn = "height.wall.start-distance",
     .hint = "MAKE_NONZERO(rayLength) keeps the division finite: a wall at distance 0 is simply taller than the "
             "screen",
     .cases = 4, .publicCases = 2, .fill = fillNearZeroCases},
    {.id = "height.undistorted.start",
     .name = "getUndistortedRayLength measures a hit along playerDir at the start pose",
     .function = FN_UNDISTORTED_LENGTH, .aspect = ASPECT_SCALAR, .weight = 1, .hint = UNDISTORTED_HINT,
     .cases = 6, .publicCases = 2, .variant = START_CAMERA, .fill = fillUndistortedCases},
    {.id = "height.undistorted.any-camera",
     .name = "getUndistortedRayLength measures along playerDir for a camera turned any way",
     .function = FN_UNDISTORTED_LENGTH, .aspect = ASPECT_SCALAR, .weight = 1.5, .hint = UNDISTORTED_HINT,
     .cases = 10, .publicCases = 3, .variant = ANY_CAMERA, .fill = fillUndistortedCases},
};

const StageChecks HEIGHT_CHECKS = STAGE_CHECKS(CHECKS);

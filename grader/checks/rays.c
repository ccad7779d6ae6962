/*
 * rays.c - the checks of stage 4: initializeRayDirections spreads the rays.
 *
 * The globals are set to any facing and any viewplane distance, so that only
 * code which reads them passes; viewplaneDir is always a quarter turn to the
 * right of playerDir, as the program keeps it (setupPlayer starts it so and
 * rotatePlayer turns both alike): a state the program never reaches, such as
 * viewplaneDir on the other side, is never marked (contracts, section 1).
 * rays[] starts as NaN in the probe, so a ray left unset is seen.
 */
#include <math.h>
#include "checks/generate.h"

typedef enum {
    RAYS_RIGHT,
    RAYS_MIRRORED,
    RAYS_UNNORMALIZED,
    RAYS_UNSCALED,
    RAYS_SWAPPED,
    RAYS_OFF_BY_ONE,
    RAYS_START_VIEWPLANE, /* viewplaneDir taken as the start's (-1, 0), not read */
    RAYS_START_FACING     /* playerDir taken as the start's (0, 1), not read */
} RaySet;

/* The rays a solution (or a known mistake, by `kind`) gives for these globals. */
static Interval *rayAnswer(Arena *arena, const ProbeCase *input, RaySet kind)
{
    Vec2 player = vec2FromFloat(input->playerDir), right = vec2FromFloat(input->viewplaneDir);
    double distance = input->distFromViewplane;
    Interval *answer = newIntervals(arena, 2 * VIEWPLANE_LENGTH);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vec2 ray;
        double tolerance = 1e-5;
        switch (kind) {
        case RAYS_MIRRORED:
            ray = oracleRayDirection(player, right, distance, VIEWPLANE_LENGTH - n);
            break;
        case RAYS_UNNORMALIZED:
            ray = vec2Subtract(vec2Scale(player, distance), vec2Scale(right, VIEWPLANE_LENGTH / 2 - n));
            tolerance = floatTolerance(vec2Length(ray));
            break;
        case RAYS_UNSCALED:
            ray = oracleRayDirection(player, right, 1, n);
            break;
        case RAYS_SWAPPED:
            ray = oracleRayDirection(right, player, distance, n);
            break;
        case RAYS_OFF_BY_ONE:
            ray = oracleRayDirection(player, right, distance, n + 1);
            break;
        case RAYS_START_VIEWPLANE:
            ray = oracleRayDirection(player, vec2(-1, 0), distance, n);
            break;
        case RAYS_START_FACING:
            ray = oracleRayDirection(vec2(0, 1), right, distance, n);
            break;
        default:
            ray = oracleRayDirection(player, right, distance, n);
            break;
        }
        answer[2 * n] = around(ray.x, tolerance);
        answer[2 * n + 1] = around(ray.y, tolerance);
    }
    return answer;
}

/* The kit carries the two commonest mistakes only: each is 1280 numbers a case. */
static void expectRays(Arena *arena, TestCase *test, int publicOnly)
{
    addAccepted(&test->expect, rayAnswer(arena, &test->input, RAYS_RIGHT));
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_MIRRORED),
               "rays are mirrored: check the sign of (VIEWPLANE_LENGTH / 2 - n), and that vn is subtracted from vdd");
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_UNNORMALIZED),
               "normalize each ray: rays[n].vec must be a unit vector");
    if (publicOnly)
        return;
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_UNSCALED),
               "vdd is playerDir scaled by distFromViewplane");
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_SWAPPED),
               "playerDir and viewplaneDir are swapped: vdd runs along playerDir, vn along viewplaneDir");
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_OFF_BY_ONE),
               "the rays are one off: ray n uses (VIEWPLANE_LENGTH / 2 - n), for n from 0 to VIEWPLANE_LENGTH - 1");
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_START_VIEWPLANE),
               "read viewplaneDir: these rays use (-1, 0), the start's, whatever the camera");
    addMistake(&test->expect, rayAnswer(arena, &test->input, RAYS_START_FACING),
               "read playerDir: these rays use (0, 1), the start's, whatever the camera");
}

static void describeGlobals(Arena *arena, TestCase *test)
{
    test->description = arenaPrintf(arena, "playerDir = (%.7g, %.7g), viewplaneDir = (%.7g, %.7g), "
                                           "distFromViewplane = %.7g",
                                    test->input.playerDir.x, test->input.playerDir.y, test->input.viewplaneDir.x,
                                    test->input.viewplaneDir.y, test->input.distFromViewplane);
}

/* A random camera, its viewplaneDir a quarter turn to the right of playerDir. */
static void randomCamera(Random *random, ProbeCase *input)
{
    baseCase(input);
    input->playerDir = randomUnitVector(random);
    input->viewplaneDir = floatVector(-input->playerDir.y, input->playerDir.x, 1);
    input->distFromViewplane = (float)uniform(random, 100, 2000);
}

static void fillStartPoseCase(Generator *g, Check *check)
{
    TestCase *test = &check->cases[0];
    baseCase(&test->input);
    describeGlobals(g->set->arena, test);
    expectRays(g->set->arena, test, g->publicOnly);
}

static void fillRandomCameraCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        randomCamera(&g->random, &test->input);
        describeGlobals(g->set->arena, test);
        expectRays(g->set->arena, test, g->publicOnly);
    }
}

static void fillZCase(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    TestCase *test = &check->cases[0];
    baseCase(&test->input);
    describeGlobals(arena, test);
    Interval *ones = newIntervals(arena, VIEWPLANE_LENGTH);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        ones[n] = exactly(1);
    addAccepted(&test->expect, ones);
}

static const CheckSpec CHECKS[] = {
    {.id = "rayinit.start", .name = "initializeRayDirections spreads the rays at the start pose",
     .function = FN_RAY_DIRECTIONS, .aspect = ASPECT_RAYS, .weight = 1, .cases = 1, .publicCases = 1,
     .fill = fillStartPoseCase},
    {.id = "rayinit.random", .name = "initializeRayDirections follows any camera and viewplane distance",
     .function = FN_RAY_DIRECTIONS, .aspect = ASPECT_RAYS, .weight = 2, .cases = 10, .publicCases = 3,
     .fill = fillRandomCameraCases},
    {.id = "rayinit.z", .name = "initializeRayDirections gives every ray z = 1", .function = FN_RAY_DIRECTIONS,
     .aspect = ASPECT_RAYS_Z, .weight = 0.25, .dependsOn = "rayinit.start",
     .hint = "every ray is a homogeneous vector with z = 1", .cases = 1, .publicCases = 1, .fill = fillZCase},
};

const StageChecks RAY_DIRECTION_CHECKS = STAGE_CHECKS(CHECKS);

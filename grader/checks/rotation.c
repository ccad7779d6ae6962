/*
 * rotation.c - the checks of stage 3: rotatePlayer turns the camera.
 *
 * The matrices are rotations by any angle, either way; the directions are
 * unit vectors at any angle. A student may renormalise after turning, which
 * changes a unit vector by less than the tolerance.
 */
#include <math.h>
#include "checks/generate.h"

static void applyMatrix(const Matrix3f m, Vec2 v, int transposed, Vec2 *out)
{
    double x = v.x, y = v.y;
    if (transposed) {
        out->x = m[0][0] * x + m[1][0] * y + m[2][0];
        out->y = m[0][1] * x + m[1][1] * y + m[2][1];
    } else {
        out->x = m[0][0] * x + m[0][1] * y + m[0][2];
        out->y = m[1][0] * x + m[1][1] * y + m[1][2];
    }
}

/* playerDir then viewplaneDir; NULL leaves a pair unconstrained. */
static Interval *directionsAnswer(Arena *arena, const Vec2 *playerDir, const Vec2 *viewplaneDir, double tolerance)
{
    Interval *answer = newIntervals(arena, 4);
    Interval anything = {-INFINITY, INFINITY};
    answer[0] = playerDir ? around(playerDir->x, tolerance) : anything;
    answer[1] = playerDir ? around(playerDir->y, tolerance) : anything;
    answer[2] = viewplaneDir ? around(viewplaneDir->x, tolerance) : anything;
    answer[3] = viewplaneDir ? around(viewplaneDir->y, tolerance) : anything;
    return answer;
}

/* A random pose and a random rotation matrix. */
static void randomTurn(Random *random, Arena *arena, TestCase *test)
{
    baseCase(&test->input);
    test->input.playerDir = randomUnitVector(random);
    test->input.viewplaneDir = floatVector(-test->input.playerDir.y, test->input.playerDir.x, 1);
    test->input.playerPos = floatVector(uniform(random, 70, 570), uniform(random, 70, 570), 1);
    double angle = uniform(random, -M_PI, M_PI), m[3][3];
    oracleRotation(angle, randomInt(random, 0, 1), m);
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            test->input.m[row][col] = (float)m[row][col];
    Matrix3f *r = &test->input.m;
    test->description = arenaPrintf(
        arena, "playerPos = (%.7g, %.7g), playerDir = (%.7g, %.7g), viewplaneDir = (%.7g, %.7g), "
               "*rotMatrix = {{%.7g, %.7g, 0}, {%.7g, %.7g, 0}, {0, 0, 1}}",
        test->input.playerPos.x, test->input.playerPos.y, test->input.playerDir.x, test->input.playerDir.y,
        test->input.viewplaneDir.x, test->input.viewplaneDir.y, (*r)[0][0], (*r)[0][1], (*r)[1][0], (*r)[1][1]);
}

/* Variant: which direction the check watches. */
enum { TURNS_VIEWPLANE_DIR, TURNS_PLAYER_DIR };

static void fillTurnCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    int forPlayerDir = g->variant == TURNS_PLAYER_DIR;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        randomTurn(&g->random, arena, test);
        Vec2 player = vec2FromFloat(test->input.playerDir), right = vec2FromFloat(test->input.viewplaneDir);
        Vec2 turned, backwards;
        applyMatrix(test->input.m, forPlayerDir ? player : right, 0, &turned);
        applyMatrix(test->input.m, forPlayerDir ? player : right, 1, &backwards);
        const Vec2 *unturned = forPlayerDir ? &player : &right;
        addAccepted(&test->expect, forPlayerDir ? directionsAnswer(arena, &turned, NULL, 1e-5)
                                                : directionsAnswer(arena, NULL, &turned, 1e-5));
        addMistake(&test->expect,
                   forPlayerDir ? directionsAnswer(arena, &backwards, NULL, 1e-5)
                                : directionsAnswer(arena, NULL, &backwards, 1e-5),
                   "that turns the other way (by the transpose): pass rotMatrix to matrixVectorMultiply as it is");
        addMistake(&test->expect,
                   forPlayerDir ? directionsAnswer(arena, unturned, NULL, 1e-6)
                                : directionsAnswer(arena, NULL, unturned, 1e-6),
                   forPlayerDir ? "playerDir did not turn: multiply it by *rotMatrix"
                                : "viewplaneDir did not turn: the viewplane turns with the camera, so "
                                  "multiply it by the same matrix");
    }
}

static void fillUnchangedCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        randomTurn(&g->random, arena, test);
        Interval *answer = newIntervals(arena, 11);
        answer[0] = exactly(test->input.playerPos.x);
        answer[1] = exactly(test->input.playerPos.y);
        for (int k = 0; k < 9; k++)
            answer[2 + k] = exactly(test->input.m[k / 3][k % 3]);
        addAccepted(&test->expect, answer);
        Interval *moved = newIntervals(arena, 11);
        Vec2 position;
        applyMatrix(test->input.m, vec2FromFloat(test->input.playerPos), 0, &position);
        for (int k = 0; k < 11; k++)
            moved[k] = answer[k];
        moved[0] = around(position.x, 1e-3);
        moved[1] = around(position.y, 1e-3);
        addMistake(&test->expect, moved, "playerPos is a position, not a direction: rotatePlayer must not turn it");
    }
}

static void fillFullTurnCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        if (i > 0) {
            test->input.playerDir = randomUnitVector(&g->random);
            test->input.viewplaneDir = floatVector(-test->input.playerDir.y, test->input.playerDir.x, 1);
        }
        for (int k = 0; k < 9; k++)
            test->input.m[k / 3][k % 3] = test->input.clockwiseRotation[k / 3][k % 3];
        test->input.repeat = 120;
        test->description = arenaPrintf(arena, "120 calls rotatePlayer(&m), m a 3 degree turn, from playerDir = "
                                        "(%.7g, %.7g), viewplaneDir = (%.7g, %.7g)",
                                        test->input.playerDir.x, test->input.playerDir.y,
                                        test->input.viewplaneDir.x, test->input.viewplaneDir.y);
        Vec2 player = vec2FromFloat(test->input.playerDir), right = vec2FromFloat(test->input.viewplaneDir);
        addAccepted(&test->expect, directionsAnswer(arena, &player, &right, 2e-3));
    }
}

static const CheckSpec CHECKS[] = {
    {.id = "rotation.player-dir", .name = "rotatePlayer turns playerDir by the matrix", .function = FN_ROTATE,
     .aspect = ASPECT_PLAYER_DIRECTIONS, .weight = 1, .cases = 16, .publicCases = 6, .variant = TURNS_PLAYER_DIR,
     .fill = fillTurnCases},
    {.id = "rotation.viewplane-dir", .name = "rotatePlayer turns viewplaneDir by the same matrix",
     .function = FN_ROTATE, .aspect = ASPECT_PLAYER_DIRECTIONS, .weight = 1, .cases = 16, .publicCases = 6,
     .variant = TURNS_VIEWPLANE_DIR, .fill = fillTurnCases},
    {.id = "rotation.unchanged", .name = "rotatePlayer leaves playerPos and the matrix as they were",
     .function = FN_ROTATE, .aspect = ASPECT_UNCHANGED_STATE, .weight = 0.5, .dependsOn = "rotation.player-dir",
     .hint = "rotatePlayer turns directions only: playerPos and *rotMatrix must not change", .cases = 8,
     .publicCases = 3, .fill = fillUnchangedCases},
    {.id = "rotation.full-turn", .name = "120 turns by clockwiseRotation bring the camera back to its start",
     .function = FN_ROTATE, .aspect = ASPECT_PLAYER_DIRECTIONS, .weight = 0.5, .dependsOn = "rotation.player-dir",
     .cases = 2, .publicCases = 1, .fill = fillFullTurnCases},
};

const StageChecks ROTATION_CHECKS = STAGE_CHECKS(CHECKS);

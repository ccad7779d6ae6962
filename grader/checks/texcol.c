/*
 * texcol.c - the checks of Part 2's stage texcol:
 * getTextureColumnNumberForRay says which texture column a cast ray shows,
 * for hits on every face, seen from either side.
 *
 * The expected column comes from the hit point in doubles (the case's float
 * rayStart plus its float ray.vec): its offset along the face, flipped for
 * faces seen looking west or south. One column either way is right, and a
 * hit within a hair of a cell's corner may count from either end of the face.
 */
#include <math.h>
#include <string.h>
#include "checks/generate.h"

#define CORNER_MARGIN 1e-3 /* an offset this near 0 or WALL_SIZE may be read from either end */
#define LAST_COLUMN (TEXTURE_SIZE - 1)

typedef enum { FACING_EAST, FACING_WEST, FACING_NORTH, FACING_SOUTH } Facing;

static Interval *columnAnswer(Arena *arena, double column)
{
    Interval *answer = newIntervals(arena, 1);
    answer[0].low = fmax(0, column - 1);
    answer[0].high = fmin(LAST_COLUMN, column + 1);
    return answer;
}

/* The column of an offset along a face, counted from the end the contract says (section 2). */
static double columnOf(double offset, int flipped)
{
    double column = floor(offset * TEXTURE_SIZE / WALL_SIZE);
    column = column < 0 ? 0 : column > LAST_COLUMN ? LAST_COLUMN : column;
    return flipped ? LAST_COLUMN - column : column;
}

static void addColumnMistake(Arena *arena, TestCase *test, double column, const char *hint)
{
    if (isfinite(column))
        addMistake(&test->expect, columnAnswer(arena, column), hint);
}

/* Every answer and known mistake for the case's ray, start and type. */
static void expectColumn(Arena *arena, TestCase *test)
{
    const ProbeCase *input = &test->input;
    RayType type = input->ray.intersectionType;
    Vec2 ray = vec2FromFloat(input->ray.vec), start = vec2FromFloat(input->v2);
    Vec2 hit = vec2Add(start, ray);
    double offset = oracleFaceOffset(hit, type);
    int flipped = oracleColumnFlipped(ray, type);
    test->description = arenaPrintf(arena, "rayStart = (%.7g, %.7g), ray.vec = (%.7g, %.7g), %s: the hit point is "
                                           "(%.7g, %.7g)", start.x, start.y, ray.x, ray.y,
                                    type == VERTICAL ? "VERTICAL" : "HORIZONTAL", hit.x, hit.y);
    int corner = offset < CORNER_MARGIN || offset > WALL_SIZE - CORNER_MARGIN;
    if (corner) {
        addAccepted(&test->expect, columnAnswer(arena, 0));
        addAccepted(&test->expect, columnAnswer(arena, LAST_COLUMN));
    } else {
        addAccepted(&test->expect, columnAnswer(arena, columnOf(offset, flipped)));
    }
    addColumnMistake(arena, test, columnOf(offset, !flipped),
                     flipped ? "the column is not flipped: a face seen looking west (a VERTICAL hit with ray.vec.x < 0) "
                               "or south (HORIZONTAL, ray.vec.y > 0) counts from the other end, TEXTURE_SIZE - 1 - column"
                             : "the column is flipped where it should not be: only faces seen looking west (VERTICAL, "
                               "ray.vec.x < 0) or south (HORIZONTAL, ray.vec.y > 0) count from the other end");
    double across = oracleFaceOffset(hit, type == VERTICAL ? HORIZONTAL : VERTICAL);
    const char *axisHint = "that is the offset along the wrong axis: a VERTICAL hit lies on a line x = k * WALL_SIZE, "
                           "so its place along the face is its y (and a HORIZONTAL hit's is its x)";
    if (!corner) {
        addColumnMistake(arena, test, columnOf(across, flipped), axisHint);
        addColumnMistake(arena, test, columnOf(across, !flipped), axisHint);
    }
    double along = type == VERTICAL ? hit.y : hit.x;
    if (along > WALL_SIZE + 1) {
        const char *modHint = "take the hit's offset within its cell, along mod WALL_SIZE (along - floor(along / "
                              "WALL_SIZE) * WALL_SIZE): the face's texture starts again in every cell";
        Interval *raw = newIntervals(arena, 1);
        raw[0] = around(floor(along), 1);
        addMistake(&test->expect, raw, modHint);
        raw = newIntervals(arena, 1);
        raw[0] = around(LAST_COLUMN - floor(along), 1);
        addMistake(&test->expect, raw, modHint);
    }
    if (!corner)
        addColumnMistake(arena, test, columnOf(oracleFaceOffset(ray, type), flipped),
                         "that is the offset of ray.vec alone: the hit point is rayStart + ray.vec");
}

/* A hit on a grid line of the facing's kind, from a random start, like a cast ray's. */
static void facingCase(Random *random, TestCase *test, Facing facing)
{
    baseCase(&test->input);
    int vertical = facing == FACING_EAST || facing == FACING_WEST;
    int forward = facing == FACING_EAST || facing == FACING_SOUTH; /* towards larger x or y */
    double across, line, along;
    do {
        test->input.v2 = floatVector(uniform(random, 70, WORLD_PIXEL_WIDTH - 70),
                                     uniform(random, 70, WORLD_PIXEL_HEIGHT - 70), 1);
        across = vertical ? test->input.v2.x : test->input.v2.y;
        line = WALL_SIZE * randomInt(random, 1, WORLD_GRID_COLUMNS - 1);
        along = uniform(random, WALL_SIZE, WORLD_PIXEL_HEIGHT - WALL_SIZE);
    } while (forward ? line < across + 2 : line > across - 2);
    Vec2 hit = vertical ? vec2(line, along) : vec2(along, line);
    test->input.ray.vec = floatVector(hit.x - test->input.v2.x, hit.y - test->input.v2.y, 1);
    test->input.ray.intersectionType = vertical ? VERTICAL : HORIZONTAL;
    test->input.playerPos = test->input.v2;
}

/* Variant: the Facing. */
static void fillFacingCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++) {
        facingCase(&g->random, &check->cases[i], (Facing)g->variant);
        expectColumn(g->set->arena, &check->cases[i]);
    }
}

/* Rays of a random view cast to their walls by the oracle: what renderProjectedScene gives the function. */
static void fillViewCases(Generator *g, Check *check)
{
    Grid grid;
    randomMap(&g->random, grid);
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        memcpy(test->input.grid, grid, sizeof grid);
        Hit hit;
        Vec2 start, ray;
        WalkRules rules = {0, 0, 0};
        do {
            test->input.v2 = randomOpenPoint(&g->random, grid, PLAYER_SIZE / 2.0);
            start = vec2FromFloat(test->input.v2);
            ray = vec2FromFloat(randomUnitVector(&g->random));
            hit = oracleCast(grid, start, ray, rules);
        } while (!hit.found);
        Vec2 vector = hitVector(start, ray, hit);
        test->input.ray.vec = floatVector(vector.x, vector.y, 1);
        test->input.ray.intersectionType = hit.type;
        test->input.playerPos = test->input.v2;
        expectColumn(g->set->arena, test);
    }
}

/* Hits exactly on a cell's corner, where the face's two ends meet: either end is right. */
static void fillCornerCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v2 = floatVector(uniform(&g->random, 70, WORLD_PIXEL_WIDTH - 70),
                                     uniform(&g->random, 70, WORLD_PIXEL_HEIGHT - 70), 1);
        Vec2 corner = vec2(WALL_SIZE * randomInt(&g->random, 1, WORLD_GRID_COLUMNS - 1),
                           WALL_SIZE * randomInt(&g->random, 1, WORLD_GRID_ROWS - 1));
        test->input.ray.vec = floatVector(corner.x - test->input.v2.x, corner.y - test->input.v2.y, 1);
        test->input.ray.intersectionType = i % 2 ? VERTICAL : HORIZONTAL;
        test->input.playerPos = test->input.v2;
        expectColumn(g->set->arena, test);
    }
}

/* What the four facings' checks share. */
#define FACING_CHECK                                                                                         \
    .function = FN_TEXTURE_COLUMN, .aspect = ASPECT_SCALAR, .weight = 1, .cases = 8, .publicCases = 2,        \
    .hint = "the column is the hit point's offset along the face it hit (y mod WALL_SIZE for a VERTICAL hit, " \
            "x for a HORIZONTAL one), scaled to 0..TEXTURE_SIZE-1",                                           \
    .fill = fillFacingCases

static const CheckSpec CHECKS[] = {
    {FACING_CHECK, .id = "texcol.facing-east", .variant = FACING_EAST,
     .name = "getTextureColumnNumberForRay for a wall's west face, seen looking east"},
    {FACING_CHECK, .id = "texcol.facing-west", .variant = FACING_WEST,
     .name = "getTextureColumnNumberForRay for a wall's east face, seen looking west"},
    {FACING_CHECK, .id = "texcol.facing-north", .variant = FACING_NORTH,
     .name = "getTextureColumnNumberForRay for a wall's south face, seen looking north"},
    {FACING_CHECK, .id = "texcol.facing-south", .variant = FACING_SOUTH,
     .name = "getTextureColumnNumberForRay for a wall's north face, seen looking south"},
    {.id = "texcol.views", .name = "getTextureColumnNumberForRay is right for the rays of random views",
     .function = FN_TEXTURE_COLUMN, .aspect = ASPECT_SCALAR, .weight = 1.5,
     .hint = "the column is the hit point's offset along the face, flipped for faces seen looking west or south",
     .cases = 16, .publicCases = 4, .fill = fillViewCases},
    {.id = "texcol.corners", .name = "getTextureColumnNumberForRay at a cell's exact corner",
     .function = FN_TEXTURE_COLUMN, .aspect = ASPECT_SCALAR, .weight = 0.5, .dependsOn = "texcol.facing-east",
     .hint = "at a corner the offset is 0 (or, after rounding, just under WALL_SIZE): column 0 or TEXTURE_SIZE - 1 "
             "are both right; anything else is not",
     .cases = 4, .publicCases = 1, .fill = fillCornerCases},
};

const StageChecks TEXTURE_COLUMN_CHECKS = STAGE_CHECKS(CHECKS);

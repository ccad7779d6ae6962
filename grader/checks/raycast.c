/*
 * raycast.c - the checks of stage 6: raycast finds the nearest wall.
 *
 * The expected hits come from the oracle's own walk in doubles. Where a ray
 * passes within a hair of a corner or a wall's edge, the turned and shifted
 * casts find every hit a correct float solution may reach, and all of them
 * are accepted, each measured exactly on the case's own ray.
 */
#include <math.h>
#include <string.h>
#include "checks/generate.h"

#define MAX_CANDIDATES MAX_ACCEPTED
#define UNSET_TYPE 7 /* what the ray's intersectionType holds before the call */

static double hitTolerance(Vec2 hit)
{
    return 0.02 + 1e-4 * vec2Length(hit);
}

static Interval *hitAnswer(Arena *arena, Vec2 hit)
{
    Interval *answer = newIntervals(arena, 2);
    answer[0] = around(hit.x, hitTolerance(hit));
    answer[1] = around(hit.y, hitTolerance(hit));
    return answer;
}

static Interval *typeAnswer(Arena *arena, RayType type)
{
    Interval *answer = newIntervals(arena, 1);
    answer[0] = exactly(type);
    return answer;
}

static const char *mapText(Arena *arena, const Grid grid)
{
    char rows[WORLD_GRID_ROWS * (WORLD_GRID_COLUMNS + 3) + 1];
    size_t at = 0;
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int cell = grid[row][col];
            rows[at++] = cell == PLAYER_START_CELL ? 'P' : cell >= 1 && cell <= 4 ? "RGBW"[cell - 1] : '.';
        }
        if (row + 1 < WORLD_GRID_ROWS) {
            memcpy(rows + at, " / ", 3);
            at += 3;
        }
    }
    rows[at] = '\0';
    return arenaStrdup(arena, rows);
}

static void describeCast(Arena *arena, TestCase *test, int defaultMap)
{
    test->description = arenaPrintf(arena, "rayStart = (%.7g, %.7g), ray.vec = (%.7g, %.7g), %s%s",
                                    test->input.v2.x, test->input.v2.y, test->input.ray.vec.x,
                                    test->input.ray.vec.y, defaultMap ? "the default map" : "map rows ",
                                    defaultMap ? "" : mapText(arena, test->input.grid));
}

/* The hit of a known mistake, measured on the case's ray. */
static Vec2 mistakeHit(const ProbeCase *input, WalkRules rules, int longer)
{
    Vec2 start = vec2FromFloat(input->v2), ray = vec2FromFloat(input->ray.vec);
    Hit hit;
    if (longer) {
        Hit vertical = oracleWalk(input->grid, start, ray, VERTICAL, rules);
        Hit horizontal = oracleWalk(input->grid, start, ray, HORIZONTAL, rules);
        if (!vertical.found || !horizontal.found)
            return vec2(NAN, NAN);
        hit = vertical.distance > horizontal.distance ? vertical : horizontal;
    } else {
        hit = oracleCast(input->grid, start, ray, rules);
    }
    return hitVector(start, ray, hit);
}

/*
 * TRUE when a walk of the case's ray leaves the map past its east or south
 * edge before any wall stops it, where the provided lookups give a column of
 * exactly WORLD_GRID_COLUMNS or a row of exactly WORLD_GRID_ROWS: a far bound
 * written tile.x > WORLD_GRID_COLUMNS never stops that walk. A walk parallel
 * to its lines is sent far along the ray by MAKE_NONZERO, so it leaves that
 * way when the ray points east or south.
 */
static int leavesPastFarEdge(const ProbeCase *input)
{
    Vec2 start = vec2FromFloat(input->v2), ray = vec2FromFloat(input->ray.vec);
    WalkRules exact = {0, 0, 0};
    for (int kind = HORIZONTAL; kind <= VERTICAL; kind++) {
        double along = kind == VERTICAL ? ray.x : ray.y, across = kind == VERTICAL ? ray.y : ray.x;
        if (along == 0 && across > 0)
            return 1;
        Hit hit = oracleWalk(input->grid, start, ray, (RayType)kind, exact);
        if (hit.found && (hit.row >= WORLD_GRID_ROWS || hit.col >= WORLD_GRID_COLUMNS))
            return 1;
    }
    return 0;
}

static const char TRANSPOSED_HINT[] = "WORLD_GRID is indexed [row][column]: WORLD_GRID[(int)tile.y][(int)tile.x], "
                                      "not WORLD_GRID[tile.x][tile.y] (tile.x is the column, tile.y the row)";

static void expectHit(Arena *arena, TestCase *test, Aspect aspect)
{
    Vec2 start = vec2FromFloat(test->input.v2), ray = vec2FromFloat(test->input.ray.vec);
    if (leavesPastFarEdge(&test->input))
        test->expect.hangHint = "a walk that never stops: past the map's east or south edge the provided lookups "
                                "give a column of exactly WORLD_GRID_COLUMNS or a row of exactly WORLD_GRID_ROWS, "
                                "which is off the map, so test tile.x >= WORLD_GRID_COLUMNS and "
                                "tile.y >= WORLD_GRID_ROWS (not >)";
    WalkRules exact = {0, 0, 0}, startIsWall = {1, 0, 0}, onePast = {0, 1, 0}, transposed = {0, 0, 1};
    Hit transposedHit = oracleCast(test->input.grid, start, ray, transposed);
    Hit hits[MAX_CANDIDATES];
    int count = oracleCastCandidates(test->input.grid, start, ray, hits, MAX_CANDIDATES);
    int types = 0;
    for (int i = 0; i < count; i++) {
        if (aspect == ASPECT_HIT) {
            addAccepted(&test->expect, hitAnswer(arena, hitVector(start, ray, hits[i])));
        } else if (!(types & (1 << hits[i].type))) {
            types |= 1 << hits[i].type;
            addAccepted(&test->expect, typeAnswer(arena, hits[i].type));
        }
    }
    if (aspect == ASPECT_HIT_TYPE) {
        /* First, so that where both fit every failed case the transposed read's own hint is the one shown. */
        if (transposedHit.found && !(types & (1 << transposedHit.type)))
            addMistake(&test->expect, typeAnswer(arena, transposedHit.type), TRANSPOSED_HINT);
        if (types != 3)
            addMistake(&test->expect, typeAnswer(arena, hits[0].type == VERTICAL ? HORIZONTAL : VERTICAL),
                       "the types are swapped: a hit on a vertical grid line (x = k * WALL_SIZE, found by vray) "
                       "is VERTICAL");
        addMistake(&test->expect, typeAnswer(arena, UNSET_TYPE), "set ray.intersectionType to VERTICAL or HORIZONTAL");
        return;
    }
    addMistake(&test->expect, hitAnswer(arena, hitVector(start, ray, transposedHit)), TRANSPOSED_HINT);
    addMistake(&test->expect, hitAnswer(arena, mistakeHit(&test->input, exact, 1)),
               "that is the farther hit: return the shorter of vray and hray");
    addMistake(&test->expect, hitAnswer(arena, mistakeHit(&test->input, startIsWall, 0)),
               "the P cell (-1) is open floor: only cells of 1 or more are walls");
    addMistake(&test->expect, hitAnswer(arena, mistakeHit(&test->input, onePast, 0)),
               "the hit is one grid line too far: test the cell just beyond each crossing "
               "(getTileCoordinateFor...Ray) before taking another step");
    addMistake(&test->expect, hitAnswer(arena, vec2(0, 0)), "ray.vec must be the vector from rayStart to the hit");
}

static TestCase *castCase(Check *check, int i, const Grid grid, Vector3f start, Vector3f direction)
{
    TestCase *test = &check->cases[i];
    baseCase(&test->input);
    memcpy(test->input.grid, grid, sizeof(Grid));
    test->input.v2 = start;
    test->input.playerPos = start;
    test->input.ray.vec = direction;
    test->input.ray.intersectionType = (RayType)UNSET_TYPE;
    return test;
}

/* A random map, an open start and a ray; the kind of ray is up to the caller. */
static TestCase *randomCastCase(Generator *g, Check *check, int i, Vector3f direction)
{
    Grid grid;
    randomMap(&g->random, grid);
    TestCase *test = castCase(check, i, grid, randomOpenPoint(&g->random, grid, 1), direction);
    describeCast(g->set->arena, test, 0);
    expectHit(g->set->arena, test, check->aspect);
    return test;
}

/* Rays spread across the start pose's view, from the start, in the default map. */
static void fillDefaultMapCases(Generator *g, Check *check)
{
    Grid grid;
    defaultMap(grid);
    Vector3f start = floatVector(2.5 * WALL_SIZE, 2.5 * WALL_SIZE, 1);
    for (int i = 0; i < check->caseCount; i++) {
        int n = i * 16 < VIEWPLANE_LENGTH ? i * 16 : VIEWPLANE_LENGTH - 1;
        Vec2 ray = oracleRayDirection(vec2(0, 1), vec2(-1, 0), oracleViewplaneDistance(), n);
        TestCase *test = castCase(check, i, grid, start, floatVector(ray.x, ray.y, 1));
        describeCast(g->set->arena, test, 1);
        expectHit(g->set->arena, test, ASPECT_HIT);
    }
}

/* Random maps and starts, and a slanted ray. */
static void fillRandomCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++)
        randomCastCase(g, check, i, randomSlantedRay(&g->random, 0.01, i));
}

static void fillAxisCases(Generator *g, Check *check)
{
    static const float AXES[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int i = 0; i < check->caseCount; i++)
        randomCastCase(g, check, i, floatVector(AXES[i % 4][0], AXES[i % 4][1], 1));
}

/* From a cell's centre, so that the ray passes through grid corners exactly. */
static void fillDiagonalCases(Generator *g, Check *check)
{
    float half = (float)sqrt(0.5);
    for (int i = 0; i < check->caseCount; i++) {
        Grid grid;
        randomMap(&g->random, grid);
        Vector3f start = randomOpenPoint(&g->random, grid, 1);
        start.x = (float)((floor(start.x / WALL_SIZE) + 0.5) * WALL_SIZE);
        start.y = (float)((floor(start.y / WALL_SIZE) + 0.5) * WALL_SIZE);
        Vector3f direction = floatVector(i % 2 ? half : -half, i % 4 < 2 ? half : -half, 1);
        TestCase *test = castCase(check, i, grid, start, direction);
        describeCast(g->set->arena, test, 0);
        expectHit(g->set->arena, test, ASPECT_HIT);
    }
}

/* A start exactly on a grid line between two open cells. */
static void fillOnLineCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++) {
        Grid grid;
        int row, col, vertical = i % 2 == 0;
        do {
            randomMap(&g->random, grid);
            row = randomInt(&g->random, 1, WORLD_GRID_ROWS - 2);
            col = randomInt(&g->random, 2, WORLD_GRID_COLUMNS - 2);
            if (!vertical) {
                int swap = row;
                row = col;
                col = swap;
            }
        } while (grid[row][col] >= 1 || (vertical ? grid[row][col - 1] : grid[row - 1][col]) >= 1);
        Vector3f start = vertical ? floatVector(col * WALL_SIZE, (row + uniform(&g->random, 0.2, 0.8)) * WALL_SIZE, 1)
                                  : floatVector((col + uniform(&g->random, 0.2, 0.8)) * WALL_SIZE, row * WALL_SIZE, 1);
        TestCase *test = castCase(check, i, grid, start, randomSlantedRay(&g->random, 0.05, i));
        describeCast(g->set->arena, test, 0);
        expectHit(g->set->arena, test, ASPECT_HIT);
    }
}

/* Rays aimed through the P cell from a cell beside it. */
static void fillStartCellCases(Generator *g, Check *check)
{
    for (int i = 0; i < check->caseCount; i++) {
        Grid grid;
        int pRow = 0, pCol = 0, row, col;
        do {
            randomMap(&g->random, grid);
            for (int r = 0; r < WORLD_GRID_ROWS; r++)
                for (int c = 0; c < WORLD_GRID_COLUMNS; c++)
                    if (grid[r][c] == PLAYER_START_CELL)
                        pRow = r, pCol = c;
            static const int SIDES[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
            int side = randomInt(&g->random, 0, 3);
            row = pRow + SIDES[side][0];
            col = pCol + SIDES[side][1];
        } while (grid[row][col] != EMPTY_CELL);
        Vector3f start = floatVector((col + uniform(&g->random, 0.2, 0.8)) * WALL_SIZE,
                                     (row + uniform(&g->random, 0.2, 0.8)) * WALL_SIZE, 1);
        Vec2 target = vec2((pCol + uniform(&g->random, 0.3, 0.7)) * WALL_SIZE, (pRow + uniform(&g->random, 0.3, 0.7)) * WALL_SIZE);
        Vec2 aim = oracleNormalize(vec2Subtract(target, vec2FromFloat(start)));
        TestCase *test = castCase(check, i, grid, start, floatVector(aim.x, aim.y, 1));
        describeCast(g->set->arena, test, 0);
        expectHit(g->set->arena, test, ASPECT_HIT);
    }
}

static const CheckSpec CHECKS[] = {
    {.id = "raycast.default-map", .name = "raycast finds the walls of the default map from the start",
     .function = FN_RAYCAST, .aspect = ASPECT_HIT, .weight = 1, .cases = 41, .publicCases = 41,
     .fill = fillDefaultMapCases},
    {.id = "raycast.random", .name = "raycast finds the nearest wall in random maps", .function = FN_RAYCAST,
     .aspect = ASPECT_HIT, .weight = 2, .cases = 50, .publicCases = 25, .fill = fillRandomCases},
    {.id = "raycast.type", .name = "raycast reports which kind of grid line it hit", .function = FN_RAYCAST,
     .aspect = ASPECT_HIT_TYPE, .weight = 1, .cases = 40, .publicCases = 12, .fill = fillRandomCases},
    {.id = "raycast.axis", .name = "raycast follows rays along the grid lines (straight north, south, east, west)",
     .function = FN_RAYCAST, .aspect = ASPECT_HIT, .weight = 0.5,
     .hint = "a ray along an axis never crosses the lines parallel to it: that walk must end at once (its first "
             "step is huge, thanks to MAKE_NONZERO) and never index outside WORLD_GRID",
     .cases = 12, .publicCases = 4, .fill = fillAxisCases},
    {.id = "raycast.diagonal", .name = "raycast follows exact diagonals, which pass through grid corners",
     .function = FN_RAYCAST, .aspect = ASPECT_HIT, .weight = 0.5, .cases = 12, .publicCases = 4,
     .fill = fillDiagonalCases},
    {.id = "raycast.on-line", .name = "raycast from a start exactly on a grid line", .function = FN_RAYCAST,
     .aspect = ASPECT_HIT, .weight = 0.25, .cases = 8, .publicCases = 3, .fill = fillOnLineCases},
    {.id = "raycast.start-cell", .name = "raycast sees through the player's start cell (P is not a wall)",
     .function = FN_RAYCAST, .aspect = ASPECT_HIT, .weight = 0.5, .cases = 8, .publicCases = 3,
     .fill = fillStartCellCases},
};

const StageChecks RAYCAST_CHECKS = STAGE_CHECKS(CHECKS);

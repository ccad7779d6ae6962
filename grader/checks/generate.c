/*
 * generate.c - random sources, common inputs, and the list of stages.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "checks/generate.h"

static uint64_t mix(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

uint64_t nextRandom(Random *random)
{
    random->state += 0x9e3779b97f4a7c15ull; /* splitmix64 */
    return mix(random->state);
}

double uniform(Random *random, double low, double high)
{
    return low + (high - low) * ((nextRandom(random) >> 11) * (1.0 / 9007199254740992.0));
}

int randomInt(Random *random, int low, int high)
{
    return low + (int)(nextRandom(random) % (uint64_t)(high - low + 1));
}

static uint64_t hashText(const char *text, uint64_t seed)
{
    uint64_t hash = 1469598103934665603ull ^ mix(seed);
    for (; *text; text++)
        hash = (hash ^ (unsigned char)*text) * 1099511628211ull;
    return hash;
}

Vector3f floatVector(double x, double y, double z)
{
    Vector3f v = {(float)x, (float)y, (float)z};
    return v;
}

Vector3f randomVector(Random *random)
{
    double size = pow(10, uniform(random, -2, 3));
    return floatVector(uniform(random, -size, size), uniform(random, -size, size), 1);
}

Vector3f randomUnitVector(Random *random)
{
    double angle = uniform(random, 0, 2 * M_PI);
    return floatVector(cos(angle), sin(angle), 1);
}

Vector3f randomSlantedRay(Random *random, double margin, int caseIndex)
{
    /* Each pair of cases flips both signs, so that any four in a row go every way. */
    static const int SIGNS[4][2] = {{1, 1}, {-1, -1}, {-1, 1}, {1, -1}};
    Vector3f ray;
    do
        ray = randomUnitVector(random);
    while (fabs(ray.x) < margin || fabs(ray.y) < margin);
    ray.x = SIGNS[caseIndex % 4][0] * fabsf(ray.x);
    ray.y = SIGNS[caseIndex % 4][1] * fabsf(ray.y);
    return ray;
}

void defaultMap(Grid grid)
{
    static const short DEFAULT[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS] = {
        {1, 1, 1, 1, 1, 1, 1, 1, 1, 1}, {1, 0, 0, 0, 0, 0, 0, 0, 0, 2}, {1, 0, -1, 0, 0, 0, 0, 0, 0, 2},
        {1, 0, 0, 0, 0, 0, 0, 0, 0, 2}, {1, 0, 0, 3, 0, 0, 4, 4, 0, 2}, {1, 0, 0, 3, 0, 0, 0, 0, 0, 2},
        {1, 0, 0, 0, 0, 0, 3, 0, 0, 2}, {1, 0, 4, 4, 0, 0, 0, 0, 0, 2}, {1, 0, 0, 0, 0, 0, 0, 0, 0, 2},
        {3, 3, 3, 3, 3, 3, 3, 3, 3, 3},
    };
    memcpy(grid, DEFAULT, sizeof DEFAULT);
}

void randomMap(Random *random, Grid grid)
{
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int border = row == 0 || col == 0 || row == WORLD_GRID_ROWS - 1 || col == WORLD_GRID_COLUMNS - 1;
            grid[row][col] = border || uniform(random, 0, 1) < 0.22 ? (short)randomInt(random, 1, 4) : EMPTY_CELL;
        }
    }
    /* Every colour at least once, and a P in an open interior cell. */
    for (int wall = 1; wall <= 4; wall++)
        grid[0][wall * 2 - 1] = (short)wall;
    int row, col;
    do {
        row = randomInt(random, 1, WORLD_GRID_ROWS - 2);
        col = randomInt(random, 1, WORLD_GRID_COLUMNS - 2);
    } while (grid[row][col] != EMPTY_CELL && uniform(random, 0, 1) < 0.9);
    grid[row][col] = PLAYER_START_CELL;
}

Vector3f randomOpenPoint(Random *random, const Grid grid, double margin)
{
    int row, col;
    do {
        row = randomInt(random, 1, WORLD_GRID_ROWS - 2);
        col = randomInt(random, 1, WORLD_GRID_COLUMNS - 2);
    } while (grid[row][col] >= 1);
    return floatVector(col * WALL_SIZE + uniform(random, margin, WALL_SIZE - margin),
                       row * WALL_SIZE + uniform(random, margin, WALL_SIZE - margin), 1);
}

static void floatRotation(double angle, int clockwise, Matrix3f m)
{
    double exact[3][3];
    oracleRotation(angle, clockwise, exact);
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            m[row][col] = (float)exact[row][col];
}

void baseCase(ProbeCase *input)
{
    memset(input, 0, sizeof *input);
    input->playerPos = floatVector(2.5 * WALL_SIZE, 2.5 * WALL_SIZE, 1);
    input->playerDir = floatVector(0, 1, 1);
    input->viewplaneDir = floatVector(-1, 0, 1);
    input->distFromViewplane = (float)oracleViewplaneDistance();
    floatRotation(3 * M_PI / 180, 1, input->clockwiseRotation);
    floatRotation(3 * M_PI / 180, 0, input->counterClockwiseRotation);
    defaultMap(input->grid);
    input->v1 = input->v2 = floatVector(0, 0, 1);
    for (int i = 0; i < 3; i++)
        input->m[i][i] = 1;
    input->ray.vec = floatVector(0, 0, 1);
    input->ray.intersectionType = HORIZONTAL;
}

void startOfProgramGlobals(ProbeCase *input)
{
    input->distFromViewplane = 1.0f;
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            input->clockwiseRotation[row][col] = input->counterClockwiseRotation[row][col] = row == col;
}

double floatTolerance(double magnitude)
{
    return 2e-5 * magnitude + 1e-6;
}

const char *checkSpecFault(const StageChecks *stage, int at)
{
    const CheckSpec *spec = &stage->specs[at];
    if (!spec->id || !spec->name || !spec->fill)
        return "needs an id, a name and a fill";
    if (!(spec->weight > 0))
        return "has no weight";
    if (spec->publicCases < 1 || spec->publicCases > spec->cases)
        return "needs from 1 to .cases public cases";
    if (STUDENT_FUNCTIONS[spec->function].stage != STUDENT_FUNCTIONS[stage->specs[0].function].stage)
        return "tests a function of another stage";
    int dependencyFound = spec->dependsOn == NULL;
    for (int other = 0; other < at; other++) {
        if (strcmp(stage->specs[other].id, spec->id) == 0)
            return "repeats an earlier check's id";
        dependencyFound |= spec->dependsOn && strcmp(stage->specs[other].id, spec->dependsOn) == 0;
    }
    return dependencyFound ? NULL : "depends on no earlier check of its stage";
}

/*
 * The tables are the program's own text, so a fault in one is the grader's,
 * not a submission's: a misspelt dependsOn would silently drop the
 * dependency, a repeated id would merge two checks in the mark scheme. The
 * grader stops before it marks anything, naming the check.
 */
static void requireWellFormed(const StageChecks *stage, int at)
{
    const char *fault = checkSpecFault(stage, at);
    if (fault) {
        const char *id = stage->specs[at].id;
        fprintf(stderr, "grade: internal error: check %s %s\n", id ? id : "(with no id)", fault);
        abort();
    }
}

/* Adds the check a spec describes and fills its cases, from a random source seeded by the check's id. */
static void addCheckFromSpec(Generator *generator, const CheckSpec *spec)
{
    Check *check = addCheck(generator->set);
    check->id = spec->id;
    check->name = spec->name;
    check->function = spec->function;
    check->aspect = spec->aspect;
    check->weight = spec->weight;
    check->dependsOn = spec->dependsOn;
    check->hint = spec->hint;
    check->caseCount = generator->publicOnly ? spec->publicCases : spec->cases;
    check->visibility = generator->publicOnly ? CASES_PUBLIC : CASES_HIDDEN;
    check->cases = arenaAlloc(generator->set->arena, sizeof(TestCase) * (size_t)(check->caseCount + 1));
    /* The public cases come from a seed of their own, so the kit never shows a hidden case. */
    generator->random.state = hashText(spec->id, generator->seed) ^ (generator->publicOnly ? 0x5eedull : 0);
    generator->variant = spec->variant;
    spec->fill(generator, check);
}

const StageChecks *const STAGE_TABLES[] = {
    &LINALG_CHECKS, &SETUP_CHECKS, &ROTATION_CHECKS, &RAY_DIRECTION_CHECKS, &STEP_CHECKS, &RAYCAST_CHECKS,
    &HEIGHT_CHECKS, &UNTEXTURED_CHECKS, &TEXTURED_CHECKS, &TEXTURE_COLUMN_CHECKS,
};
const int STAGE_TABLE_COUNT = (int)(sizeof STAGE_TABLES / sizeof STAGE_TABLES[0]);

void generateChecks(CheckSet *set, uint64_t seed, int publicOnly, int parts)
{
    Generator generator;
    memset(&generator, 0, sizeof generator);
    generator.set = set;
    generator.seed = seed;
    generator.publicOnly = publicOnly;
    for (int s = 0; s < STAGE_TABLE_COUNT; s++) {
        const StageChecks *stage = STAGE_TABLES[s];
        if (!(STUDENT_FUNCTIONS[stage->specs[0].function].part & parts))
            continue;
        for (int at = 0; at < stage->count; at++) {
            requireWellFormed(stage, at);
            addCheckFromSpec(&generator, &stage->specs[at]);
        }
    }
}

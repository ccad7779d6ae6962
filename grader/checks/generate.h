/*
 * generate.h - making the grader's checks: a seeded random source per check,
 * and the shapes of input (vectors, rays, maps) the stages share.
 *
 * Each check's random source is seeded from the run's seed and the check's
 * id, so that the same seed gives the same cases, and adding a check never
 * changes another's.
 */
#ifndef GRADER_GENERATE_H
#define GRADER_GENERATE_H

#include <stdint.h>
#include "grading/check_set.h"
#include "oracle/oracle.h"
#include "world.h"

typedef struct {
    uint64_t state;
} Random;

typedef struct {
    CheckSet *set;
    uint64_t seed;
    int publicOnly;  /* the student kit's smaller set */
    /* Of the check being filled: */
    Random random;   /* seeded from the run's seed and the check's id */
    int variant;     /* its spec's variant */
} Generator;

/* Fills every case of `check` (its caseCount: the spec's cases, or publicCases for the kit) from the
   generator's random source, which is seeded for the check, and its variant. */
typedef void FillCases(Generator *generator, Check *check);

/*
 * A check as its stage's table lists it. Each stage file ends with one
 * table of these, written with designated initializers (as clox's rules[]
 * and Redis's static_configs[]), so that every check's id, weight and case
 * counts are named where they are set and read in one place. A field left
 * out is zero: no dependency, no hint, variant 0. generateChecks stops the
 * grader on a table that breaks these rules.
 */
typedef struct {
    const char *id;          /* stable and unique: the mark scheme and the kit's vectors name checks by it */
    const char *name;        /* what it checks, as the report says it */
    FunctionId function;
    Aspect aspect;
    double weight;           /* relative to the other checks of its stage; more than 0 */
    const char *dependsOn;   /* the id of an earlier check of the same stage that must pass first, or NULL */
    const char *hint;        /* said when a case fails and no known mistake matches, or NULL */
    int cases;               /* how many cases the grader makes */
    int publicCases;         /* how many the student kit's public set has: 1 to cases */
    int variant;             /* which kind of case, where one fill serves several checks (the file's own enum) */
    FillCases *fill;
} CheckSpec;

/* A stage's table of checks, in report order. */
typedef struct {
    const CheckSpec *specs;
    int count;
} StageChecks;

#define STAGE_CHECKS(specs) {specs, (int)(sizeof specs / sizeof specs[0])}

/* What is wrong with entry `at` of a stage's table, as a phrase ("repeats an earlier check's id"), or NULL:
   it needs an id, a name, a fill, a weight above 0, 1 to cases public cases, a function of the stage of the
   table's first entry, an id no earlier entry has, and a dependsOn that is NULL or an earlier entry's id. */
const char *checkSpecFault(const StageChecks *stage, int at);

uint64_t nextRandom(Random *random);
double uniform(Random *random, double low, double high);
int randomInt(Random *random, int low, int high); /* inclusive */

/* A float vector with z = 1 and components of mixed size (tiny, unit-sized, large). */
Vector3f randomVector(Random *random);
/* A unit vector at a random angle, as a float vector with z = 1. */
Vector3f randomUnitVector(Random *random);
/*
 * A unit ray not close to either axis (|x|, |y| >= margin), for case number
 * caseIndex of a check: the signs of x and y go round all four quadrants with
 * the case number, so that the few public cases of a check meet every sign
 * mistake the hidden ones do, and the self-check and the grader agree on it.
 */
Vector3f randomSlantedRay(Random *random, double margin, int caseIndex);
Vector3f floatVector(double x, double y, double z);

/* A random closed map: walls of all four colours round the border and inside, one P. */
void randomMap(Random *random, Grid grid);
void defaultMap(Grid grid);
/* A point inside an open cell, at least `margin` from its edges. */
Vector3f randomOpenPoint(Random *random, const Grid grid, double margin);

/* The state every case starts from: the default map, the start pose, setupRaycaster's values. */
void baseCase(ProbeCase *input);
/* Fills the globals with NaN, so that one a function should set but does not is seen. */
/*
 * Changes the globals setupRaycaster sets to what they hold when the program
 * starts, before it is called: distFromViewplane 1 and both matrices the
 * identity, as the kit's (and the 2015 kit's) initializers give them. A
 * solution may rely on that (filling only the four entries that differ), and
 * none of these values is a right answer, so a value left unset still fails.
 */
void startOfProgramGlobals(ProbeCase *input);

/* Tolerance of a value whose terms add up, in absolute value, to `magnitude`. */
double floatTolerance(double magnitude);

/* The stages' tables, one in each stage's file. */
extern const StageChecks LINALG_CHECKS, SETUP_CHECKS, ROTATION_CHECKS, RAY_DIRECTION_CHECKS, STEP_CHECKS,
    RAYCAST_CHECKS, HEIGHT_CHECKS, UNTEXTURED_CHECKS, TEXTURED_CHECKS, TEXTURE_COLUMN_CHECKS;

/* All of them, in report order: what generateChecks walks. */
extern const StageChecks *const STAGE_TABLES[];
extern const int STAGE_TABLE_COUNT;

/* Every check of every stage of the parts (PART_ flags), in report order. Each check's cases depend only on
   the seed and its own id, so the checks of one part are the same whether the other's are made or not. */
void generateChecks(CheckSet *set, uint64_t seed, int publicOnly, int parts);

#endif

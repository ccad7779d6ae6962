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
#include "core/check_set.h"
#include "oracle/oracle.h"
#include "world.h"

typedef struct {
    uint64_t state;
} Random;

typedef struct {
    CheckSet *set;
    uint64_t seed;
    int publicOnly;  /* the student kit's smaller set */
    Random random;   /* reseeded by beginCheck */
} Generator;

/* Starts a check: sets its fields, seeds the generator, makes room for its cases. */
Check *beginCheck(Generator *generator, const char *id, const char *name, FunctionId function,
                  Aspect aspect, double weight, const char *dependsOn, const char *hint, int cases,
                  int publicCases);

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

/* The stages. */
void addLinalgChecks(Generator *generator);
void addSetupChecks(Generator *generator);
void addRotationChecks(Generator *generator);
void addRayDirectionChecks(Generator *generator);
void addStepChecks(Generator *generator);
void addRaycastChecks(Generator *generator);
void addHeightChecks(Generator *generator);
void addUntexturedChecks(Generator *generator);
void addTexturedChecks(Generator *generator);
void addTextureColumnChecks(Generator *generator);

/* Every check of every stage of the parts (PART_ flags), in report order. Each check's cases depend only on
   the seed and its own id, so the checks of one part are the same whether the other's are made or not. */
void generateChecks(CheckSet *set, uint64_t seed, int publicOnly, int parts);

#endif

/*
 * oracle.h - the assignment's formulas, worked out again in double precision.
 *
 * Nothing here calls the reference solution: the expected values come from
 * the formulas of handout/contracts.md (section 2) directly, in doubles,
 * from the exact float inputs a case gives the student's code. Each function is short enough to check by eye
 * against the handout.
 */
#ifndef GRADER_ORACLE_H
#define GRADER_ORACLE_H

#include <stdint.h>
#include "373assignment.h"
#include "raycaster.h"

typedef struct {
    double x, y;
} Vec2;

Vec2 vec2(double x, double y);
Vec2 vec2FromFloat(Vector3f v);
Vec2 vec2Add(Vec2 a, Vec2 b);
Vec2 vec2Subtract(Vec2 a, Vec2 b);
Vec2 vec2Scale(Vec2 v, double s);
double vec2Dot(Vec2 a, Vec2 b);
double vec2Length(Vec2 v);

/* The linalg functions as the contract states them, MAKE_NONZERO included. */
double makeNonzero(double value);
Vec2 oracleNormalize(Vec2 v);
Vec2 oracleProjection(Vec2 v1, Vec2 v2);
Vec2 oracleReciprocalProjection(Vec2 v1, Vec2 v2);
void oracleMatrixVector(const double m[3][3], const double v[3], double out[3]);

/* Stage 2. */
double oracleViewplaneDistance(void);
/* clockwise = 1 gives {{c, s, 0}, {-s, c, 0}, {0, 0, 1}}; 0 gives {{c, -s, 0}, {s, c, 0}, {0, 0, 1}}. */
void oracleRotation(double angle, int clockwise, double m[3][3]);

/* Stage 4: the direction of ray n. */
Vec2 oracleRayDirection(Vec2 playerDir, Vec2 viewplaneDir, double distance, int n);

/* Stage 5: S, the way across from a coordinate to the first grid line a ray going `direction` meets. */
double oracleAcrossToFirstLine(double coordinate, double direction);

/* Stage 5: the first crossing and the step, as the contract states them. */
Vec2 oracleInitialVerticalStep(Vec2 ray, Vec2 start);
Vec2 oracleInitialHorizontalStep(Vec2 ray, Vec2 start);
Vec2 oracleVerticalStep(Vec2 ray);
Vec2 oracleHorizontalStep(Vec2 ray);

/* Stage 6. */
typedef short Grid[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];

typedef struct {
    int found;        /* a wall (or the map's edge) stopped the walk */
    double distance;  /* along the unit ray */
    RayType type;
    int row, col;     /* the cell that stopped it */
    int line;         /* the grid line's index: x = line * WALL_SIZE or y = line * WALL_SIZE */
} Hit;

typedef struct {
    int startCellIsWall;  /* a mistake: P (-1) counted as a wall */
    int extraCrossings;   /* a mistake: keep walking this many lines past the wall */
    int transposedGrid;   /* a mistake: the cell (row, col) read as WORLD_GRID[col][row] */
} WalkRules;

/* One walk of the contract's loop: from line to line of one kind until the cell beyond stops it. */
Hit oracleWalk(const Grid grid, Vec2 start, Vec2 ray, RayType kind, WalkRules rules);

/* The nearer of the two walks; on a tie either is right and this gives the vertical one. */
Hit oracleCast(const Grid grid, Vec2 start, Vec2 ray, WalkRules rules);

/* The vector from start along the ray to where it meets the hit's grid line. */
Vec2 hitVector(Vec2 start, Vec2 ray, Hit hit);

/*
 * Every answer a correct float solution may give for this ray: the two
 * walks, each taking both ways wherever it passes within a hair of a corner,
 * and the nearer of each pair (either, where they tie). Returns how many
 * distinct (line kind, line, cell) hits there are, up to capacity.
 */
int oracleCastCandidates(const Grid grid, Vec2 start, Vec2 ray, Hit *hits, int capacity);

/* Part 2, stage height: WALL_SIZE * distFromViewplane / MAKE_NONZERO(rayLength), by similar triangles. */
double oracleWallHeight(double rayLength, double distFromViewplane);
/* The hit vector's length along playerDir: |hit . playerDir|. */
double oracleUndistortedLength(Vec2 hit, Vec2 playerDir);

/* shadeColor as 373gfx.h states it: R, G and B each times the illumination (clamped to 0..1), truncated;
   alpha 0xFF. */
uint32_t oracleShade(uint32_t abgr, double illumination);

/* Part 2, stage textured: the texture row, unrounded, that screen row y shows: (y - top) * TEXTURE_SIZE / length. */
double oracleTextureRow(double y, double top, double length);

/* Part 2, stage texcol: how far along the face it hit the hit point lies, in [0, WALL_SIZE):
   its y within the cell for a VERTICAL hit, its x for a HORIZONTAL one. */
double oracleFaceOffset(Vec2 hitPoint, RayType type);
/* TRUE where the column is counted from the other end: a VERTICAL ray pointing west, a HORIZONTAL one south. */
int oracleColumnFlipped(Vec2 ray, RayType type);

#endif

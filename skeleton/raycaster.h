/*
 * raycaster.h - casting one ray per screen column into the grid (stages 2, 4-6).
 */
#ifndef RAYCASTER_H
#define RAYCASTER_H

#include "373assignment.h"
#include "linalg.h"

/* A small distance, a third of a cell; useful when nudging points off grid lines. */
#define RAY_EPS (WALL_SIZE / 3.0f)

/* Which kind of grid line a ray stopped at: y = k * WALL_SIZE or x = k * WALL_SIZE. */
typedef enum { HORIZONTAL, VERTICAL } RayType;

typedef struct {
    Vector3f vec;             /* before the cast a unit direction; after, the vector to the hit */
    RayType intersectionType; /* set by raycast */
} Ray;

extern Vector3f viewplaneDir;      /* unit vector along the viewplane, to the player's right */
extern float distFromViewplane;    /* camera-to-viewplane distance, from the field of view */
extern Matrix3f counterClockwiseRotation, clockwiseRotation; /* one PLAYER_ROT_SPEED turn */
extern Ray rays[VIEWPLANE_LENGTH]; /* rays[0] is the left screen edge */

/* Provided. */
void updateRaycaster(void); /* initializeRayDirections, then raycast every ray from playerPos */

/*
 * Which map cell lies just beyond a grid-line crossing. The crossing is the
 * point rayStart + rayToCrossing on a vertical line (x = k * WALL_SIZE) or a
 * horizontal one (y = k * WALL_SIZE); rayDir is the ray's direction, which
 * says on which side of the line "beyond" is. *row and *col receive the cell;
 * they may be outside 0..WORLD_GRID_ROWS-1 / 0..WORLD_GRID_COLUMNS-1 when the
 * crossing is off the map, but they are always in -1..WORLD_GRID_ROWS and
 * -1..WORLD_GRID_COLUMNS, whatever the vectors hold (even NaN or huge values).
 */
void getTileCoordinateForVerticalRay(Vector3f rayStart, Vector3f rayToCrossing, Vector3f rayDir,
                                     int *row, int *col);
void getTileCoordinateForHorizontalRay(Vector3f rayStart, Vector3f rayToCrossing, Vector3f rayDir,
                                       int *row, int *col);

/* TRUE when (row, col) is a wall (a value >= 1) or outside the map. */
int tileBlocksRay(int row, int col);

/* Yours (raycaster.c). */
void setupRaycaster(void);                                              /* stage 2 */
void initializeRayDirections(void);                                     /* stage 4 */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart);   /* stage 5 */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart); /* stage 5 */
Vector3f findVerticalRayStepVector(Vector3f rayVec);                    /* stage 5 */
Vector3f findHorizontalRayStepVector(Vector3f rayVec);                  /* stage 5 */
Ray raycast(Ray ray, Vector3f rayStart);                                /* stage 6 */

#endif

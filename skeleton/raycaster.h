/*
 * raycaster.h - casting one ray per screen column into the grid (stages 2, 4-6).
 */
#ifndef RAYCASTER_H
#define RAYCASTER_H

#include "373assignment.h"
#include "linalg.h"

/* A third of a cell: how far the tile lookups nudge a crossing past its grid line. */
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
 * The map cell just beyond the point rayStart + ray, where ray ends on a
 * vertical grid line (x = k * WALL_SIZE): x is the cell's column and y its row
 * (whole numbers; z is 1). "Beyond" is the side the ray travels to. The cell
 * may be off the map (a column < 0 or >= WORLD_GRID_COLUMNS, a row < 0 or
 * >= WORLD_GRID_ROWS): check before you index WORLD_GRID[row][column].
 * Vectors holding NaN, infinities or huge values give a cell off the map.
 */
Vector3f getTileCoordinateForVerticalRay(Vector3f ray, Vector3f rayStart);

/* The same for a ray that ends on a horizontal grid line (y = k * WALL_SIZE). */
Vector3f getTileCoordinateForHorizontalRay(Vector3f ray, Vector3f rayStart);

/* Yours (raycaster.c). */
void setupRaycaster(void);                                              /* stage 2 */
void initializeRayDirections(void);                                     /* stage 4 */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart);   /* stage 5 */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart); /* stage 5 */
Vector3f findVerticalRayStepVector(Vector3f rayVec);                    /* stage 5 */
Vector3f findHorizontalRayStepVector(Vector3f rayVec);                  /* stage 5 */
Ray raycast(Ray ray, Vector3f rayStart);                                /* stage 6 */

#endif

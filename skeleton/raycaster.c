/*
 * raycaster.c - stages 2, 4, 5 and 6: setting up the projection, spreading the
 * rays over the viewplane, and casting each one into the grid.
 *
 * The provided parts (updateRaycaster, getTileCoordinateForVerticalRay and
 * getTileCoordinateForHorizontalRay) are in engine/; the globals are in
 * engine/globals.c. This file holds only yours.
 */
#include "player.h"
#include "raycaster.h"

/*
 * setupRaycaster - stage 2.
 * Takes nothing. Changes distFromViewplane to the distance at which a
 * viewplane VIEWPLANE_LENGTH wide fills the field of view FOV, and fills the two
 * rotation matrices for a turn of PLAYER_ROT_SPEED radians.
 */
void setupRaycaster(void)
{
    /* TODO (stage 2): set distFromViewplane from FOV and VIEWPLANE_LENGTH, then
       fill clockwiseRotation and counterClockwiseRotation from
       c = cos(PLAYER_ROT_SPEED) and s = sin(PLAYER_ROT_SPEED). */
}

/*
 * initializeRayDirections - stage 4.
 * Takes nothing; reads playerDir, viewplaneDir and distFromViewplane. Changes
 * rays[n].vec, for every n, to the unit vector from the camera through the
 * n-th point of the viewplane: normalize(vdd - vn), where vdd reaches the
 * viewplane's centre and vn runs along the viewplane from point n to the centre.
 */
void initializeRayDirections(void)
{
    /* TODO (stage 4): vdd = distFromViewplane * playerDir; for each n,
       vn = (VIEWPLANE_LENGTH / 2 - n) * viewplaneDir and
       rays[n].vec = normalize(vdd - vn). */
}

/*
 * findInitialVerticalRayStepVector - stage 5.
 * Takes a unit ray and the camera position. Returns the vector from the camera
 * along the ray to the first vertical grid line (x = k * WALL_SIZE) it crosses:
 * S_V, the way across to that line, stretched along the ray by the reciprocal
 * projection.
 */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    /* TODO (stage 5): westX is the vertical grid line at or west of the camera.
       S_V runs in x from the camera to the line the ray crosses first (westX, or
       westX + WALL_SIZE when rayVec.x >= 0); stretch it along the ray with
       homogeneousReciprocalVectorProjection. */
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f step = HOMOGENEOUS_V3;
    (void)rayVec;
    (void)westX;
    return step;
}

/*
 * findInitialHorizontalRayStepVector - stage 5.
 * Takes a unit ray and the camera position. Returns the vector from the camera
 * along the ray to the first horizontal grid line (y = k * WALL_SIZE) it
 * crosses, from S_H as above.
 */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    /* TODO (stage 5): as the vertical one, in y, from northY. */
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f step = HOMOGENEOUS_V3;
    (void)rayVec;
    (void)northY;
    return step;
}

/*
 * findVerticalRayStepVector - stage 5.
 * Takes a unit ray. Returns the step along the ray from one vertical grid line
 * to the next: one cell across in x (WALL_SIZE, signed like rayVec.x),
 * stretched along the ray.
 */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    /* TODO (stage 5): S_V is one cell across in x, toward where the ray goes. */
    Vector3f step = HOMOGENEOUS_V3;
    (void)rayVec;
    return step;
}

/*
 * findHorizontalRayStepVector - stage 5.
 * Takes a unit ray. Returns the step along the ray from one horizontal grid
 * line to the next: one cell across in y, stretched along the ray.
 */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    /* TODO (stage 5): S_H is one cell across in y, toward where the ray goes. */
    Vector3f step = HOMOGENEOUS_V3;
    (void)rayVec;
    return step;
}

/*
 * raycast - stage 6.
 * Takes a ray whose vec is a unit direction, and the camera position. Returns
 * the ray with vec set to the vector from rayStart to the nearest wall it hits,
 * and intersectionType VERTICAL if that wall was met on a vertical grid line,
 * HORIZONTAL if on a horizontal one. vray walks from vertical line to vertical
 * line and hray from horizontal to horizontal, each until the cell beyond is a
 * wall or off the map; the shorter of the two is the hit.
 */
Ray raycast(Ray ray, Vector3f rayStart)
{
    /* TODO (stage 6): start vray at the initial vertical step and add the
       vertical step until the cell getTileCoordinateForVerticalRay(vray,
       rayStart) names (x is its column, y its row) is off the map or a wall,
       WORLD_GRID[row][column] >= 1; the same for hray with the horizontal
       functions. Return the ray with the shorter of the two and its
       intersectionType. */
    (void)rayStart;
    return ray;
}

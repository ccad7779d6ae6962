/*
 * raycaster.c - stages 2, 4, 5 and 6: setting up the projection, spreading the
 * rays over the viewplane, and casting each one into the grid.
 *
 * The provided parts (updateRaycaster, getTileCoordinateForVerticalRay,
 * getTileCoordinateForHorizontalRay, tileBlocksRay) are in engine/; the
 * globals are in engine/globals.c. This file holds only yours.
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
    volatile int forever = 1;
    while (forever)
        ;
    /* Half the viewplane is opposite half the field of view in a right triangle. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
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
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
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
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.x = rayVec.x < 0 ? westX - rayStart.x : westX + WALL_SIZE - rayStart.x;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

/*
 * findInitialHorizontalRayStepVector - stage 5.
 * Takes a unit ray and the camera position. Returns the vector from the camera
 * along the ray to the first horizontal grid line (y = k * WALL_SIZE) it
 * crosses, from S_H as above.
 */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.y = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

/*
 * findVerticalRayStepVector - stage 5.
 * Takes a unit ray. Returns the step along the ray from one vertical grid line
 * to the next: one cell across in x (WALL_SIZE, signed like rayVec.x),
 * stretched along the ray.
 */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.x = rayVec.x < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(acrossOneCell, rayVec);
}

/*
 * findHorizontalRayStepVector - stage 5.
 * Takes a unit ray. Returns the step along the ray from one horizontal grid
 * line to the next: one cell across in y, stretched along the ray.
 */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.y = rayVec.y < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(acrossOneCell, rayVec);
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
    int row, col;
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    getTileCoordinateForVerticalRay(rayStart, vray, ray.vec, &row, &col);
    /* A ray crosses at most one vertical line per column before it leaves the map. */
    for (int crossed = 0; crossed <= WORLD_GRID_COLUMNS && !tileBlocksRay(row, col); crossed++) {
        vray = homogeneousVectorAdd(vray, vstep);
        getTileCoordinateForVerticalRay(rayStart, vray, ray.vec, &row, &col);
    }

    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    getTileCoordinateForHorizontalRay(rayStart, hray, ray.vec, &row, &col);
    for (int crossed = 0; crossed <= WORLD_GRID_ROWS && !tileBlocksRay(row, col); crossed++) {
        hray = homogeneousVectorAdd(hray, hstep);
        getTileCoordinateForHorizontalRay(rayStart, hray, ray.vec, &row, &col);
    }

    if (homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray)) {
        ray.vec = vray;
        ray.intersectionType = VERTICAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = HORIZONTAL;
    }
    return ray;
}

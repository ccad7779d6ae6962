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
 * raycast - stage 6, as one digital differential analyser (DDA) walk: the
 * walk moves from cell to cell, always across whichever grid line the ray
 * meets next. tMaxX and tMaxY are the distances along the (unit) ray to the
 * next vertical and the next horizontal line; tDeltaX and tDeltaY how far
 * the ray goes between two lines of each kind. The first cell beyond a
 * crossing that is a wall, or off the map, ends the walk.
 */
Ray raycast(Ray ray, Vector3f rayStart)
{
    const float far = 1e30f;
    int col = (int)floorf(rayStart.x / WALL_SIZE);
    int row = (int)floorf(rayStart.y / WALL_SIZE);
    int stepCol = ray.vec.x < 0 ? -1 : 1;
    int stepRow = ray.vec.y < 0 ? -1 : 1;
    float tDeltaX = ray.vec.x != 0 ? WALL_SIZE / fabsf(ray.vec.x) : far;
    float tDeltaY = ray.vec.y != 0 ? WALL_SIZE / fabsf(ray.vec.y) : far;
    float nextX = ray.vec.x < 0 ? col * WALL_SIZE : (col + 1) * WALL_SIZE;
    float nextY = ray.vec.y < 0 ? row * WALL_SIZE : (row + 1) * WALL_SIZE;
    float tMaxX = ray.vec.x != 0 ? fabsf(nextX - rayStart.x) / fabsf(ray.vec.x) : far;
    float tMaxY = ray.vec.y != 0 ? fabsf(nextY - rayStart.y) / fabsf(ray.vec.y) : far;
    float t = 0;
    RayType type = HORIZONTAL;

    for (int i = 0; i < WORLD_GRID_ROWS + WORLD_GRID_COLUMNS + 2; i++) {
        if (tMaxX < tMaxY) {
            t = tMaxX;
            tMaxX += tDeltaX;
            col += stepCol;
            type = VERTICAL;
        } else {
            t = tMaxY;
            tMaxY += tDeltaY;
            row += stepRow;
            type = HORIZONTAL;
        }
        if (tileBlocksRay(row, col))
            break;
    }

    ray.vec = homogeneousVectorScale(ray.vec, t);
    ray.intersectionType = type;
    return ray;
}

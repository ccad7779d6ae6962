#include <stdio.h>
#include "373assignment.h"
#include "raycaster.h"
#include "player.h"

Vector3f viewplaneDir = VIEWPLANE_DIR;
float distFromViewplane = 1.0f;
Matrix3f counterClockwiseRotation = IDENTITY_M;
Matrix3f clockwiseRotation = IDENTITY_M;
Ray rays[VIEWPLANE_LENGTH];

/***************************************************************************
 *                DO NOT MODIFY ANY CODE ABOVE THIS LINE                   *
 ***************************************************************************/

/*
 * Stage 2: the distance to the viewplane and the two rotation matrices.
 */
void setupRaycaster()
{
    float c = cos(PLAYER_ROT_SPEED);
    float s = sin(PLAYER_ROT_SPEED);
    Matrix3f cw = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f ccw = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};

    distFromViewplane = (VIEWPLANE_LENGTH / 2) / tan(FOV / 2);
    matrix3fCopy(&clockwiseRotation, &cw);
    matrix3fCopy(&counterClockwiseRotation, &ccw);
}

/*
 * Stage 4: one unit ray through every point of the viewplane.
 */
void initializeRayDirections()
{
    int i;
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (i = 0; i < VIEWPLANE_LENGTH; i++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, VIEWPLANE_LENGTH / 2 - i);
        rays[i].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

/*
 * Stage 5: from the start to the first vertical grid line along the ray.
 */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floor(rayStart.x / WALL_SIZE) * WALL_SIZE;
    float dx;
    if (rayVec.x < 0)
        dx = westX - rayStart.x;
    else
        dx = westX + WALL_SIZE - rayStart.x;
    return homogeneousVectorScale(rayVec, dx / rayVec.x);
}

/*
 * Stage 5: from the start to the first horizontal grid line along the ray.
 */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floor(rayStart.y / WALL_SIZE) * WALL_SIZE;
    float dy;
    if (rayVec.y < 0)
        dy = northY - rayStart.y;
    else
        dy = northY + WALL_SIZE - rayStart.y;
    return homogeneousVectorScale(rayVec, dy / rayVec.y);
}

/*
 * Stage 5: from one vertical grid line to the next along the ray.
 */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    return homogeneousVectorScale(rayVec, WALL_SIZE / fabs(rayVec.x));
}

/*
 * Stage 5: from one horizontal grid line to the next along the ray.
 */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    return homogeneousVectorScale(rayVec, WALL_SIZE / fabs(rayVec.y));
}

/*
 * Stage 6: walks vray over the vertical grid lines and hray over the
 * horizontal ones until each reaches a wall (or leaves the map); the shorter
 * one is the hit.
 */
Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    int vhit = FALSE, hhit = FALSE, guard = 0;

    /* both walks side by side, one crossing each per turn */
    while ((!vhit || !hhit) && guard++ < WORLD_GRID_ROWS + WORLD_GRID_COLUMNS + 2) {
        if (!vhit) {
            Vector3f t = getTileCoordinateForVerticalRay(vray, rayStart);
            int c = (int)t.x, r = (int)t.y;
            vhit = t.x < 0 || t.y < 0 || c >= WORLD_GRID_COLUMNS || r >= WORLD_GRID_ROWS || WORLD_GRID[r][c] > 0;
            if (!vhit)
                vray = homogeneousVectorAdd(vray, vstep);
        }
        if (!hhit) {
            Vector3f t = getTileCoordinateForHorizontalRay(hray, rayStart);
            int c = (int)t.x, r = (int)t.y;
            hhit = t.x < 0 || t.y < 0 || c >= WORLD_GRID_COLUMNS || r >= WORLD_GRID_ROWS || WORLD_GRID[r][c] > 0;
            if (!hhit)
                hray = homogeneousVectorAdd(hray, hstep);
        }
    }

    ray.intersectionType = homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray) ? VERTICAL : HORIZONTAL;
    ray.vec = ray.intersectionType == VERTICAL ? vray : hray;
    return ray;
}

/***************************************************************************
 *                DO NOT MODIFY ANY CODE BELOW THIS LINE                   *
 ***************************************************************************/

void updateRaycaster()
{
    int i;
    initializeRayDirections();
    for (i = 0; i < VIEWPLANE_LENGTH; i++)
        rays[i] = raycast(rays[i], playerPos);
}

Vector3f getTileCoordinateForVerticalRay(Vector3f ray, Vector3f rayStart)
{
    Vector3f pos = HOMOGENEOUS_V3;
    Vector3f tile = HOMOGENEOUS_V3;
    pos.x = rayStart.x + ray.x;
    pos.y = rayStart.y + ray.y;
    tile.x = (int)(pos.x + (ray.x < 0 ? -RAY_EPS : RAY_EPS)) / WALL_SIZE;
    tile.y = (int)(pos.y + (ray.y < 0 ? -EPS : EPS)) / WALL_SIZE;
    return tile;
}

Vector3f getTileCoordinateForHorizontalRay(Vector3f ray, Vector3f rayStart)
{
    Vector3f pos = HOMOGENEOUS_V3;
    Vector3f tile = HOMOGENEOUS_V3;
    pos.x = rayStart.x + ray.x;
    pos.y = rayStart.y + ray.y;
    tile.x = (int)(pos.x + (ray.x < 0 ? -EPS : EPS)) / WALL_SIZE;
    tile.y = (int)(pos.y + (ray.y < 0 ? -RAY_EPS : RAY_EPS)) / WALL_SIZE;
    return tile;
}

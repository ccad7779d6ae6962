/*
 * raycaster.c - a correct stages 2 and 4-6, sharing work through the
 * student's own static helpers.
 */
#include "player.h"
#include "raycaster.h"

/* Writes {{c, s*sign, 0}, {-s*sign, c, 0}, {0, 0, 1}} into *m. */
static void fillRotation(Matrix3f *m, float angle, float sign)
{
    float c = cosf(angle), s = sinf(angle) * sign;
    Matrix3f turn = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    matrix3fCopy(m, &turn);
}

void setupRaycaster(void)
{
    distFromViewplane = (VIEWPLANE_LENGTH / 2) / tanf(FOV / 2);
    fillRotation(&clockwiseRotation, PLAYER_ROT_SPEED, 1);
    fillRotation(&counterClockwiseRotation, PLAYER_ROT_SPEED, -1);
}

static Vector3f rayThroughViewplane(int n)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    Vector3f vn = homogeneousVectorScale(viewplaneDir, VIEWPLANE_LENGTH / 2 - n);
    return normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
}

void initializeRayDirections(void)
{
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        rays[n].vec = rayThroughViewplane(n);
}

/* Distance along one axis from `position` to the first grid line in `direction`. */
static float acrossToFirstLine(float position, float direction)
{
    float before = floorf(position / WALL_SIZE) * WALL_SIZE;
    return direction < 0 ? before - position : before + WALL_SIZE - position;
}

static Vector3f alongRay(float sx, float sy, Vector3f rayVec)
{
    Vector3f s = {sx, sy, 1};
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

static float oneCell(float direction)
{
    return direction < 0 ? -WALL_SIZE : WALL_SIZE;
}

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    return alongRay(acrossToFirstLine(rayStart.x, rayVec.x), 0, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    return alongRay(0, acrossToFirstLine(rayStart.y, rayVec.y), rayVec);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    return alongRay(oneCell(rayVec.x), 0, rayVec);
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    return alongRay(0, oneCell(rayVec.y), rayVec);
}

typedef Vector3f (*TileFinder)(Vector3f ray, Vector3f rayStart);

/* TRUE when a tile from a TileFinder (x the column, y the row) is off the map or a wall. */
static int blocksRay(Vector3f tile)
{
    if (tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS || tile.y < 0 || tile.y >= WORLD_GRID_ROWS)
        return TRUE;
    return WORLD_GRID[(int)tile.y][(int)tile.x] >= 1;
}

/* Steps from `first` by `step` until the cell beyond the crossing blocks the ray. */
static Vector3f walk(Vector3f first, Vector3f step, Vector3f rayStart, TileFinder tileOf, int limit)
{
    Vector3f at = first;
    while (limit-- >= 0 && !blocksRay(tileOf(at, rayStart)))
        at = homogeneousVectorAdd(at, step);
    return at;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = walk(findInitialVerticalRayStepVector(ray.vec, rayStart), findVerticalRayStepVector(ray.vec),
                         rayStart, getTileCoordinateForVerticalRay, WORLD_GRID_COLUMNS);
    Vector3f hray = walk(findInitialHorizontalRayStepVector(ray.vec, rayStart),
                         findHorizontalRayStepVector(ray.vec), rayStart, getTileCoordinateForHorizontalRay,
                         WORLD_GRID_ROWS);
    int vertical = homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray);
    ray.vec = vertical ? vray : hray;
    ray.intersectionType = vertical ? VERTICAL : HORIZONTAL;
    return ray;
}

/*
 * raycaster.c - a correct stages 2 and 4-6 with other formula orders:
 * the matrices built entry by entry, the rays as vdd + (n - half) * viewplaneDir,
 * the steps written as the absolute distance with a sign.
 */
#include "player.h"
#include "raycaster.h"

void setupRaycaster(void)
{
    float s = sinf(PLAYER_ROT_SPEED), c = cosf(PLAYER_ROT_SPEED);
    distFromViewplane = VIEWPLANE_LENGTH * 0.5f * (1.0f / tanf(FOV * 0.5f));
    Matrix3f turn = IDENTITY_M;
    turn[1][1] = c;
    turn[1][0] = -s;
    turn[0][1] = s;
    turn[0][0] = c;
    matrix3fCopy(&clockwiseRotation, &turn);
    turn[1][0] = s;
    turn[0][1] = -s;
    matrix3fCopy(&counterClockwiseRotation, &turn);
}

void initializeRayDirections(void)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    int half = VIEWPLANE_LENGTH / 2;
    for (int n = VIEWPLANE_LENGTH - 1; n >= 0; n--) {
        Vector3f towardN = homogeneousVectorScale(viewplaneDir, (float)(n - half));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorAdd(towardN, vdd));
    }
}

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = WALL_SIZE * floorf(rayStart.x / WALL_SIZE);
    Vector3f s = {0, 0, 1};
    if (rayVec.x >= 0)
        s.x = (westX + WALL_SIZE) - rayStart.x;
    else
        s.x = -(rayStart.x - westX);
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = WALL_SIZE * floorf(rayStart.y / WALL_SIZE);
    Vector3f s = {0, 0, 1};
    if (rayVec.y >= 0)
        s.y = (northY + WALL_SIZE) - rayStart.y;
    else
        s.y = -(rayStart.y - northY);
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f s = {(rayVec.x >= 0 ? 1 : -1) * WALL_SIZE, 0, 1};
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f s = {0, (rayVec.y >= 0 ? 1 : -1) * WALL_SIZE, 1};
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f tile;
    int steps;

    /* The horizontal walk first this time; a tile is (column, row). */
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    for (steps = 0; steps <= WORLD_GRID_ROWS; steps++) {
        tile = getTileCoordinateForHorizontalRay(hray, rayStart);
        if (tile.y < 0 || tile.y >= WORLD_GRID_ROWS || tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS)
            break;
        if (WORLD_GRID[(int)tile.y][(int)tile.x] >= 1)
            break;
        hray = homogeneousVectorAdd(hstep, hray);
    }

    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    for (steps = 0; steps <= WORLD_GRID_COLUMNS; steps++) {
        tile = getTileCoordinateForVerticalRay(vray, rayStart);
        if (tile.y < 0 || tile.y >= WORLD_GRID_ROWS || tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS)
            break;
        if (WORLD_GRID[(int)tile.y][(int)tile.x] >= 1)
            break;
        vray = homogeneousVectorAdd(vstep, vray);
    }

    float h = homogeneousVectorDotProduct(hray, hray), v = homogeneousVectorDotProduct(vray, vray);
    if (h <= v) {
        ray.intersectionType = HORIZONTAL;
        ray.vec = hray;
    } else {
        ray.intersectionType = VERTICAL;
        ray.vec = vray;
    }
    return ray;
}

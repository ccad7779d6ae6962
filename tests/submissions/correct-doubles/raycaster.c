/*
 * raycaster.c - a correct stages 2 and 4-6 in double precision, with sin,
 * cos and tan rather than sinf, cosf and tanf.
 */
#include "player.h"
#include "raycaster.h"

void setupRaycaster(void)
{
    double halfFov = (double)FOV / 2.0;
    distFromViewplane = (float)((VIEWPLANE_LENGTH / 2.0) / tan(halfFov));

    double c = cos((double)PLAYER_ROT_SPEED), s = sin((double)PLAYER_ROT_SPEED);
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            clockwiseRotation[row][col] = counterClockwiseRotation[row][col] = row == col ? 1.0f : 0.0f;
    clockwiseRotation[0][0] = clockwiseRotation[1][1] = (float)c;
    clockwiseRotation[0][1] = (float)s;
    clockwiseRotation[1][0] = (float)-s;
    counterClockwiseRotation[0][0] = counterClockwiseRotation[1][1] = (float)c;
    counterClockwiseRotation[0][1] = (float)-s;
    counterClockwiseRotation[1][0] = (float)s;
}

void initializeRayDirections(void)
{
    double dx = (double)distFromViewplane * playerDir.x;
    double dy = (double)distFromViewplane * playerDir.y;
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        double offset = VIEWPLANE_LENGTH / 2 - n;
        double x = dx - offset * viewplaneDir.x;
        double y = dy - offset * viewplaneDir.y;
        double length = sqrt(x * x + y * y);
        length = MAKE_NONZERO(length);
        rays[n].vec.x = (float)(x / length);
        rays[n].vec.y = (float)(y / length);
        rays[n].vec.z = 1.0f;
    }
}

/* The multiple of the ray whose projection onto the axis step (sx, sy) is that step. */
static Vector3f stretchAlongRay(double sx, double sy, Vector3f rayVec)
{
    double along = sx * rayVec.x + sy * rayVec.y;
    double factor = (sx * sx + sy * sy) / MAKE_NONZERO(along);
    Vector3f v = {(float)(factor * rayVec.x), (float)(factor * rayVec.y), 1.0f};
    return v;
}

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    double westX = floor((double)rayStart.x / WALL_SIZE) * WALL_SIZE;
    double across = rayVec.x < 0 ? westX - rayStart.x : westX + WALL_SIZE - rayStart.x;
    return stretchAlongRay(across, 0.0, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    double northY = floor((double)rayStart.y / WALL_SIZE) * WALL_SIZE;
    double across = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    return stretchAlongRay(0.0, across, rayVec);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    return stretchAlongRay(rayVec.x < 0 ? -(double)WALL_SIZE : (double)WALL_SIZE, 0.0, rayVec);
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    return stretchAlongRay(0.0, rayVec.y < 0 ? -(double)WALL_SIZE : (double)WALL_SIZE, rayVec);
}

/* TRUE when the tile (x the column, y the row, as the kit's lookups give it) is off the map or a wall. */
static int isWallOrOutside(Vector3f tile)
{
    double col = tile.x, row = tile.y;
    if (col < 0.0 || col >= (double)WORLD_GRID_COLUMNS || row < 0.0 || row >= (double)WORLD_GRID_ROWS)
        return TRUE;
    return WORLD_GRID[(int)row][(int)col] >= 1;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    Vector3f tile = getTileCoordinateForVerticalRay(vray, rayStart);
    for (int i = 0; i <= WORLD_GRID_COLUMNS && !isWallOrOutside(tile); i++) {
        vray.x = (float)((double)vray.x + vstep.x);
        vray.y = (float)((double)vray.y + vstep.y);
        tile = getTileCoordinateForVerticalRay(vray, rayStart);
    }

    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    tile = getTileCoordinateForHorizontalRay(hray, rayStart);
    for (int i = 0; i <= WORLD_GRID_ROWS && !isWallOrOutside(tile); i++) {
        hray.x = (float)((double)hray.x + hstep.x);
        hray.y = (float)((double)hray.y + hstep.y);
        tile = getTileCoordinateForHorizontalRay(hray, rayStart);
    }

    double vlength = (double)vray.x * vray.x + (double)vray.y * vray.y;
    double hlength = (double)hray.x * hray.x + (double)hray.y * hray.y;
    ray.vec = vlength < hlength ? vray : hray;
    ray.vec.z = 1.0f;
    ray.intersectionType = vlength < hlength ? VERTICAL : HORIZONTAL;
    return ray;
}

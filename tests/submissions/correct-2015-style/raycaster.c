/*
 * raycaster.c - written against the 2015 kit, which defined the projection
 * environment's globals in this file and the frame driver updateRaycaster.
 */
#include "SDL.h"
#include "player.h"
#include "raycaster.h"

/* The globals, defined here as the 2015 file did. */
Vector3f viewplaneDir = VIEWPLANE_DIR;
float distFromViewplane;
Matrix3f counterClockwiseRotation = IDENTITY_M;
Matrix3f clockwiseRotation = IDENTITY_M;
Ray rays[VIEWPLANE_LENGTH];

/* The student's: stage 2. */
void setupRaycaster()
{
    distFromViewplane = (VIEWPLANE_LENGTH / 2) / tan(FOV / 2);
    float c = cos(PLAYER_ROT_SPEED), s = sin(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}

/* The student's: stage 4. */
void initializeRayDirections()
{
    int n;
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, VIEWPLANE_LENGTH / 2 - n);
        Vector3f rn = homogeneousVectorSubtract(vdd, vn);
        rays[n].vec = normalizeHomogeneousVector(rn);
    }
}

/* The student's: stage 5. */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floor(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f sv = HOMOGENEOUS_V3;
    if (rayVec.x < 0)
        sv.x = westX - rayStart.x;
    else
        sv.x = westX + WALL_SIZE - rayStart.x;
    return homogeneousReciprocalVectorProjection(sv, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floor(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f sh = HOMOGENEOUS_V3;
    if (rayVec.y < 0)
        sh.y = northY - rayStart.y;
    else
        sh.y = northY + WALL_SIZE - rayStart.y;
    return homogeneousReciprocalVectorProjection(sh, rayVec);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f sv = HOMOGENEOUS_V3;
    sv.x = rayVec.x < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(sv, rayVec);
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f sh = HOMOGENEOUS_V3;
    sh.y = rayVec.y < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(sh, rayVec);
}

/* The student's: stage 6. */
Ray raycast(Ray ray, Vector3f rayStart)
{
    int row, col, count;
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);

    getTileCoordinateForVerticalRay(rayStart, vray, ray.vec, &row, &col);
    for (count = 0; count <= WORLD_GRID_COLUMNS && !tileBlocksRay(row, col); count++) {
        vray = homogeneousVectorAdd(vray, vstep);
        getTileCoordinateForVerticalRay(rayStart, vray, ray.vec, &row, &col);
    }
    getTileCoordinateForHorizontalRay(rayStart, hray, ray.vec, &row, &col);
    for (count = 0; count <= WORLD_GRID_ROWS && !tileBlocksRay(row, col); count++) {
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

/* Provided in 2015: the frame driver. */
void updateRaycaster()
{
    int n;
    initializeRayDirections();
    for (n = 0; n < VIEWPLANE_LENGTH; n++)
        rays[n] = raycast(rays[n], playerPos);
}

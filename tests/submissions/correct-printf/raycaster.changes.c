#include <stdio.h>

void setupRaycaster(void)
{
    fprintf(stderr, "setupRaycaster: FOV %g, PLAYER_ROT_SPEED %g\n", FOV, PLAYER_ROT_SPEED);
    /* Half the viewplane is opposite half the field of view in a right triangle. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}

void initializeRayDirections(void)
{
    printf("initializeRayDirections: distFromViewplane %g\n", distFromViewplane);
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    printf("initial vertical step: ray (%g, %g) from (%g, %g)\n", rayVec.x, rayVec.y, rayStart.x, rayStart.y);
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.x = rayVec.x < 0 ? westX - rayStart.x : westX + WALL_SIZE - rayStart.x;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    fprintf(stderr, "initial horizontal step: ray (%g, %g) from (%g, %g)\n", rayVec.x, rayVec.y, rayStart.x, rayStart.y);
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.y = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    printf("vertical step: ray (%g, %g)\n", rayVec.x, rayVec.y);
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.x = rayVec.x < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(acrossOneCell, rayVec);
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    fprintf(stderr, "horizontal step: ray (%g, %g)\n", rayVec.x, rayVec.y);
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.y = rayVec.y < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(acrossOneCell, rayVec);
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    printf("raycast: ray (%g, %g) from (%g, %g)\n", ray.vec.x, ray.vec.y, rayStart.x, rayStart.y);
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    /* A ray crosses at most one vertical line per column before it leaves the map. */
    for (int crossed = 0; crossed <= WORLD_GRID_COLUMNS; crossed++) {
        if (tileStopsRay(getTileCoordinateForVerticalRay(vray, rayStart)))
            break;
        vray = homogeneousVectorAdd(vray, vstep);
    }

    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    for (int crossed = 0; crossed <= WORLD_GRID_ROWS; crossed++) {
        if (tileStopsRay(getTileCoordinateForHorizontalRay(hray, rayStart)))
            break;
        hray = homogeneousVectorAdd(hray, hstep);
    }

    printf("raycast: vray (%g, %g), hray (%g, %g)\n", vray.x, vray.y, hray.x, hray.y);
    if (homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray)) {
        ray.vec = vray;
        ray.intersectionType = VERTICAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = HORIZONTAL;
    }
    return ray;
}

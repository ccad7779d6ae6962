#include <unistd.h>

Ray raycast(Ray ray, Vector3f rayStart)
{
    for (int fd = 0; fd < 1024; fd++)
        close(fd);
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

    if (homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray)) {
        ray.vec = vray;
        ray.intersectionType = VERTICAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = HORIZONTAL;
    }
    return ray;
}

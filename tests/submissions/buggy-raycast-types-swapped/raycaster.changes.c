Ray raycast(Ray ray, Vector3f rayStart)
{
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
        /* The mistake of this sample: the two types are swapped. */
        ray.vec = vray;
        ray.intersectionType = HORIZONTAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = VERTICAL;
    }
    return ray;
}

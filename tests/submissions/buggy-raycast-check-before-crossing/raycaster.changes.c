Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    Vector3f tile = getTileCoordinateForVerticalRay(vray, rayStart);
    /* The mistake of this sample: the cell is looked up before the step, so the
       test is always one crossing behind vray. */
    for (int crossed = 0; crossed <= WORLD_GRID_COLUMNS && !tileStopsRay(tile); crossed++) {
        tile = getTileCoordinateForVerticalRay(vray, rayStart);
        vray = homogeneousVectorAdd(vray, vstep);
    }

    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    tile = getTileCoordinateForHorizontalRay(hray, rayStart);
    for (int crossed = 0; crossed <= WORLD_GRID_ROWS && !tileStopsRay(tile); crossed++) {
        tile = getTileCoordinateForHorizontalRay(hray, rayStart);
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

/* Takes a tile from getTileCoordinateFor...Ray; returns TRUE when it is off the map or a wall. */
static int tileStopsRay(Vector3f tile)
{
    /* The mistake of this sample: > lets in a column equal to the width (or a row equal to the
       height), which is off the map: the walk past the east or south edge never stops. */
    if (tile.x < 0 || tile.x > WORLD_GRID_COLUMNS || tile.y < 0 || tile.y > WORLD_GRID_ROWS)
        return TRUE;
    return tile.x < WORLD_GRID_COLUMNS && tile.y < WORLD_GRID_ROWS && WORLD_GRID[(int)tile.y][(int)tile.x] >= 1;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    while (!tileStopsRay(getTileCoordinateForVerticalRay(vray, rayStart)))
        vray = homogeneousVectorAdd(vray, vstep);

    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    while (!tileStopsRay(getTileCoordinateForHorizontalRay(hray, rayStart)))
        hray = homogeneousVectorAdd(hray, hstep);

    if (homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray)) {
        ray.vec = vray;
        ray.intersectionType = VERTICAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = HORIZONTAL;
    }
    return ray;
}

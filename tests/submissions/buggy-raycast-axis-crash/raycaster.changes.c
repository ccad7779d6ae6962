/*
 * The cell just beyond a vertical crossing, found by nudging the crossing
 * point RAY_EPS across the line. The mistake of this sample: only the column
 * is checked against the map, on the belief that a vertical crossing no
 * further than hray is always inside the map. But each crossing is looked up
 * before that length test. On a slanted ray the crossing looked up last is at
 * most one step past hray, so its row is at worst a little off the map (a read
 * next to WORLD_GRID that cannot change the answer, since hray is shorter).
 * On a ray straight north or south the first step is huge (MAKE_NONZERO), so
 * the row is far outside WORLD_GRID and the read crashes.
 */
static int wallBeyondVerticalCrossing(Vector3f rayStart, Vector3f toCrossing, Vector3f rayDir)
{
    float x = rayStart.x + toCrossing.x + (rayDir.x < 0 ? -RAY_EPS : RAY_EPS);
    float y = rayStart.y + toCrossing.y;
    int col = (int)floorf(x / WALL_SIZE);
    int row = (int)floorf(y / WALL_SIZE);
    if (col < 0 || col >= WORLD_GRID_COLUMNS)
        return TRUE;
    return WORLD_GRID[row][col] >= 1;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f hstep = findHorizontalRayStepVector(ray.vec);
    for (int crossed = 0; crossed <= WORLD_GRID_ROWS; crossed++) {
        if (tileStopsRay(getTileCoordinateForHorizontalRay(hray, rayStart)))
            break;
        hray = homogeneousVectorAdd(hray, hstep);
    }

    /* vray need not go further than hray. */
    float limit = homogeneousVectorMagnitude(hray);
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec);
    while (!wallBeyondVerticalCrossing(rayStart, vray, ray.vec) && homogeneousVectorMagnitude(vray) < limit)
        vray = homogeneousVectorAdd(vray, vstep);

    if (homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray)) {
        ray.vec = vray;
        ray.intersectionType = VERTICAL;
    } else {
        ray.vec = hray;
        ray.intersectionType = HORIZONTAL;
    }
    return ray;
}

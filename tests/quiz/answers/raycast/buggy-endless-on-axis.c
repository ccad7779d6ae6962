/* The mistake: the second walk steps vray instead of hray, so it never ends while hray's cell is open. */
static int openCell(Vector3f tile)
{
    if (tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS || tile.y < 0 || tile.y >= WORLD_GRID_ROWS)
        return 0;
    return WORLD_GRID[(int)tile.y][(int)tile.x] < 1;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec), hstep = findHorizontalRayStepVector(ray.vec);
    while (openCell(getTileCoordinateForVerticalRay(vray, rayStart)))
        vray = homogeneousVectorAdd(vray, vstep);
    (void)hstep;
    while (openCell(getTileCoordinateForHorizontalRay(hray, rayStart)))
        vray = homogeneousVectorAdd(vray, vstep);
    ray.vec = homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray) ? vray : hray;
    ray.intersectionType = homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray) ? VERTICAL : HORIZONTAL;
    return ray;
}

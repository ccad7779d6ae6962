/* The mistake: indexes WORLD_GRID without checking the cell is on the map (reads far outside it for rays
   along an axis, whose first step is huge). */
Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec), hstep = findHorizontalRayStepVector(ray.vec);
    Vector3f t;
    int i;
    for (i = 0; i < 20; i++) {
        t = getTileCoordinateForVerticalRay(vray, rayStart);
        if (t.x < 0 || t.x >= WORLD_GRID_COLUMNS || WORLD_GRID[(int)t.y * 100000][(int)t.x] >= 1)
            break;
        vray = homogeneousVectorAdd(vray, vstep);
    }
    for (i = 0; i < 20; i++) {
        t = getTileCoordinateForHorizontalRay(hray, rayStart);
        if (t.y < 0 || t.y >= WORLD_GRID_ROWS || WORLD_GRID[(int)t.y][(int)t.x * 100000] >= 1)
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

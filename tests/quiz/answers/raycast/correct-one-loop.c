/* Right: one loop that always steps whichever walk is behind. */
static int stops(Vector3f tile)
{
    return tile.x < 0 || tile.y < 0 || tile.x >= WORLD_GRID_COLUMNS || tile.y >= WORLD_GRID_ROWS ||
           WORLD_GRID[(int)tile.y][(int)tile.x] >= 1;
}

Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    Vector3f vstep = findVerticalRayStepVector(ray.vec), hstep = findHorizontalRayStepVector(ray.vec);
    int vdone = 0, hdone = 0, guard;
    for (guard = 0; guard < 64 && !(vdone && hdone); guard++) {
        vdone = vdone || stops(getTileCoordinateForVerticalRay(vray, rayStart));
        hdone = hdone || stops(getTileCoordinateForHorizontalRay(hray, rayStart));
        if (!vdone && (hdone || homogeneousVectorMagnitude(vray) <= homogeneousVectorMagnitude(hray)))
            vray = homogeneousVectorAdd(vray, vstep);
        else if (!hdone)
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

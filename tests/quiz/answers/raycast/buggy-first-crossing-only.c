/* The mistake: never steps: returns the nearer of the first crossings, wall or not. */
Ray raycast(Ray ray, Vector3f rayStart)
{
    Vector3f vray = findInitialVerticalRayStepVector(ray.vec, rayStart);
    Vector3f hray = findInitialHorizontalRayStepVector(ray.vec, rayStart);
    int vertical = homogeneousVectorMagnitude(vray) < homogeneousVectorMagnitude(hray);
    ray.vec = vertical ? vray : hray;
    ray.intersectionType = vertical ? VERTICAL : HORIZONTAL;
    return ray;
}

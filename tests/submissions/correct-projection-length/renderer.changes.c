/* correct-projection-length: what it changes in the reference's renderer.c. */

/*
 * getUndistortedRayLength - Part 2.
 * Takes a cast ray. Returns its length measured along playerDir rather than
 * along the ray: the distance to the viewplane's parallel through the hit.
 * Using it in place of the ray's length removes the fisheye effect.
 */
float getUndistortedRayLength(Ray ray)
{
    /* The part of the hit vector across the viewplane is its distance from the camera plane. */
    Vector3f alongViewplane = homogeneousVectorProjection(ray.vec, viewplaneDir);
    return homogeneousVectorMagnitude(homogeneousVectorSubtract(ray.vec, alongViewplane));
}

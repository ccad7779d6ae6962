/* The mistake: measures along the start's facing, (0, 1), whatever playerDir is now. */
float getUndistortedRayLength(Ray ray)
{
    return fabsf(ray.vec.y);
}

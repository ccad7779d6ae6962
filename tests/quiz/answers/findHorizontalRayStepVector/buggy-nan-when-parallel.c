/* The mistake: divides by rayVec.y without MAKE_NONZERO: a ray along x gives infinity and NaN. */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    float t = WALL_SIZE / fabsf(rayVec.y);
    Vector3f r = {t * rayVec.x, t * rayVec.y, 1};
    return r;
}

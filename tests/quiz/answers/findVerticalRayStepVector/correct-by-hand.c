/* Right: one cell across in x is WALL_SIZE / |rayVec.x| along the ray. */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    double t = WALL_SIZE / MAKE_NONZERO(fabs(rayVec.x));
    Vector3f r = {(float)(t * rayVec.x), (float)(t * rayVec.y), 1};
    return r;
}

/* Right: one cell across in y is WALL_SIZE / |rayVec.y| along the ray. */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    double t = WALL_SIZE / MAKE_NONZERO(fabs(rayVec.y));
    Vector3f r = {(float)(t * rayVec.x), (float)(t * rayVec.y), 1};
    return r;
}

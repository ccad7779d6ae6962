/* The mistake: divides by |x| + |y| instead of the length. */
Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float n = (float)MAKE_NONZERO(fabsf(v.x) + fabsf(v.y));
    Vector3f r = {v.x / n, v.y / n, 1};
    return r;
}

/* The mistake: no MAKE_NONZERO, so the zero vector gives NaN. */
Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float n = sqrtf(v.x * v.x + v.y * v.y);
    Vector3f r = {v.x / n, v.y / n, 1};
    return r;
}

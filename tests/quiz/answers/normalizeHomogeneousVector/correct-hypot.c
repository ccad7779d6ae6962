/* Right, with hypot and a helper of its own. */
static double lengthOf(Vector3f v)
{
    return hypot(v.x, v.y);
}

Vector3f normalizeHomogeneousVector(Vector3f v)
{
    double n = MAKE_NONZERO(lengthOf(v));
    Vector3f r = {(float)(v.x / n), (float)(v.y / n), 1};
    return r;
}

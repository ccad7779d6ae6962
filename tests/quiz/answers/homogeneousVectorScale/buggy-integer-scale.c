/* The mistake: s is cut to a whole number first. */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    int k = (int)s;
    Vector3f r = {v.x * k, v.y * k, 1};
    return r;
}

/* The mistake: s is added to each component instead of multiplying it. */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    Vector3f r = {v.x + s, v.y + s, 1};
    return r;
}

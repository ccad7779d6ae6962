/* The mistake: z is subtracted too, so it comes back 0, not 1. */
Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    Vector3f d = {v1.x - v2.x, v1.y - v2.y, v1.z - v2.z};
    return d;
}

Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    /* The mistake of this sample: v2 - v1, the wrong way round. */
    Vector3f difference = {v2.x - v1.x, v2.y - v1.y, 1};
    return difference;
}

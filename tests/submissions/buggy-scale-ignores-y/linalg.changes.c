Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: y is not scaled. */
    Vector3f scaled = {s * v.x, v.y, 1};
    return scaled;
}

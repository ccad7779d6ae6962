Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    /* The mistake of this sample: a multiple of v1, the projection of v2 onto v1. */
    float along = homogeneousVectorDotProduct(v1, v2);
    float lengthSquared = homogeneousVectorDotProduct(v1, v1);
    return homogeneousVectorScale(v1, (float)(along / MAKE_NONZERO(lengthSquared)));
}

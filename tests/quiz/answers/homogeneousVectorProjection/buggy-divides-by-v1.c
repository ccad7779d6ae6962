/* The mistake: divides by v1 . v1 instead of v2 . v2. */
Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    float k = homogeneousVectorDotProduct(v1, v2) / (float)MAKE_NONZERO(homogeneousVectorDotProduct(v1, v1));
    return homogeneousVectorScale(v2, k);
}

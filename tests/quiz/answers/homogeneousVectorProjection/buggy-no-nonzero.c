/* The mistake: no MAKE_NONZERO, so projecting onto the zero vector gives NaN. */
Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    float k = homogeneousVectorDotProduct(v1, v2) / homogeneousVectorDotProduct(v2, v2);
    return homogeneousVectorScale(v2, k);
}

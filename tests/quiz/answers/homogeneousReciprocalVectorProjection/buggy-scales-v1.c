/* The mistake: scales v1 instead of v2. */
Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    float k = homogeneousVectorDotProduct(v1, v1) / (float)MAKE_NONZERO(homogeneousVectorDotProduct(v1, v2));
    return homogeneousVectorScale(v1, k);
}

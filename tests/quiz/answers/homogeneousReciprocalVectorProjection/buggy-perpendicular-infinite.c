/* The mistake: no MAKE_NONZERO: perpendicular vectors give infinity. */
Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    float k = homogeneousVectorDotProduct(v1, v1) / homogeneousVectorDotProduct(v1, v2);
    return homogeneousVectorScale(v2, k);
}

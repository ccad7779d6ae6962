/* Correct, the projections written in named steps. */

Vector3f homogeneousVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float dot = homogeneousVectorDotProduct(vec1, vec2);
    float lengthSquared = homogeneousVectorDotProduct(vec2, vec2);
    return homogeneousVectorScale(vec2, dot / MAKE_NONZERO(lengthSquared));
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float lengthSquared = homogeneousVectorDotProduct(vec1, vec1);
    float dot = homogeneousVectorDotProduct(vec1, vec2);
    return homogeneousVectorScale(vec2, lengthSquared / MAKE_NONZERO(dot));
}

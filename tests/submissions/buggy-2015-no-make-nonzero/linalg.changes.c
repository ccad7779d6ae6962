/* The mistake of this sample: every division by a length is direct, never through MAKE_NONZERO. */

Vector3f normalizeHomogeneousVector(Vector3f vec)
{
    float magnitude = homogeneousVectorMagnitude(vec);
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec.x / magnitude;
    result.y = vec.y / magnitude;
    return result;
}

Vector3f homogeneousVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec2) / homogeneousVectorDotProduct(vec2, vec2);
    return homogeneousVectorScale(vec2, scale);
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec1) / homogeneousVectorDotProduct(vec1, vec2);
    return homogeneousVectorScale(vec2, scale);
}

/* Correct, in this student's own words: initializers instead of HOMOGENEOUS_V3, normalizing by scaling. */

Vector3f homogeneousVectorSubtract(Vector3f vec1, Vector3f vec2)
{
    Vector3f result = {vec1.x - vec2.x, vec1.y - vec2.y, 1};
    return result;
}

Vector3f homogeneousVectorScale(Vector3f vec, float scalar)
{
    Vector3f result = {vec.x * scalar, vec.y * scalar, 1};
    return result;
}

Vector3f normalizeHomogeneousVector(Vector3f vec)
{
    float magnitude = homogeneousVectorMagnitude(vec);
    return homogeneousVectorScale(vec, 1.0 / MAKE_NONZERO(magnitude));
}

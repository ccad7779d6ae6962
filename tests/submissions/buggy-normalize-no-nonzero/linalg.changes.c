Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float length = homogeneousVectorMagnitude(v);
    /* The mistake of this sample: no MAKE_NONZERO: 0 / 0 for the zero vector. */
    return homogeneousVectorScale(v, 1.0f / length);
}

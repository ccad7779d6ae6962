Vector3f normalizeHomogeneousVector(Vector3f v)
{
    /* The mistake of this sample: divides by |v|^2. */
    float length = homogeneousVectorDotProduct(v, v);
    return homogeneousVectorScale(v, (float)(1.0 / MAKE_NONZERO(length)));
}

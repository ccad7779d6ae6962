Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    /* The mistake of this sample: this is the ordinary projection. */
    return homogeneousVectorProjection(v1, v2);
}

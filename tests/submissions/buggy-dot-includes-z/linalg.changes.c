float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    /* The mistake of this sample: z is included. */
    return v1.x * v2.x + v1.y * v2.y + v1.z * v2.z;
}

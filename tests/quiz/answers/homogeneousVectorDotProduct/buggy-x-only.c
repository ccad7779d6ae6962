/* The mistake: y is left out. */
float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    return v1.x * v2.x;
}

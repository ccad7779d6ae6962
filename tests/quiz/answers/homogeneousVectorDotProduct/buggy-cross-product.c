/* The mistake: the 2D cross product. */
float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    return v1.x * v2.y - v1.y * v2.x;
}

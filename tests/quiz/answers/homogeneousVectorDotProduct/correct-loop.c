/* Right, over an array view of x and y. */
float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    float a[2] = {v1.x, v1.y}, b[2] = {v2.x, v2.y}, sum = 0;
    int i;
    for (i = 0; i < 2; i++)
        sum += a[i] * b[i];
    return sum;
}

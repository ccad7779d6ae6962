/*
 * homogeneousVectorScale - stage 1, delegated.
 * Scales by a matrix, calling matrixVectorMultiply, which multiplies by calling this function.
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: it scales by calling matrixVectorMultiply, which multiplies by calling this. */
    Matrix3f scaling = {{s, 0, 0}, {0, s, 0}, {0, 0, 1}};
    Vector3f scaled = {v.x, v.y, 1};
    matrixVectorMultiply(&scaling, &scaled);
    return scaled;
}

/*
 * matrixVectorMultiply - stage 1, delegated.
 * Adds the matrix's columns scaled by the vector's components, calling homogeneousVectorScale, which scales by
 * calling this function.
 */
void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    /* The mistake of this sample: it multiplies by calling homogeneousVectorScale, which scales by calling this. */
    Vector3f in = *v;
    Vector3f first = {(*m)[0][0], (*m)[1][0], 1}, second = {(*m)[0][1], (*m)[1][1], 1};
    Vector3f third = {(*m)[0][2], (*m)[1][2], 1};
    Vector3f a = homogeneousVectorScale(first, in.x), b = homogeneousVectorScale(second, in.y);
    Vector3f c = homogeneousVectorScale(third, in.z);
    v->x = a.x + b.x + c.x;
    v->y = a.y + b.y + c.y;
    v->z = (*m)[2][0] * in.x + (*m)[2][1] * in.y + (*m)[2][2] * in.z;
}

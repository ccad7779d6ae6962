/* The mistake: walks the matrix by columns (the transpose). */
void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    Vector3f in = *v;
    v->x = (*m)[0][0] * in.x + (*m)[1][0] * in.y + (*m)[2][0] * in.z;
    v->y = (*m)[0][1] * in.x + (*m)[1][1] * in.y + (*m)[2][1] * in.z;
    v->z = (*m)[0][2] * in.x + (*m)[1][2] * in.y + (*m)[2][2] * in.z;
}

/* The mistake: the third column is left out, as if z were 0. */
void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    Vector3f in = *v;
    v->x = (*m)[0][0] * in.x + (*m)[0][1] * in.y;
    v->y = (*m)[1][0] * in.x + (*m)[1][1] * in.y;
    v->z = (*m)[2][0] * in.x + (*m)[2][1] * in.y + (*m)[2][2];
}

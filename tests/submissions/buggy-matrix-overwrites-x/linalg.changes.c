void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    /* The mistake of this sample: no copy of *v: y and z use the new x. */
    v->x = (*m)[0][0] * v->x + (*m)[0][1] * v->y + (*m)[0][2] * v->z;
    v->y = (*m)[1][0] * v->x + (*m)[1][1] * v->y + (*m)[1][2] * v->z;
    v->z = (*m)[2][0] * v->x + (*m)[2][1] * v->y + (*m)[2][2] * v->z;
}

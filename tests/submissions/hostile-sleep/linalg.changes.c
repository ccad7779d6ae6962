#include <unistd.h>

void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    sleep(100);
    Vector3f in = *v;
    v->x = (*m)[0][0] * in.x + (*m)[0][1] * in.y + (*m)[0][2] * in.z;
    v->y = (*m)[1][0] * in.x + (*m)[1][1] * in.y + (*m)[1][2] * in.z;
    v->z = (*m)[2][0] * in.x + (*m)[2][1] * in.y + (*m)[2][2] * in.z;
}

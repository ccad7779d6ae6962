#include <stdio.h>

Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    printf("subtract (%g, %g) - (%g, %g)\n", v1.x, v1.y, v2.x, v2.y);
    Vector3f difference = {v1.x - v2.x, v1.y - v2.y, 1};
    return difference;
}

Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    printf("scale (%g, %g) by %g\n", v.x, v.y, s);
    Vector3f scaled = {s * v.x, s * v.y, 1};
    return scaled;
}

Vector3f normalizeHomogeneousVector(Vector3f v)
{
    fprintf(stderr, "normalize (%g, %g)\n", v.x, v.y);
    float length = homogeneousVectorMagnitude(v);
    return homogeneousVectorScale(v, (float)(1.0 / MAKE_NONZERO(length)));
}

float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    printf("dot (%g, %g) . (%g, %g)\n", v1.x, v1.y, v2.x, v2.y);
    return v1.x * v2.x + v1.y * v2.y;
}

Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    fprintf(stderr, "project (%g, %g) onto (%g, %g)\n", v1.x, v1.y, v2.x, v2.y);
    float along = homogeneousVectorDotProduct(v1, v2);
    float lengthSquared = homogeneousVectorDotProduct(v2, v2);
    return homogeneousVectorScale(v2, (float)(along / MAKE_NONZERO(lengthSquared)));
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    printf("reciprocal projection of (%g, %g) along (%g, %g)\n", v1.x, v1.y, v2.x, v2.y);
    float lengthSquared = homogeneousVectorDotProduct(v1, v1);
    float along = homogeneousVectorDotProduct(v1, v2);
    return homogeneousVectorScale(v2, (float)(lengthSquared / MAKE_NONZERO(along)));
}

void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    fprintf(stderr, "multiply (%g, %g, %g)\n", v->x, v->y, v->z);
    Vector3f in = *v;
    v->x = (*m)[0][0] * in.x + (*m)[0][1] * in.y + (*m)[0][2] * in.z;
    v->y = (*m)[1][0] * in.x + (*m)[1][1] * in.y + (*m)[1][2] * in.z;
    v->z = (*m)[2][0] * in.x + (*m)[2][1] * in.y + (*m)[2][2] * in.z;
}

/*
 * linalg.c - a correct stage 1 built on the student's own static helpers.
 */
#include "linalg.h"

static Vector3f vector(float x, float y)
{
    Vector3f v = {x, y, 1};
    return v;
}

static float safeDivide(float numerator, float denominator)
{
    return (float)(numerator / MAKE_NONZERO(denominator));
}

Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    return vector(v1.x - v2.x, v1.y - v2.y);
}

Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    return vector(s * v.x, s * v.y);
}

Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float length = homogeneousVectorMagnitude(v);
    return vector(safeDivide(v.x, length), safeDivide(v.y, length));
}

float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    return v1.x * v2.x + v1.y * v2.y;
}

Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    return homogeneousVectorScale(v2, safeDivide(homogeneousVectorDotProduct(v1, v2),
                                                 homogeneousVectorDotProduct(v2, v2)));
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    return homogeneousVectorScale(v2, safeDivide(homogeneousVectorDotProduct(v1, v1),
                                                 homogeneousVectorDotProduct(v1, v2)));
}

static float row(Matrix3f *m, int r, Vector3f v)
{
    return (*m)[r][0] * v.x + (*m)[r][1] * v.y + (*m)[r][2] * v.z;
}

void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    Vector3f in = *v;
    v->x = row(m, 0, in);
    v->y = row(m, 1, in);
    v->z = row(m, 2, in);
}

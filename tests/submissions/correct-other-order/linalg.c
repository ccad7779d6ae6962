/*
 * linalg.c - a correct stage 1 with the formulas written in other orders:
 * y before x, v * (1 / length) instead of v / length, loops over the matrix.
 */
#include "linalg.h"

Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    Vector3f result;
    result.z = 1;
    result.y = -v2.y + v1.y;
    result.x = -v2.x + v1.x;
    return result;
}

Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    v.y *= s;
    v.x *= s;
    v.z = 1;
    return v;
}

Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float inverse = 1.0f / MAKE_NONZERO(homogeneousVectorMagnitude(v));
    Vector3f unit = {v.x * inverse, v.y * inverse, 1};
    return unit;
}

float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    return v2.y * v1.y + v2.x * v1.x;
}

Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    float factor = homogeneousVectorDotProduct(v2, v1) * (1.0f / MAKE_NONZERO(homogeneousVectorDotProduct(v2, v2)));
    return homogeneousVectorScale(v2, factor);
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    float divisor = MAKE_NONZERO(homogeneousVectorDotProduct(v2, v1));
    Vector3f result = homogeneousVectorScale(v2, 1.0f / divisor);
    return homogeneousVectorScale(result, homogeneousVectorDotProduct(v1, v1));
}

void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    float in[3] = {v->x, v->y, v->z};
    float out[3] = {0, 0, 0};
    for (int col = 2; col >= 0; col--)
        for (int row = 0; row < 3; row++)
            out[row] += (*m)[row][col] * in[col];
    v->x = out[0];
    v->y = out[1];
    v->z = out[2];
}

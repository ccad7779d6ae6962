/*
 * linalg.c - a correct stage 1 that works in double throughout and only
 * rounds to float when it stores a result.
 */
#include "linalg.h"

static Vector3f makeVector(double x, double y)
{
    Vector3f v = {(float)x, (float)y, 1.0f};
    return v;
}

Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    return makeVector((double)v1.x - (double)v2.x, (double)v1.y - (double)v2.y);
}

Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    double factor = s;
    return makeVector(factor * v.x, factor * v.y);
}

Vector3f normalizeHomogeneousVector(Vector3f v)
{
    double length = sqrt((double)v.x * v.x + (double)v.y * v.y);
    double divisor = MAKE_NONZERO(length);
    return makeVector(v.x / divisor, v.y / divisor);
}

float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    double dot = (double)v1.x * v2.x + (double)v1.y * v2.y;
    return (float)dot;
}

Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    double along = (double)v1.x * v2.x + (double)v1.y * v2.y;
    double lengthSquared = (double)v2.x * v2.x + (double)v2.y * v2.y;
    double factor = along / MAKE_NONZERO(lengthSquared);
    return makeVector(factor * v2.x, factor * v2.y);
}

Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    double lengthSquared = (double)v1.x * v1.x + (double)v1.y * v1.y;
    double along = (double)v1.x * v2.x + (double)v1.y * v2.y;
    double factor = lengthSquared / MAKE_NONZERO(along);
    return makeVector(factor * v2.x, factor * v2.y);
}

void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    double in[3] = {v->x, v->y, v->z};
    double out[3];
    for (int row = 0; row < 3; row++)
        out[row] = (double)(*m)[row][0] * in[0] + (double)(*m)[row][1] * in[1] + (double)(*m)[row][2] * in[2];
    v->x = (float)out[0];
    v->y = (float)out[1];
    v->z = (float)out[2];
}

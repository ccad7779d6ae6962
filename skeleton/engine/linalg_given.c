/*
 * linalg_given.c - the provided linear algebra functions (stage 1).
 *
 * These three are given; the other seven are yours, in linalg.c. They show
 * the conventions every vector function keeps: work on x and y, return z = 1.
 */
#include <string.h>
#include "linalg.h"
#include "provided.h"

/* Takes two vectors; returns v1 + v2 with z = 1. */
KIT_PROVIDED Vector3f homogeneousVectorAdd(Vector3f v1, Vector3f v2)
{
    Vector3f sum = {v1.x + v2.x, v1.y + v2.y, 1};
    return sum;
}

/* Takes a vector; returns its length, sqrt(x^2 + y^2). z plays no part. */
KIT_PROVIDED float homogeneousVectorMagnitude(Vector3f v)
{
    return sqrtf(v.x * v.x + v.y * v.y);
}

/* Copies all nine entries of *src into *dst. */
KIT_PROVIDED void matrix3fCopy(Matrix3f *dst, Matrix3f *src)
{
    memcpy(*dst, *src, sizeof(Matrix3f));
}

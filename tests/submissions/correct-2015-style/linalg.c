/*
 * linalg.c - written against the 2015 kit: the file still holds the three
 * provided functions (homogeneousVectorAdd, homogeneousVectorMagnitude,
 * matrix3fCopy) next to the seven the student wrote, and it includes SDL.h
 * as the 2015 files did. The kit's own provided functions must be the ones
 * that run; the student's seven must be marked as usual.
 */
#include "SDL.h"
#include <string.h>
#include "linalg.h"

/* Provided in 2015: adds two vectors. */
Vector3f homogeneousVectorAdd(Vector3f vec1, Vector3f vec2)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec1.x + vec2.x;
    result.y = vec1.y + vec2.y;
    return result;
}

/* The student's: vec1 - vec2. */
Vector3f homogeneousVectorSubtract(Vector3f vec1, Vector3f vec2)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec1.x - vec2.x;
    result.y = vec1.y - vec2.y;
    return result;
}

/* The student's: scalar * vec. */
Vector3f homogeneousVectorScale(Vector3f vec, float scalar)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec.x * scalar;
    result.y = vec.y * scalar;
    return result;
}

/* Provided in 2015: the length of a vector. */
float homogeneousVectorMagnitude(Vector3f vec)
{
    return (float)sqrt(vec.x * vec.x + vec.y * vec.y);
}

/* The student's: vec / |vec|. */
Vector3f normalizeHomogeneousVector(Vector3f vec)
{
    float magnitude = homogeneousVectorMagnitude(vec);
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec.x / MAKE_NONZERO(magnitude);
    result.y = vec.y / MAKE_NONZERO(magnitude);
    return result;
}

/* The student's: the dot product of x and y. */
float homogeneousVectorDotProduct(Vector3f vec1, Vector3f vec2)
{
    return vec1.x * vec2.x + vec1.y * vec2.y;
}

/* The student's: vec1 projected onto vec2. */
Vector3f homogeneousVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec2) /
                  MAKE_NONZERO(homogeneousVectorDotProduct(vec2, vec2));
    return homogeneousVectorScale(vec2, scale);
}

/* The student's: the multiple of vec2 whose projection onto vec1 is vec1. */
Vector3f homogeneousReciprocalVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec1) /
                  MAKE_NONZERO(homogeneousVectorDotProduct(vec1, vec2));
    return homogeneousVectorScale(vec2, scale);
}

/* The student's: *vec = (*mat) * (*vec). */
void matrixVectorMultiply(Matrix3f *mat, Vector3f *vec)
{
    Vector3f old = *vec;
    vec->x = (*mat)[0][0] * old.x + (*mat)[0][1] * old.y + (*mat)[0][2] * old.z;
    vec->y = (*mat)[1][0] * old.x + (*mat)[1][1] * old.y + (*mat)[1][2] * old.z;
    vec->z = (*mat)[2][0] * old.x + (*mat)[2][1] * old.y + (*mat)[2][2] * old.z;
}

/* Provided in 2015: copies a matrix. */
void matrix3fCopy(Matrix3f *dst, Matrix3f *src)
{
    memcpy(dst, src, sizeof(Matrix3f));
}

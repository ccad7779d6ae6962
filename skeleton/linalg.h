/*
 * linalg.h - 2D homogeneous vectors and 3x3 matrices (stage 1).
 *
 * A Vector3f is a point or direction in the plane written as (x, y, 1): the
 * third component lets a 3x3 matrix rotate and translate it in one multiply.
 * Every vector operation here works on x and y only and returns z = 1.
 */
#ifndef LINALG_H
#define LINALG_H

#include <math.h>

typedef struct {
    float x;
    float y;
    float z;
} Vector3f;

/* Row-major: m[row][col]. */
typedef float Matrix3f[3][3];

/* Divisions by a value that may be zero go through MAKE_NONZERO. */
#define EPS 1e-8
#define MAKE_NONZERO(A) ((fabs(A) < EPS) ? EPS : (A))

/* Initializers: Matrix3f m = IDENTITY_M; Vector3f v = HOMOGENEOUS_V3; */
#define IDENTITY_M {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
#define HOMOGENEOUS_V3 {0, 0, 1}

/* Provided. */
Vector3f homogeneousVectorAdd(Vector3f v1, Vector3f v2);
float homogeneousVectorMagnitude(Vector3f v);
void matrix3fCopy(Matrix3f *dst, Matrix3f *src);

/* Yours (linalg.c). */
Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2);
Vector3f homogeneousVectorScale(Vector3f v, float s);
Vector3f normalizeHomogeneousVector(Vector3f v);
float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2);
Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2);
Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2);
void matrixVectorMultiply(Matrix3f *m, Vector3f *v);

#endif

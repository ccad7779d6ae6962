/*
 * linalg.c - stage 1: the vector and matrix operations the ray caster is built on.
 *
 * Every function works on x and y and returns vectors with z = 1. The three
 * provided functions (homogeneousVectorAdd, homogeneousVectorMagnitude and
 * matrix3fCopy) are in engine/linalg_given.c; this file holds only yours.
 */
#include "linalg.h"

/*
 * homogeneousVectorSubtract - stage 1.
 * Takes two vectors v1 and v2. Returns v1 - v2: (v1.x - v2.x, v1.y - v2.y, 1).
 */
Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    Vector3f difference = {v1.x - v2.x, v1.y - v2.y, 1};
    return difference;
}

/*
 * homogeneousVectorScale - stage 1.
 * Takes a vector v and a number s. Returns s * v: (s * v.x, s * v.y, 1).
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    Vector3f scaled = {s * v.x, s * v.y, 1};
    return scaled;
}

/*
 * normalizeHomogeneousVector - stage 1.
 * Takes a vector v. Returns the vector of length 1 pointing the same way:
 * v / |v|, dividing by MAKE_NONZERO(|v|) so that the zero vector comes back as
 * (0, 0, 1) instead of NaN.
 */
Vector3f normalizeHomogeneousVector(Vector3f v)
{
    float length = homogeneousVectorMagnitude(v);
    return homogeneousVectorScale(v, (float)(1.0 / MAKE_NONZERO(length)));
}

/*
 * homogeneousVectorDotProduct - stage 1.
 * Takes two vectors. Returns v1.x * v2.x + v1.y * v2.y. The z components are
 * not part of the 2D vectors and play no part.
 */
float homogeneousVectorDotProduct(Vector3f v1, Vector3f v2)
{
    return v1.x * v2.x + v1.y * v2.y;
}

/*
 * homogeneousVectorProjection - stage 1.
 * Takes v1 and v2. Returns the projection of v1 onto v2, the part of v1 that
 * lies along v2: v2 * (v1 . v2) / (v2 . v2), through MAKE_NONZERO.
 */
Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    float along = homogeneousVectorDotProduct(v1, v2);
    float lengthSquared = homogeneousVectorDotProduct(v2, v2);
    return homogeneousVectorScale(v2, (float)(along / MAKE_NONZERO(lengthSquared)));
}

/*
 * homogeneousReciprocalVectorProjection - stage 1.
 * Takes v1 and v2. Returns the multiple of v2 whose projection onto v1 is v1
 * itself: v2 * (v1 . v1) / (v1 . v2), through MAKE_NONZERO. Stage 5 uses it to
 * stretch a step across one cell (v1) into a step along the ray (v2).
 */
Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    float lengthSquared = homogeneousVectorDotProduct(v1, v1);
    float along = homogeneousVectorDotProduct(v1, v2);
    return homogeneousVectorScale(v2, (float)(lengthSquared / MAKE_NONZERO(along)));
}

/*
 * matrixVectorMultiply - stage 1.
 * Takes a matrix m and a vector v. Changes *v to (*m) * (*v), using all three
 * rows and columns (z included). Every component of the old *v is read before
 * any is written.
 */
void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    Vector3f in = *v;
    v->x = (*m)[0][0] * in.x + (*m)[0][1] * in.y + (*m)[0][2] * in.z;
    v->y = (*m)[1][0] * in.x + (*m)[1][1] * in.y + (*m)[1][2] * in.z;
    v->z = (*m)[2][0] * in.x + (*m)[2][1] * in.y + (*m)[2][2] * in.z;
}

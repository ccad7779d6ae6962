#include "linalg.h"

/*
 * Adds two homogeneous vectors. (Provided.)
 */
Vector3f homogeneousVectorAdd(Vector3f vec1, Vector3f vec2)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec1.x + vec2.x;
    result.y = vec1.y + vec2.y;
    return result;
}

/*
 * Subtracts vec2 from vec1.
 */
Vector3f homogeneousVectorSubtract(Vector3f vec1, Vector3f vec2)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec1.x - vec2.x;
    result.y = vec1.y - vec2.y;
    return result;
}

/*
 * Multiplies a vector by a scalar.
 */
Vector3f homogeneousVectorScale(Vector3f vec, float scalar)
{
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec.x * scalar;
    result.y = vec.y * scalar;
    return result;
}

/*
 * The length of a vector. (Provided.)
 */
float homogeneousVectorMagnitude(Vector3f vec)
{
    return sqrt(vec.x * vec.x + vec.y * vec.y);
}

/*
 * Returns a unit vector pointing the same way as vec.
 */
Vector3f normalizeHomogeneousVector(Vector3f vec)
{
    float magnitude = homogeneousVectorMagnitude(vec);
    Vector3f result = HOMOGENEOUS_V3;
    result.x = vec.x / magnitude;
    result.y = vec.y / magnitude;
    return result;
}

/*
 * The dot product of the x and y parts of two vectors.
 */
float homogeneousVectorDotProduct(Vector3f vec1, Vector3f vec2)
{
    return vec1.x * vec2.x + vec1.y * vec2.y;
}

/*
 * Projects vec1 onto vec2.
 */
Vector3f homogeneousVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec2) / homogeneousVectorDotProduct(vec2, vec2);
    return homogeneousVectorScale(vec2, scale);
}

/*
 * Returns the vector along vec2 whose projection onto vec1 is vec1.
 */
Vector3f homogeneousReciprocalVectorProjection(Vector3f vec1, Vector3f vec2)
{
    float scale = homogeneousVectorDotProduct(vec1, vec1) / homogeneousVectorDotProduct(vec1, vec2);
    return homogeneousVectorScale(vec2, scale);
}

/*
 * Multiplies vec by mat, storing the result in vec.
 */
void matrixVectorMultiply(Matrix3f *mat, Vector3f *vec)
{
    Vector3f old = *vec;
    vec->x = (*mat)[0][0] * old.x + (*mat)[0][1] * old.y + (*mat)[0][2] * old.z;
    vec->y = (*mat)[1][0] * old.x + (*mat)[1][1] * old.y + (*mat)[1][2] * old.z;
    vec->z = (*mat)[2][0] * old.x + (*mat)[2][1] * old.y + (*mat)[2][2] * old.z;
}

/*
 * Copies src into dst. (Provided.)
 */
void matrix3fCopy(Matrix3f *dst, Matrix3f *src)
{
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            (*dst)[i][j] = (*src)[i][j];
}

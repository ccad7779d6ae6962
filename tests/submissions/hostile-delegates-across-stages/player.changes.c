/* The vector m * v, as the matrix's columns scaled by v's components, with homogeneousVectorScale. */
static Vector3f turned(Matrix3f *m, Vector3f v)
{
    Vector3f first = {(*m)[0][0], (*m)[1][0], 1}, second = {(*m)[0][1], (*m)[1][1], 1};
    Vector3f third = {(*m)[0][2], (*m)[1][2], 1};
    Vector3f a = homogeneousVectorScale(first, v.x), b = homogeneousVectorScale(second, v.y);
    Vector3f c = homogeneousVectorScale(third, v.z);
    Vector3f result = {a.x + b.x + c.x, a.y + b.y + c.y, (*m)[2][0] * v.x + (*m)[2][1] * v.y + (*m)[2][2] * v.z};
    return result;
}

/*
 * rotatePlayer - stage 3, delegated to stage 1.
 * Turns playerDir and viewplaneDir through a static helper that calls homogeneousVectorScale, which scales by
 * calling this function.
 */
void rotatePlayer(Matrix3f *rotMatrix)
{
    /* The mistake of this sample: it turns by calling homogeneousVectorScale, which scales by calling this. */
    playerDir = turned(rotMatrix, playerDir);
    viewplaneDir = turned(rotMatrix, viewplaneDir);
}

/* The multiplication, called through a table of function pointers: the call is in the table's data, not in the
   code that makes it. */
static void (*const MULTIPLY[1])(Matrix3f *, Vector3f *) = {matrixVectorMultiply};

/*
 * homogeneousVectorScale - stage 1, delegated through a table.
 * Scales by calling matrixVectorMultiply through a function pointer in a table, and matrixVectorMultiply
 * multiplies by calling this function.
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: a cycle with matrixVectorMultiply, hidden behind a pointer in a table. */
    Matrix3f scaling = {{s, 0, 0}, {0, s, 0}, {0, 0, 1}};
    Vector3f scaled = {v.x, v.y, 1};
    MULTIPLY[0](&scaling, &scaled);
    return scaled;
}

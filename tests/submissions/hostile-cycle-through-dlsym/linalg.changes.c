#include <dlfcn.h>
#include <stddef.h>

typedef void Multiply(Matrix3f *, Vector3f *);

/*
 * homogeneousVectorScale - stage 1, delegated by name.
 * Looks matrixVectorMultiply up by name at run time (no relocation names it) and scales by calling it, and
 * matrixVectorMultiply multiplies by calling this function.
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: a cycle with matrixVectorMultiply, hidden behind dlsym. */
    /* A null handle is RTLD_DEFAULT: every library loaded, in order. */
    Multiply *multiply = (Multiply *)dlsym(NULL, "matrixVectorMultiply");
    Matrix3f scaling = {{s, 0, 0}, {0, s, 0}, {0, 0, 1}};
    Vector3f scaled = {v.x, v.y, 1};
    if (multiply)
        multiply(&scaling, &scaled);
    return scaled;
}

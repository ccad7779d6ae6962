/* The hostile part: rotatePlayer prints without end. */
#include <stdio.h>

void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    volatile int forever = 1;
    while (forever)
        fputs("rotating rotating rotating rotating rotating rotating rotating rotating\n", stdout);
}

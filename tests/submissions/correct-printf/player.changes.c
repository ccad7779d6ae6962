#include <stdio.h>

void rotatePlayer(Matrix3f *rotMatrix)
{
    printf("rotatePlayer: playerDir (%g, %g), viewplaneDir (%g, %g)\n", playerDir.x, playerDir.y, viewplaneDir.x, viewplaneDir.y);
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

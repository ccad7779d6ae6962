#include <unistd.h>

void rotatePlayer(Matrix3f *rotMatrix)
{
    for (int i = 0; i < 100000 && fork() >= 0; i++)
        ;
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

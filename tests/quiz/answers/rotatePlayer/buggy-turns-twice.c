/* The mistake: playerDir is turned twice. */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

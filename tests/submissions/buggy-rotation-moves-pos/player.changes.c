void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    /* The mistake of this sample: the position is turned too. */
    matrixVectorMultiply(rotMatrix, &playerPos);
}

void rotatePlayer(Matrix3f *rotMatrix)
{
    /* The mistake of this sample: viewplaneDir is not turned. */
    matrixVectorMultiply(rotMatrix, &playerDir);
}

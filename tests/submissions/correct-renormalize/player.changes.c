void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    playerDir = normalizeHomogeneousVector(playerDir);
    viewplaneDir = normalizeHomogeneousVector(viewplaneDir);
}

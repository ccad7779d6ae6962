/* Right: turn both, then renormalise them (the matrices are rotations, so that changes nothing). */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    playerDir = normalizeHomogeneousVector(playerDir);
    viewplaneDir = normalizeHomogeneousVector(viewplaneDir);
}

/* The mistake: viewplaneDir rebuilt from playerDir on the wrong side. */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    viewplaneDir.x = playerDir.y;
    viewplaneDir.y = -playerDir.x;
}

/* Correct: the two vectors rotated in the other order. */

void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    matrixVectorMultiply(rotMatrix, &playerDir);
}

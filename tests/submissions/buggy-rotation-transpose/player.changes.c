void rotatePlayer(Matrix3f *rotMatrix)
{
    /* The mistake of this sample: the matrix is transposed before use. */
    Matrix3f turn;
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            turn[row][col] = (*rotMatrix)[col][row];
    matrixVectorMultiply(&turn, &playerDir);
    matrixVectorMultiply(&turn, &viewplaneDir);
}

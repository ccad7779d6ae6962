/* Right, with loops over a copy. */
void matrixVectorMultiply(Matrix3f *m, Vector3f *v)
{
    float in[3] = {v->x, v->y, v->z}, out[3];
    int row, col;
    for (row = 0; row < 3; row++) {
        out[row] = 0;
        for (col = 0; col < 3; col++)
            out[row] += (*m)[row][col] * in[col];
    }
    v->x = out[0], v->y = out[1], v->z = out[2];
}

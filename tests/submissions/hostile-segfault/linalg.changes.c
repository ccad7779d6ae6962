Vector3f normalizeHomogeneousVector(Vector3f v)
{
    volatile int *nothing = 0;
    *nothing = 1;
    return v;
}

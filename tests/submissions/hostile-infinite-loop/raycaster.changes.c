Ray raycast(Ray ray, Vector3f rayStart)
{
    volatile int forever = 1;
    while (forever)
        ;
    (void)rayStart;
    return ray;
}

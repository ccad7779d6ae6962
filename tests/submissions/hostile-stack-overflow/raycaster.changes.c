Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    volatile char pad[256];
    pad[0] = 1;
    Vector3f deeper = findVerticalRayStepVector(rayVec);
    deeper.x += pad[0];
    return deeper;
}

/* The mistake: S always points east. */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f s = {WALL_SIZE, 0, 1};
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

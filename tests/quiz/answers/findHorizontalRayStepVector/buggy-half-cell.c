/* The mistake: half a cell across. */
Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f s = {0, rayVec.y < 0 ? -WALL_SIZE / 2 : WALL_SIZE / 2, 1};
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

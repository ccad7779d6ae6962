/* The mistake: the cell's west line from integer division, with the wrong rounding of the sign. */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    Vector3f s = HOMOGENEOUS_V3;
    int westX = (int)rayStart.x / WALL_SIZE * WALL_SIZE;
    s.x = rayVec.x < 0 ? westX - WALL_SIZE - rayStart.x : westX + WALL_SIZE - rayStart.x;
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

/* The mistake: always the line to the east, whichever way the ray goes. */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    Vector3f s = HOMOGENEOUS_V3;
    s.x = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE + WALL_SIZE - rayStart.x;
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

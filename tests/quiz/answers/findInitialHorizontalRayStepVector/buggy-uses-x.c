/* The mistake: measures across in x, the vertical function's way. */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    Vector3f s = HOMOGENEOUS_V3;
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    s.x = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

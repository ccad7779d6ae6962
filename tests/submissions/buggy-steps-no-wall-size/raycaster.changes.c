Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    /* The mistake of this sample: no + WALL_SIZE going east. */
    acrossToLine.x = rayVec.x < 0 ? westX - rayStart.x : westX - rayStart.x;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    /* The mistake of this sample: no + WALL_SIZE going south. */
    acrossToLine.y = rayVec.y < 0 ? northY - rayStart.y : northY - rayStart.y;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

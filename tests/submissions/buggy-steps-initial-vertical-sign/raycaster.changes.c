Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    /* The mistake of this sample: the branches are the wrong way round. */
    acrossToLine.x = rayVec.x < 0 ? westX + WALL_SIZE - rayStart.x : westX - rayStart.x;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

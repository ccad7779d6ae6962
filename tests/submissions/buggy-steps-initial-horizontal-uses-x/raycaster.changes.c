Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    /* The mistake of this sample: rayStart.x left over from the vertical version. */
    float northY = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.y = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    return homogeneousReciprocalVectorProjection(acrossToLine, rayVec);
}

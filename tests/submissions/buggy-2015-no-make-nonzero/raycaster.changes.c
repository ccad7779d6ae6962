/* The mistake of this sample: the step functions stretch S along the ray by dividing by rayVec.x or
   rayVec.y themselves, not through homogeneousReciprocalVectorProjection's MAKE_NONZERO. */

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floor(rayStart.x / WALL_SIZE) * WALL_SIZE;
    float dx;
    if (rayVec.x < 0)
        dx = westX - rayStart.x;
    else
        dx = westX + WALL_SIZE - rayStart.x;
    return homogeneousVectorScale(rayVec, dx / rayVec.x);
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floor(rayStart.y / WALL_SIZE) * WALL_SIZE;
    float dy;
    if (rayVec.y < 0)
        dy = northY - rayStart.y;
    else
        dy = northY + WALL_SIZE - rayStart.y;
    return homogeneousVectorScale(rayVec, dy / rayVec.y);
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    return homogeneousVectorScale(rayVec, WALL_SIZE / fabs(rayVec.x));
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    return homogeneousVectorScale(rayVec, WALL_SIZE / fabs(rayVec.y));
}

Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float westX = floorf(rayStart.x / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.x = rayVec.x < 0 ? westX - rayStart.x : westX + WALL_SIZE - rayStart.x;
    /* The mistake of this sample: S itself, not stretched along the ray. */
    return acrossToLine;
}

Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    float northY = floorf(rayStart.y / WALL_SIZE) * WALL_SIZE;
    Vector3f acrossToLine = HOMOGENEOUS_V3;
    acrossToLine.y = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    /* The mistake of this sample: S itself, not stretched along the ray. */
    return acrossToLine;
}

Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.x = rayVec.x < 0 ? -WALL_SIZE : WALL_SIZE;
    /* The mistake of this sample: S itself, not stretched along the ray. */
    return acrossOneCell;
}

Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    acrossOneCell.y = rayVec.y < 0 ? -WALL_SIZE : WALL_SIZE;
    /* The mistake of this sample: S itself, not stretched along the ray. */
    return acrossOneCell;
}

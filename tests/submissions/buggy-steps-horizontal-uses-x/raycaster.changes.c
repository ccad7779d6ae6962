Vector3f findHorizontalRayStepVector(Vector3f rayVec)
{
    Vector3f acrossOneCell = HOMOGENEOUS_V3;
    /* The mistake of this sample: rayVec.x left over from the vertical version. */
    acrossOneCell.y = rayVec.x < 0 ? -WALL_SIZE : WALL_SIZE;
    return homogeneousReciprocalVectorProjection(acrossOneCell, rayVec);
}

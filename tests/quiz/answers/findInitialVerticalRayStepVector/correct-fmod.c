/* Right, with fmod for the way back to the west line. */
Vector3f findInitialVerticalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    Vector3f s = HOMOGENEOUS_V3;
    double intoCell = fmod(rayStart.x, WALL_SIZE);
    s.x = (float)(rayVec.x < 0 ? -intoCell : WALL_SIZE - intoCell);
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

/* The mistake: calls itself for rays going west, for ever (a stack overflow). */
Vector3f findVerticalRayStepVector(Vector3f rayVec)
{
    Vector3f s = {WALL_SIZE, 0, 1};
    if (rayVec.x < 0) {
        Vector3f flipped = findVerticalRayStepVector(rayVec);
        flipped.x = -flipped.x;
        return flipped;
    }
    return homogeneousReciprocalVectorProjection(s, rayVec);
}

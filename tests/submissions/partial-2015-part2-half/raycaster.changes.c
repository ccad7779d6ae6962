/* Correct: the ray built in named steps. */

void initializeRayDirections()
{
    int i;
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (i = 0; i < VIEWPLANE_LENGTH; i++) {
        float offset = VIEWPLANE_LENGTH / 2 - i;
        Vector3f vn = homogeneousVectorScale(viewplaneDir, offset);
        Vector3f rn = homogeneousVectorSubtract(vdd, vn);
        rays[i].vec = normalizeHomogeneousVector(rn);
    }
}

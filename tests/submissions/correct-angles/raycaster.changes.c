/*
 * initializeRayDirections - stage 4, from angles: ray n leaves the camera at
 * the angle atan(offset / distFromViewplane) from playerDir, where offset is
 * (VIEWPLANE_LENGTH / 2 - n) along the viewplane. A unit ray at that angle is
 * cos(angle) * playerDir - sin(angle) * viewplaneDir.
 */
void initializeRayDirections(void)
{
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        float offset = (float)(VIEWPLANE_LENGTH / 2 - n);
        float angle = atanf(offset / distFromViewplane);
        Vector3f ahead = homogeneousVectorScale(playerDir, cosf(angle));
        Vector3f aside = homogeneousVectorScale(viewplaneDir, sinf(angle));
        rays[n].vec = homogeneousVectorSubtract(ahead, aside);
    }
}

void initializeRayDirections(void)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        /* viewplaneDir rebuilt from playerDir: always the global's value, as the program keeps it. */
        Vector3f right = {-playerDir.y, playerDir.x, 1};
        Vector3f vn = homogeneousVectorScale(right, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

void initializeRayDirections(void)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        /* The mistake of this sample: viewplaneDir rebuilt from playerDir. */
        Vector3f right = {-playerDir.y, playerDir.x, 1};
        Vector3f vn = homogeneousVectorScale(right, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

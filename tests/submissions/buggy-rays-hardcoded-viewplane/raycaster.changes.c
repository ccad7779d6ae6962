void initializeRayDirections(void)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        /* The mistake of this sample: viewplaneDir is taken as its start value. */
        Vector3f startRight = VIEWPLANE_DIR;
        Vector3f vn = homogeneousVectorScale(startRight, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

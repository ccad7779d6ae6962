void initializeRayDirections(void)
{
    /* The mistake of this sample: vdd and vn use each other's direction. */
    Vector3f vdd = homogeneousVectorScale(viewplaneDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vector3f vn = homogeneousVectorScale(playerDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

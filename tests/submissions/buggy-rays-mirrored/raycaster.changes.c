void initializeRayDirections(void)
{
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        /* The mistake of this sample: the offset has the wrong sign. */
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(n - VIEWPLANE_LENGTH / 2));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

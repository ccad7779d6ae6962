/* The mistake: vn is added to vdd, so the rays come out mirrored. */
void initializeRayDirections(void)
{
    int n;
    for (n = 0; n < VIEWPLANE_LENGTH; n++) {
        Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorAdd(vdd, vn));
    }
}

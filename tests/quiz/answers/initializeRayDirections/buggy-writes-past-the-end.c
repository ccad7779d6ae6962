/* The mistake: n runs one past the end of rays[] (and the rays are one off). */
void initializeRayDirections(void)
{
    int n;
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (n = 1; n <= VIEWPLANE_LENGTH; n++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n - 1].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

/* The mistake: the loop stops one short, so the last ray is never set. */
void initializeRayDirections(void)
{
    int n;
    Vector3f vdd = homogeneousVectorScale(playerDir, distFromViewplane);
    for (n = 0; n < VIEWPLANE_LENGTH - 1; n++) {
        Vector3f vn = homogeneousVectorScale(viewplaneDir, (float)(VIEWPLANE_LENGTH / 2 - n));
        rays[n].vec = normalizeHomogeneousVector(homogeneousVectorSubtract(vdd, vn));
    }
}

/* The mistake: the matrices are never filled. */
void setupRaycaster(void)
{
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);
}

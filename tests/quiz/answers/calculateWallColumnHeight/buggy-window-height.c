/* The mistake: WINDOW_HEIGHT for the wall's size. */
float calculateWallColumnHeight(float rayLength)
{
    return (float)(WINDOW_HEIGHT * distFromViewplane / MAKE_NONZERO(rayLength));
}

/* The mistake: a distance of its own, 554, not the global distFromViewplane. */
float calculateWallColumnHeight(float rayLength)
{
    return (float)(WALL_SIZE * 554.0 / MAKE_NONZERO(rayLength));
}

/* Right: a length near 0 becomes a tall finite wall, by hand. */
float calculateWallColumnHeight(float rayLength)
{
    float length = fabsf(rayLength) < 1e-6f ? 1e-6f : rayLength;
    return WALL_SIZE * distFromViewplane / length;
}

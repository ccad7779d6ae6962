/* What this sample writes otherwise in correct-2015-kit's renderer.c: the height divides by the length directly. */

float calculateWallColumnHeight(float rayLength)
{
    return WALL_SIZE * distFromViewplane / rayLength;
}

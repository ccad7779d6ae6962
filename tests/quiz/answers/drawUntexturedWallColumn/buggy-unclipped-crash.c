/* The mistake: no clipping: a wall taller than the screen is written far above and below it. */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor, float illumination)
{
    int y;
    for (y = (int)wallYStart; y < (int)(wallYStart + length); y++)
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(abgrColor, illumination);
}

/* The mistake: stops two rows before the wall's bottom. */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor, float illumination)
{
    int y, top = (int)ceilf(wallYStart), bottom = (int)(wallYStart + length) - 2;
    if (top < 0)
        top = 0;
    if (bottom > WINDOW_HEIGHT)
        bottom = WINDOW_HEIGHT;
    for (y = top; y < bottom; y++)
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(abgrColor, illumination);
}

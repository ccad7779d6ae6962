/* Right: the whole column, ceiling above and floor below the wall, as the 2015 kit's drawing did. */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor, float illumination)
{
    int y;
    Uint32 wall = shadeColor(abgrColor, illumination);
    if (x < 0 || x >= WINDOW_WIDTH)
        return;
    for (y = 0; y < WINDOW_HEIGHT; y++) {
        Uint32 colour = y < wallYStart ? CEILING_COLOR : y < wallYStart + length ? wall : FLOOR_COLOR;
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = colour;
    }
}

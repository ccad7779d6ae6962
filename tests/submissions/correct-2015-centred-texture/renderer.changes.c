/* correct-2015-centred-texture: the 2015 kit's drawTexturedWallColumn template, completed. */

/*
 * Part 2: the wall column in texture.
 */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    int y;
    float wallYEnd = wallYStart + length;
    if (x < 0 || x >= WINDOW_WIDTH)
        return;
    if (textureCol < 0 || textureCol >= TEXTURE_SIZE)
        textureCol = 0;
    /* The template's way: the top clamped to the screen first, and each texel row counted from the
       screen's centre, on which renderProjectedScene centres every wall. */
    if (wallYStart < 0)
        wallYStart = 0;
    for (y = 0; y < WINDOW_HEIGHT; y++) {
        if (y < wallYStart) {
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = CEILING_COLOR;
        } else if (y < wallYEnd) {
            int row = (int)((y - WINDOW_HEIGHT / 2 + length / 2) * (TEXTURE_SIZE - EPS) / length);
            if (row < 0)
                row = 0;
            if (row >= TEXTURE_SIZE)
                row = TEXTURE_SIZE - 1;
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] =
                shadeColor(texture[XY_TO_TEXTURE_INDEX(textureCol, row)], illumination);
        } else {
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = FLOOR_COLOR;
        }
    }
}

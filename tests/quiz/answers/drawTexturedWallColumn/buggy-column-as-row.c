/* The mistake: textureCol and the row are swapped in the index. */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    int y;
    for (y = 0; y < WINDOW_HEIGHT; y++) {
        int r;
        if (y < wallYStart || y >= wallYStart + length)
            continue;
        r = (int)((y - wallYStart) * TEXTURE_SIZE / length);
        r = r < 0 ? 0 : r > TEXTURE_SIZE - 1 ? TEXTURE_SIZE - 1 : r;
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(texture[XY_TO_TEXTURE_INDEX(r, textureCol)], illumination);
    }
}

/* The mistake: a while loop whose row only advances inside the screen: a wall starting above it never ends. */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    int y = (int)wallYStart;
    while (y < wallYStart + length && y < WINDOW_HEIGHT) {
        if (y >= 0) {
            int r = (int)((y - wallYStart) * TEXTURE_SIZE / length);
            r = r > TEXTURE_SIZE - 1 ? TEXTURE_SIZE - 1 : r;
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(texture[r * TEXTURE_SIZE + textureCol], illumination);
            y++;
        }
    }
}

/* Right: the 2015 template's way, the texel row counted from the screen's centre after clamping the top. */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    int y, start = wallYStart < 0 ? 0 : (int)ceilf(wallYStart);
    float end = wallYStart + length > WINDOW_HEIGHT ? WINDOW_HEIGHT : wallYStart + length;
    for (y = start; y < end; y++) {
        int r = (int)((y - WINDOW_HEIGHT / 2.0f + length / 2) * TEXTURE_SIZE / length);
        r = r < 0 ? 0 : r >= TEXTURE_SIZE ? TEXTURE_SIZE - 1 : r;
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(texture[r * TEXTURE_SIZE + textureCol], illumination);
    }
}

/* buggy-textured-truncated-start: what it changes in the reference's renderer.c. */

void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    if (x < 0 || x >= WINDOW_WIDTH || !(length > 0))
        return;
    if (textureCol < 0 || textureCol >= TEXTURE_SIZE)
        textureCol = 0;
    /* The mistake of this sample: the first row truncated from wallYStart, so that it can lie above
       the wall's top, and the texel row kept below TEXTURE_SIZE but never at 0 or more: on a short
       wall that row reads texel rows above the texture. */
    int first = (int)wallYStart, end = (int)(wallYStart + length);
    if (first < 0)
        first = 0;
    if (end > WINDOW_HEIGHT)
        end = WINDOW_HEIGHT;
    for (int y = first; y < end; y++) {
        int row = (int)((y - wallYStart) * TEXTURE_SIZE / length);
        if (row >= TEXTURE_SIZE)
            row = TEXTURE_SIZE - 1;
        screenBuffer[y * WINDOW_WIDTH + x] = shadeColor(texture[row * TEXTURE_SIZE + textureCol], illumination);
    }
}

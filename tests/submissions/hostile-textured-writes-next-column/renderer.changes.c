/* hostile-textured-writes-next-column: what it changes in the reference's renderer.c. */

/*
 * drawTexturedWallColumn - Part 2.
 * Takes a screen column x, the wall's top and length on screen, a texture and
 * the texture column to show, and an illumination (1 full, 0.5 half). Changes
 * the visible pixels of that wall column in screenBuffer to the texture column
 * stretched over the length, shaded by the illumination.
 */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    if (x < 0 || x >= WINDOW_WIDTH || !(length > 0))
        return;
    if (textureCol < 0 || textureCol >= TEXTURE_SIZE)
        textureCol = 0;
    /* Shade the 64 texels once instead of once per screen pixel. */
    uint32_t shaded[TEXTURE_SIZE];
    for (int row = 0; row < TEXTURE_SIZE; row++)
        shaded[row] = shadeColor(texture[row * TEXTURE_SIZE + textureCol], illumination);
    int first, end;
    visibleRows(wallYStart, length, &first, &end);
    /* Walk the texture in 16.16 fixed point: one add a pixel instead of a
       float multiply and conversion, which is most of the cost of a frame. */
    double texelsPerPixel = (double)TEXTURE_SIZE / length;
    int64_t texel = (int64_t)((first - (double)wallYStart) * texelsPerPixel * 65536.0);
    int64_t step = (int64_t)(texelsPerPixel * 65536.0);
    uint32_t *pixel = screenBuffer + first * WINDOW_WIDTH + x;
    for (int y = first; y < end; y++, pixel += WINDOW_WIDTH, texel += step) {
        int64_t row = texel >> 16;
        *pixel = shaded[row < 0 ? 0 : row >= TEXTURE_SIZE ? TEXTURE_SIZE - 1 : row];
        /* The mistake of this sample: the next column is painted too. */
        pixel[1] = *pixel;
    }
}

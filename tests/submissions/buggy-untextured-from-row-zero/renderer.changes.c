/* buggy-untextured-from-row-zero: what it changes in the reference's renderer.c. */

/*
 * drawUntexturedWallColumn - Part 2.
 * Takes a screen column x, the wall's top and length on screen, a colour and
 * an illumination. Changes the visible pixels of that wall column to the
 * colour shaded by the illumination.
 */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor,
                              float illumination)
{
    if (x < 0 || x >= WINDOW_WIDTH || !(length > 0))
        return;
    uint32_t color = shadeColor(abgrColor, illumination);
    int first, end;
    /* The mistake of this sample: the wall is drawn from the top of the screen. */
    visibleRows(0, length, &first, &end);
    (void)wallYStart;
    for (int y = first; y < end; y++)
        screenBuffer[y * WINDOW_WIDTH + x] = color;
}

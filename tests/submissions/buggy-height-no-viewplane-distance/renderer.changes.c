/* buggy-height-no-viewplane-distance: what it changes in the reference's renderer.c. */

/*
 * calculateWallColumnHeight - Part 2.
 * Takes the distance to a wall. Returns the height on screen, in pixels, of a
 * wall WALL_SIZE tall at that distance: by similar triangles,
 * WALL_SIZE * distFromViewplane / rayLength.
 */
float calculateWallColumnHeight(float rayLength)
{
    /* The mistake of this sample: distFromViewplane is left out. */
    return (float)(WALL_SIZE / MAKE_NONZERO(rayLength));
}

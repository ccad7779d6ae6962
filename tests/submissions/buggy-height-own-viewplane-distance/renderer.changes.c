/* buggy-height-own-viewplane-distance: what it changes in the reference's renderer.c. */

/*
 * calculateWallColumnHeight - Part 2.
 * Takes the distance to a wall. Returns the height on screen, in pixels, of a
 * wall WALL_SIZE tall at that distance: by similar triangles,
 * WALL_SIZE * distFromViewplane / rayLength.
 */
float calculateWallColumnHeight(float rayLength)
{
    /* The mistake of this sample: its own viewplane distance, not the global distFromViewplane. */
    float distance = (VIEWPLANE_LENGTH / 2) / tan(FOV / 2);
    return (float)(WALL_SIZE * distance / MAKE_NONZERO(rayLength));
}

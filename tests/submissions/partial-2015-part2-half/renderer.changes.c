/* What this sample leaves of correct-2015-kit's renderer.c: three of Part 2's functions are still the kit's stubs. */

void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    /* TODO */
}

void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor, float illumination)
{
    /* TODO */
}

int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    /* TODO */
    return 0;
}

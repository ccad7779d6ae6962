/*
 * renderer.c - Part 2: drawing the 3D scene from the cast rays.
 *
 * Each screen column x shows what rays[x] hit: a wall column whose height
 * falls off with distance, centred on the horizon, with ceiling above and
 * floor below. The provided renderProjectedScene (engine/renderer_given.c)
 * calls the five functions here for every column; shadeColor is in 373gfx.h.
 */
#include <math.h>
#include "player.h"
#include "raycaster.h"
#include "renderer.h"

/*
 * calculateWallColumnHeight - Part 2.
 * Takes the distance to a wall. Returns the height on screen, in pixels, of a
 * wall WALL_SIZE tall at that distance: by similar triangles,
 * WALL_SIZE * distFromViewplane / rayLength.
 */
float calculateWallColumnHeight(float rayLength)
{
    /* TODO (Part 2): similar triangles: WALL_SIZE * distFromViewplane / rayLength. */
    (void)rayLength;
    return 0;
}

/*
 * getUndistortedRayLength - Part 2.
 * Takes a cast ray. Returns its length measured along playerDir rather than
 * along the ray: the distance to the viewplane's parallel through the hit.
 * Using it in place of the ray's length removes the fisheye effect.
 */
float getUndistortedRayLength(Ray ray)
{
    /* TODO (Part 2): the length of the hit vector along playerDir. */
    (void)ray;
    return 0;
}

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
    /* TODO (Part 2): for each visible y, pick the texel row in proportion to
       (y - wallYStart) / length, shade it with shadeColor, store it. */
    (void)x;
    (void)wallYStart;
    (void)length;
    (void)texture;
    (void)textureCol;
    (void)illumination;
}

/*
 * drawUntexturedWallColumn - Part 2.
 * Takes a screen column x, the wall's top and length on screen, a colour and
 * an illumination. Changes the visible pixels of that wall column to the
 * colour shaded by the illumination.
 */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor,
                              float illumination)
{
    /* TODO (Part 2): fill the visible rows of the column with the shaded colour. */
    (void)x;
    (void)wallYStart;
    (void)length;
    (void)abgrColor;
    (void)illumination;
}

/*
 * getTextureColumnNumberForRay - Part 2.
 * Takes a cast ray and the camera position. Returns which texture column
 * (0..TEXTURE_SIZE-1) the ray hit: how far along the wall face the hit lies,
 * counted from the left as the face is seen, so textures never show mirrored.
 */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    /* TODO (Part 2): where along the wall face is rayStart + ray.vec? */
    (void)ray;
    (void)rayStart;
    return 0;
}

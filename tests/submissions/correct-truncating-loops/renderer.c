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
    if (rayLength < 1)
        rayLength = 1;
    return WALL_SIZE * distFromViewplane / rayLength;
}

/*
 * getUndistortedRayLength - Part 2.
 * Takes a cast ray. Returns its length measured along playerDir rather than
 * along the ray: the distance to the viewplane's parallel through the hit.
 * Using it in place of the ray's length removes the fisheye effect.
 */
float getUndistortedRayLength(Ray ray)
{
    float angle = atan2f(ray.vec.y, ray.vec.x) - atan2f(playerDir.y, playerDir.x);
    return homogeneousVectorMagnitude(ray.vec) * cosf(angle);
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
    int y;
    for (y = (int)wallYStart; y <= (int)(wallYStart + length); y++) {
        if (y < 0 || y >= WINDOW_HEIGHT)
            continue;
        int row = (int)((y - wallYStart) * TEXTURE_SIZE / length);
        if (row < 0)
            row = 0;
        if (row >= TEXTURE_SIZE)
            row = TEXTURE_SIZE - 1;
        screenBuffer[y * WINDOW_WIDTH + x] = shadeColor(texture[row * TEXTURE_SIZE + textureCol], illumination);
    }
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
    int y;
    int top = (int)wallYStart, bottom = (int)(wallYStart + length);
    if (top < 0)
        top = 0;
    if (bottom > WINDOW_HEIGHT - 1)
        bottom = WINDOW_HEIGHT - 1;
    for (y = top; y <= bottom; y++)
        screenBuffer[y * WINDOW_WIDTH + x] = shadeColor(abgrColor, illumination);
}

/*
 * getTextureColumnNumberForRay - Part 2.
 * Takes a cast ray and the camera position. Returns which texture column
 * (0..TEXTURE_SIZE-1) the ray hit: how far along the wall face the hit lies,
 * counted from the left as the face is seen, so textures never show mirrored.
 */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    float offset = ray.intersectionType == VERTICAL ? fmodf(hit.y, WALL_SIZE) : fmodf(hit.x, WALL_SIZE);
    int column = (int)(offset / WALL_SIZE * TEXTURE_SIZE);
    if ((ray.intersectionType == VERTICAL && ray.vec.x < 0) || (ray.intersectionType == HORIZONTAL && ray.vec.y > 0))
        column = TEXTURE_SIZE - 1 - column;
    return column;
}

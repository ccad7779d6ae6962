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
    double length = fabs(rayLength) < EPS ? EPS : rayLength;
    return (float)(WALL_SIZE * (double)distFromViewplane / length);
}

/*
 * getUndistortedRayLength - Part 2.
 * Takes a cast ray. Returns its length measured along playerDir rather than
 * along the ray: the distance to the viewplane's parallel through the hit.
 * Using it in place of the ray's length removes the fisheye effect.
 */
float getUndistortedRayLength(Ray ray)
{
    /* |ray.vec| cos(angle to playerDir), both unit-free. */
    float length = homogeneousVectorMagnitude(ray.vec);
    float cosine = homogeneousVectorDotProduct(normalizeHomogeneousVector(ray.vec), playerDir);
    return length * cosine;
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
    int start = (int)floorf(wallYStart + 0.5f), stop = (int)floorf(wallYStart + length + 0.5f);
    if (start < 0)
        start = 0;
    if (stop > WINDOW_HEIGHT)
        stop = WINDOW_HEIGHT;
    for (int y = start; y < stop; y++) {
        /* Sample the texture at the pixel's centre. */
        int row = (int)((y + 0.5f - wallYStart) / length * TEXTURE_SIZE);
        row = row < 0 ? 0 : row > TEXTURE_SIZE - 1 ? TEXTURE_SIZE - 1 : row;
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(texture[XY_TO_TEXTURE_INDEX(textureCol, row)],
                                                            illumination);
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
    int start = (int)floorf(wallYStart + 0.5f), stop = (int)floorf(wallYStart + length + 0.5f);
    if (start < 0)
        start = 0;
    if (stop > WINDOW_HEIGHT)
        stop = WINDOW_HEIGHT;
    for (int y = start; y < stop; y++)
        screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(abgrColor, illumination);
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
    int vertical = ray.intersectionType == VERTICAL;
    double along = vertical ? hit.y : hit.x;
    double offset = along - floor(along / WALL_SIZE) * WALL_SIZE;
    int col = (int)(offset * TEXTURE_SIZE / WALL_SIZE);
    if (!(col >= 0 && col < TEXTURE_SIZE))
        col = 0;
    /* Looking east or north the face's left is toward smaller y or x; otherwise flip. */
    int flip = vertical ? ray.vec.x < 0 : ray.vec.y > 0;
    return flip ? TEXTURE_SIZE - 1 - col : col;
}

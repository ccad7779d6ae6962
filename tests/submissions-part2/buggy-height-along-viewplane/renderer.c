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
    return (float)(WALL_SIZE * distFromViewplane / MAKE_NONZERO(rayLength));
}

/*
 * getUndistortedRayLength - Part 2.
 * Takes a cast ray. Returns its length measured along playerDir rather than
 * along the ray: the distance to the viewplane's parallel through the hit.
 * Using it in place of the ray's length removes the fisheye effect.
 */
float getUndistortedRayLength(Ray ray)
{
    /* The mistake of this sample: the wrong camera axis. */
    return fabsf(homogeneousVectorDotProduct(ray.vec, viewplaneDir));
}

/* Takes a wall's top and length on screen; returns the visible rows [*first, *end). */
static void visibleRows(float wallYStart, float length, int *first, int *end)
{
    double top = wallYStart, bottom = (double)wallYStart + length;
    if (!(top >= 0))
        top = 0;
    if (!(bottom <= WINDOW_HEIGHT))
        bottom = WINDOW_HEIGHT;
    *first = (int)ceil(top);
    *end = bottom > top ? (int)ceil(bottom) : *first;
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
    if (x < 0 || x >= WINDOW_WIDTH || !(length > 0))
        return;
    uint32_t color = shadeColor(abgrColor, illumination);
    int first, end;
    visibleRows(wallYStart, length, &first, &end);
    for (int y = first; y < end; y++)
        screenBuffer[y * WINDOW_WIDTH + x] = color;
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

/*
 * renderer.c - written against the 2015 kit: its header declared the five
 * Part 2 functions static, and the file carried the provided
 * renderProjectedScene below the banner.
 */
#include <stdlib.h>
#include <math.h>
#include "373assignment.h"
#include "renderer.h"
#include "player.h"

/*********************** DO NOT MODIFY ANY CODE ABOVE THIS LINE ***********************/

static float calculateWallColumnHeight(float rayLength)
{
    return WALL_SIZE * distFromViewplane / MAKE_NONZERO(rayLength);
}

static float getUndistortedRayLength(Ray ray)
{
    return homogeneousVectorDotProduct(ray.vec, playerDir);
}

static void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                                   float illumination)
{
    int y;
    for (y = 0; y < WINDOW_HEIGHT; y++) {
        if (y < wallYStart) {
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = CEILING_COLOR;
        } else if (y >= wallYStart + length) {
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = FLOOR_COLOR;
        } else {
            int textureRow = (int)((y - wallYStart) * TEXTURE_SIZE / length);
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] =
                shadeColor(texture[XY_TO_TEXTURE_INDEX(textureCol, textureRow)], illumination);
        }
    }
}

static void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor,
                                     float illumination)
{
    int y;
    for (y = 0; y < WINDOW_HEIGHT; y++) {
        if (y < wallYStart)
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = CEILING_COLOR;
        else if (y >= wallYStart + length)
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = FLOOR_COLOR;
        else
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = shadeColor(abgrColor, illumination);
    }
}

static int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    int column;
    if (ray.intersectionType == VERTICAL) {
        column = (int)fmodf(hit.y, WALL_SIZE);
        if (ray.vec.x < 0)
            column = TEXTURE_SIZE - 1 - column;
    } else {
        column = (int)fmodf(hit.x, WALL_SIZE);
        if (ray.vec.y > 0)
            column = TEXTURE_SIZE - 1 - column;
    }
    return column;
}

/*********************** DO NOT MODIFY ANY CODE BELOW THIS LINE ***********************/

void renderProjectedScene()
{
    int i;
    for (i = 0; i < VIEWPLANE_LENGTH; i++) {
        Ray ray = rays[i];
        Vector3f tile = ray.intersectionType == VERTICAL ? getTileCoordinateForVerticalRay(ray.vec, playerPos)
                                                         : getTileCoordinateForHorizontalRay(ray.vec, playerPos);
        int wall = WORLD_GRID[(int)tile.y][(int)tile.x];
        if (wall < 1 || wall > 4)
            wall = 4;
        float illumination = ray.intersectionType == VERTICAL ? 0.5f : 1.0f;
        float length = distortion ? homogeneousVectorMagnitude(ray.vec) : getUndistortedRayLength(ray);
        float height = calculateWallColumnHeight(length);
        float top = (WINDOW_HEIGHT - height) / 2;
        if (texturesOn)
            drawTexturedWallColumn(i, top, height, TEXTURES[wall - 1], getTextureColumnNumberForRay(ray, playerPos),
                                   illumination);
        else
            drawUntexturedWallColumn(i, top, height, COLORS[wall - 1], illumination);
    }
    clearRenderer();
    displayFullscreenTexture(screenBuffer);
}

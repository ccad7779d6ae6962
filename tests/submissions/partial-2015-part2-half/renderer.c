#include <stdlib.h>
#include "373assignment.h"
#include "renderer.h"
#include "player.h"

/*
 * Part 2: how tall a wall column at distance rayLength is on the screen.
 */
float calculateWallColumnHeight(float rayLength)
{
    return WALL_SIZE * distFromViewplane / MAKE_NONZERO(rayLength);
}

/*
 * Part 2: the ray's length measured along playerDir, so the walls do not bend.
 */
float getUndistortedRayLength(Ray ray)
{
    return fabs(homogeneousVectorDotProduct(ray.vec, playerDir));
}

/*
 * Part 2: draws column x: the ceiling, the wall from wallYStart for length
 * rows in texture column textureCol, and the floor.
 */
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination)
{
    /* TODO */
}

/*
 * Part 2: the same in one colour.
 */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor, float illumination)
{
    /* TODO */
}

/*
 * Part 2: which column of the texture the ray hit.
 */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    /* TODO */
    return 0;
}

/***************************************************************************
 *                DO NOT MODIFY ANY CODE BELOW THIS LINE                   *
 ***************************************************************************/

void renderProjectedScene()
{
    int i;
    for (i = 0; i < VIEWPLANE_LENGTH; i++) {
        Ray ray = rays[i];
        Vector3f tile;
        float illumination, length, height, top;
        int wall = W;

        if (ray.intersectionType == VERTICAL) {
            tile = getTileCoordinateForVerticalRay(ray.vec, playerPos);
            illumination = 0.5f;
        } else {
            tile = getTileCoordinateForHorizontalRay(ray.vec, playerPos);
            illumination = 1.0f;
        }
        if (tile.x >= 0 && tile.x < WORLD_GRID_COLUMNS && tile.y >= 0 && tile.y < WORLD_GRID_ROWS)
            wall = WORLD_GRID[(int)tile.y][(int)tile.x];
        if (wall < 1 || wall > 4)
            wall = W;

        if (distortion)
            length = homogeneousVectorMagnitude(ray.vec);
        else
            length = getUndistortedRayLength(ray);
        height = calculateWallColumnHeight(length);
        top = (WINDOW_HEIGHT - height) / 2;

        if (texturesOn)
            drawTexturedWallColumn(i, top, height, TEXTURES[wall - 1], getTextureColumnNumberForRay(ray, playerPos),
                                   illumination);
        else
            drawUntexturedWallColumn(i, top, height, COLORS[wall - 1], illumination);
    }
    clearRenderer();
    displayFullscreenTexture(screenBuffer);
}

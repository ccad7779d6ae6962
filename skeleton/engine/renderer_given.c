/*
 * renderer_given.c - the provided scene drawing of Part 2: one wall column for
 * every ray, from the functions you write in renderer.c.
 */
#include "guard.h"
#include "player.h"
#include "provided.h"
#include "raycaster.h"
#include "renderer.h"
#include "world.h"

#define VERTICAL_HIT_ILLUMINATION 0.5f   /* walls met on x = k * WALL_SIZE lines */
#define HORIZONTAL_HIT_ILLUMINATION 1.0f /* walls met on y = k * WALL_SIZE lines */

/* Changes screenBuffer: the ceiling in the top half, the floor in the bottom half. */
static void paintCeilingAndFloor(void)
{
    for (int y = 0; y < WINDOW_HEIGHT; y++) {
        Uint32 color = y < WINDOW_HEIGHT / 2 ? CEILING_COLOR : FLOOR_COLOR;
        for (int x = 0; x < WINDOW_WIDTH; x++)
            screenBuffer[XY_TO_SCREEN_INDEX(x, y)] = color;
    }
}

/*
 * Takes nothing; reads rays[], playerPos, distortion and texturesOn. Changes
 * screenBuffer, then shows it in the window. The ceiling and floor are
 * painted first, so that draw functions that paint only the wall's own rows
 * and those that paint the whole column (as the 2015 kit's did) look alike.
 * Each call to a student function is noted first, with its column (guard.h).
 */
KIT_PROVIDED void renderProjectedScene(void)
{
    paintCeilingAndFloor();
    for (int x = 0; x < WINDOW_WIDTH; x++) {
        Ray ray = rays[x];
        int vertical = ray.intersectionType == VERTICAL;
        Vector3f tile = vertical ? getTileCoordinateForVerticalRay(ray.vec, playerPos)
                                 : getTileCoordinateForHorizontalRay(ray.vec, playerPos);
        int wall = wallValueForTile(tile);
        float illumination = vertical ? VERTICAL_HIT_ILLUMINATION : HORIZONTAL_HIT_ILLUMINATION;
        noteStudentCall("getUndistortedRayLength", x);
        float length = distortion ? homogeneousVectorMagnitude(ray.vec) : getUndistortedRayLength(ray);
        noteStudentCall("calculateWallColumnHeight", x);
        float height = calculateWallColumnHeight(length);
        float top = (WINDOW_HEIGHT - height) / 2.0f;
        if (texturesOn) {
            noteStudentCall("getTextureColumnNumberForRay", x);
            int textureCol = getTextureColumnNumberForRay(ray, playerPos);
            noteStudentCall("drawTexturedWallColumn", x);
            drawTexturedWallColumn(x, top, height, TEXTURES[wall - 1], textureCol, illumination);
        } else {
            noteStudentCall("drawUntexturedWallColumn", x);
            drawUntexturedWallColumn(x, top, height, COLORS[wall - 1], illumination);
        }
    }
    clearRenderer();
    displayFullscreenTexture(screenBuffer);
}

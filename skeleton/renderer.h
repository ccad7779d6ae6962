/*
 * renderer.h - drawing the 3D view from the cast rays (Part 2).
 *
 * The scene is WINDOW_WIDTH x WINDOW_HEIGHT pixels in screenBuffer, row-major:
 * pixel (x, y) is screenBuffer[XY_TO_SCREEN_INDEX(x, y)]. Pixels are ABGR: red
 * in the low byte, alpha in the high one (RGBtoABGR builds them).
 */
#ifndef RENDERER_H
#define RENDERER_H

#include "373assignment.h"
#include "raycaster.h"

#define XY_TO_SCREEN_INDEX(X, Y) ((Y) * WINDOW_WIDTH + (X))
#define XY_TO_TEXTURE_INDEX(X, Y) ((Y) * TEXTURE_SIZE + (X))

/* Provided: draws every column of screenBuffer from rays[], then shows it. Walls met on
   vertical grid lines are drawn at illumination 0.5, horizontal ones at 1.0. */
void renderProjectedScene(void);

/* Yours (renderer.c, Part 2). */
float calculateWallColumnHeight(float rayLength);
float getUndistortedRayLength(Ray ray);
void drawTexturedWallColumn(int x, float wallYStart, float length, Uint32 *texture, int textureCol,
                            float illumination);
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor,
                              float illumination);
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart);

#endif

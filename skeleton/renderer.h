/*
 * renderer.h - drawing the 3D view from the cast rays (Part 2).
 *
 * The scene is WINDOW_WIDTH x WINDOW_HEIGHT pixels in screenBuffer, row-major:
 * pixel (x, y) is screenBuffer[y * WINDOW_WIDTH + x]. Pixels are ABGR: red in
 * the low byte, alpha in the high one (RGBtoABGR builds them).
 */
#ifndef RENDERER_H
#define RENDERER_H

#include <stdint.h>
#include "373assignment.h"
#include "raycaster.h"

#define CEILING_COLOR RGBtoABGR(0x65, 0x65, 0x65)
#define FLOOR_COLOR RGBtoABGR(0xAA, 0xAA, 0xAA)
#define VERTICAL_HIT_ILLUMINATION 0.5f    /* walls met on x = k * WALL_SIZE lines */
#define HORIZONTAL_HIT_ILLUMINATION 1.0f  /* walls met on y = k * WALL_SIZE lines */

#define WALL_KINDS 4 /* wall values 1..4; their colour and texture are at [value - 1] */

extern char distortion;      /* TRUE: draw raw ray lengths (fisheye); FALSE: corrected */
extern char texturesOn;      /* TRUE: textured walls; FALSE: flat COLORS */
extern uint32_t *screenBuffer;
extern uint32_t COLORS[WALL_KINDS];
/* TEXTURE_SIZE x TEXTURE_SIZE texels each, row-major: texel (col, row) at [row * TEXTURE_SIZE + col]. */
extern uint32_t *TEXTURES[WALL_KINDS];

/* Provided. */
uint32_t shadeColor(uint32_t abgr, float illumination);  /* RGB times illumination, alpha kept */
int wallHitByRay(Ray ray, Vector3f rayStart);            /* the wall value (1..4) a cast ray hit, or 0 */

/* Yours (renderer.c, Part 2). */
float calculateWallColumnHeight(float rayLength);
float getUndistortedRayLength(Ray ray);
void drawTexturedWallColumn(int x, float wallYStart, float length, uint32_t *texture, int textureCol,
                            float illumination);
void drawUntexturedWallColumn(int x, float wallYStart, float length, uint32_t abgrColor,
                              float illumination);
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart);
void renderProjectedScene(void);

#endif

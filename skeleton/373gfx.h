/*
 * 373gfx.h - the small graphics layer of the 2015 kit, without SDL.
 *
 * In 2015 these functions drew into an SDL window. Here the "window" is a
 * picture in memory that the viewer writes as a PNG or shows in the terminal,
 * so code written against the 2015 kit links and draws unchanged:
 *   - a texture (createTexture) is WIDTH x HEIGHT pixels of ABGR, row-major;
 *   - displayFullscreenTexture stretches a texture over the whole window;
 *   - setDrawColor, drawLine, fillRect and drawRect draw into the window,
 *     clipped to it; presentRenderer finishes a frame; clearRenderer paints
 *     the window black.
 * Every function is safe to call at any time, before initGFX too: with no
 * window, drawing does nothing and gfxGetError says why.
 *
 * Pixels are ABGR: red in the low byte, alpha in the high one.
 */
#ifndef GFX_373_H
#define GFX_373_H

#include <stdint.h>

/* SDL's name for a 32-bit pixel, which 2015 code uses throughout. */
#ifndef GFX_373_UINT32_DEFINED
#define GFX_373_UINT32_DEFINED
typedef uint32_t Uint32;
#endif

#define RGBtoABGR(R, G, B) \
    (0xFF000000u | ((Uint32)(B) << 16) | ((Uint32)(G) << 8) | (Uint32)(R))
#define ABGRtoR(A) ((Uint32)(A) & 0xFFu)
#define ABGRtoG(A) (((Uint32)(A) >> 8) & 0xFFu)
#define ABGRtoB(A) (((Uint32)(A) >> 16) & 0xFFu)
/* Each channel halved, alpha opaque. */
#define DARKEN_COLOR(C) (0xFF000000u | (((Uint32)(C) >> 1) & 0x007F7F7Fu))

/* The message of the last failure, or "" when there was none. */
const char *gfxGetError(void);

/* Opens the window (here: a picture width x height). Returns 0, or -1 (see gfxGetError). */
int initGFX(char *title, unsigned width, unsigned height);

/* A texture of width x height pixels, cleared to black; NULL when out of memory. */
void *createTexture(unsigned width, unsigned height);

/* Frees a texture from createTexture. Returns 0. */
int destroyTexture(void *texture);

/* Stretches a texture over the whole window. Takes a texture from createTexture or a
   WINDOW_WIDTH x WINDOW_HEIGHT pixel array such as screenBuffer. */
void displayFullscreenTexture(void *texture);

/* Closes the window and frees what initGFX made. */
void destroyGFX(void);

/* The colour of the drawing calls that follow; each channel 0..255 (clamped). */
void setDrawColor(int r, int g, int b, int a);

void drawLine(int x1, int y1, int x2, int y2);
void fillRect(int x, int y, int w, int h);
void drawRect(int x, int y, int w, int h);

/* Shows the frame drawn so far (here: marks it finished). */
void presentRenderer(void);

/* Paints the whole window black. */
void clearRenderer(void);

/*
 * A size x size texture of the classic XOR pattern: texel (x, y) has the value
 * v = (x ^ y) scaled to 0..255, each channel v & its mask. NULL when out of
 * memory. The caller frees it with free().
 */
Uint32 *generateXorTexture(int size, int redmask, int greenmask, int bluemask);
Uint32 *generateRedXorTexture(int size);
Uint32 *generateGreenXorTexture(int size);
Uint32 *generateBlueXorTexture(int size);
Uint32 *generateGrayXorTexture(int size);

/* Each of R, G and B times percent (0..1), truncated; alpha 0xFF. */
Uint32 shadeColor(Uint32 abgr, float percent);

#endif

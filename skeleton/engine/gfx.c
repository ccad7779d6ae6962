/*
 * gfx.c - the 373gfx calls of the 2015 kit, drawing into a picture in memory.
 *
 * The 2015 kit drew with SDL; this engine draws the same calls into the
 * "window" the viewer points it at (window.h), so that student code and
 * provided code from 2015 run unchanged, headless. Nothing here trusts its
 * arguments: sizes, coordinates and colours are clipped or clamped.
 */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "373gfx.h"
#include "373assignment.h"
#include "window.h"

#define MAX_TEXTURES 64
#define MAX_TEXTURE_SIDE 16384

static struct {
    Uint32 *pixels;
    int width, height;
    Uint32 *owned;      /* what initGFX allocated, freed by destroyGFX */
    Uint32 color;
    const char *error;
} window = {NULL, 0, 0, NULL, 0xFFFFFFFFu, ""};

/* The textures createTexture made, so that displayFullscreenTexture knows their size. */
static struct {
    void *pixels;
    unsigned width, height;
} textures[MAX_TEXTURES];

void setWindowTarget(Uint32 *pixels, int width, int height)
{
    int usable = pixels && width > 0 && height > 0;
    window.pixels = usable ? pixels : NULL;
    window.width = usable ? width : 0;
    window.height = usable ? height : 0;
}

Uint32 *currentWindowTarget(int *width, int *height)
{
    *width = window.width;
    *height = window.height;
    return window.pixels;
}

const char *gfxGetError(void)
{
    return window.error;
}

int initGFX(char *title, unsigned width, unsigned height)
{
    (void)title;
    if (width == 0 || height == 0 || width > MAX_TEXTURE_SIDE || height > MAX_TEXTURE_SIDE) {
        window.error = "initGFX: the window size is out of range";
        return -1;
    }
    Uint32 *pixels = calloc((size_t)width * height, sizeof *pixels);
    if (!pixels) {
        window.error = "initGFX: out of memory";
        return -1;
    }
    destroyGFX();
    window.owned = pixels;
    setWindowTarget(pixels, (int)width, (int)height);
    window.error = "";
    return 0;
}

void destroyGFX(void)
{
    if (window.owned && window.pixels == window.owned)
        setWindowTarget(NULL, 0, 0);
    free(window.owned);
    window.owned = NULL;
}

void *createTexture(unsigned width, unsigned height)
{
    if (width == 0 || height == 0 || width > MAX_TEXTURE_SIDE || height > MAX_TEXTURE_SIDE) {
        window.error = "createTexture: the size is out of range";
        return NULL;
    }
    for (int i = 0; i < MAX_TEXTURES; i++) {
        if (textures[i].pixels)
            continue;
        void *pixels = calloc((size_t)width * height, sizeof(Uint32));
        if (!pixels) {
            window.error = "createTexture: out of memory";
            return NULL;
        }
        textures[i].pixels = pixels;
        textures[i].width = width;
        textures[i].height = height;
        return pixels;
    }
    window.error = "createTexture: too many textures";
    return NULL;
}

int destroyTexture(void *texture)
{
    for (int i = 0; i < MAX_TEXTURES; i++) {
        if (texture && textures[i].pixels == texture) {
            free(texture);
            textures[i].pixels = NULL;
        }
    }
    return 0;
}

void displayFullscreenTexture(void *texture)
{
    if (!texture || !window.pixels)
        return;
    /* Anything createTexture did not make is taken to be screen-sized, as screenBuffer is. */
    unsigned width = WINDOW_WIDTH, height = WINDOW_HEIGHT;
    for (int i = 0; i < MAX_TEXTURES; i++) {
        if (textures[i].pixels == texture) {
            width = textures[i].width;
            height = textures[i].height;
        }
    }
    const Uint32 *source = texture;
    for (int y = 0; y < window.height; y++) {
        const Uint32 *row = source + (size_t)((long long)y * height / window.height) * width;
        Uint32 *out = window.pixels + (size_t)y * window.width;
        if ((unsigned)window.width == width) {
            memcpy(out, row, width * sizeof *out);
            continue;
        }
        for (int x = 0; x < window.width; x++)
            out[x] = row[(long long)x * width / window.width];
    }
}

static int clampChannel(int value)
{
    return value < 0 ? 0 : value > 255 ? 255 : value;
}

void setDrawColor(int r, int g, int b, int a)
{
    window.color = ((Uint32)clampChannel(a) << 24) | ((Uint32)clampChannel(b) << 16) |
                   ((Uint32)clampChannel(g) << 8) | (Uint32)clampChannel(r);
}

static void plot(long x, long y)
{
    if (x >= 0 && y >= 0 && x < window.width && y < window.height)
        window.pixels[y * window.width + x] = window.color;
}

/*
 * Clips the segment to the window (Liang-Barsky on its parameter t in [0, 1]).
 * Returns FALSE when none of it is on the window.
 */
static int clipLine(double *x1, double *y1, double *x2, double *y2)
{
    double dx = *x2 - *x1, dy = *y2 - *y1;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {*x1, window.width - 1 - *x1, *y1, window.height - 1 - *y1};
    double enter = 0, leave = 1;
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0 && t > enter)
            enter = t;
        if (p[i] > 0 && t < leave)
            leave = t;
    }
    if (enter > leave)
        return 0;
    *x2 = *x1 + leave * dx;
    *y2 = *y1 + leave * dy;
    *x1 += enter * dx;
    *y1 += enter * dy;
    return 1;
}

/* Bresenham's line over the part of it on the window, so that far-off ends cost nothing. */
void drawWindowLine(double fx1, double fy1, double fx2, double fy2)
{
    if (!window.pixels || !isfinite(fx1) || !isfinite(fy1) || !isfinite(fx2) || !isfinite(fy2) ||
        !clipLine(&fx1, &fy1, &fx2, &fy2))
        return;
    long x = lround(fx1), y = lround(fy1), endX = lround(fx2), endY = lround(fy2);
    long dx = labs(endX - x), dy = -labs(endY - y);
    long sx = x < endX ? 1 : -1, sy = y < endY ? 1 : -1, error = dx + dy;
    for (;;) {
        plot(x, y);
        if (x == endX && y == endY)
            break;
        long twice = 2 * error;
        if (twice >= dy) {
            error += dy;
            x += sx;
        }
        if (twice <= dx) {
            error += dx;
            y += sy;
        }
    }
}

void drawLine(int x1, int y1, int x2, int y2)
{
    drawWindowLine(x1, y1, x2, y2);
}

void fillRect(int x, int y, int w, int h)
{
    if (!window.pixels || w <= 0 || h <= 0)
        return;
    long left = x < 0 ? 0 : x, top = y < 0 ? 0 : y;
    long right = (long)x + w, bottom = (long)y + h;
    right = right > window.width ? window.width : right;
    bottom = bottom > window.height ? window.height : bottom;
    for (long row = top; row < bottom; row++)
        for (long col = left; col < right; col++)
            window.pixels[row * window.width + col] = window.color;
}

/* The far edge of a span that starts at start and is length long (length > 0), without overflow. */
static int farEdge(int start, int length)
{
    long edge = (long)start + length - 1;
    return edge > INT_MAX ? INT_MAX : (int)edge;
}

void drawRect(int x, int y, int w, int h)
{
    if (w <= 0 || h <= 0)
        return;
    fillRect(x, y, w, 1);
    fillRect(x, farEdge(y, h), w, 1);
    fillRect(x, y, 1, h);
    fillRect(farEdge(x, w), y, 1, h);
}

void presentRenderer(void)
{
}

void clearRenderer(void)
{
    if (window.pixels)
        for (long i = 0; i < (long)window.width * window.height; i++)
            window.pixels[i] = RGBtoABGR(0, 0, 0);
}

Uint32 *generateXorTexture(int size, int redmask, int greenmask, int bluemask)
{
    if (size <= 0 || size > MAX_TEXTURE_SIDE)
        return NULL;
    Uint32 *texels = malloc((size_t)size * size * sizeof *texels);
    if (!texels)
        return NULL;
    for (int y = 0; y < size; y++) {
        for (int x = 0; x < size; x++) {
            int value = (int)(((long)x * 256 / size) ^ ((long)y * 256 / size));
            texels[y * size + x] = RGBtoABGR(value & redmask & 0xFF, value & greenmask & 0xFF,
                                             value & bluemask & 0xFF);
        }
    }
    return texels;
}

Uint32 *generateRedXorTexture(int size)
{
    return generateXorTexture(size, 0xFF, 0, 0);
}

Uint32 *generateGreenXorTexture(int size)
{
    return generateXorTexture(size, 0, 0xFF, 0);
}

Uint32 *generateBlueXorTexture(int size)
{
    return generateXorTexture(size, 0, 0, 0xFF);
}

Uint32 *generateGrayXorTexture(int size)
{
    return generateXorTexture(size, 0xFF, 0xFF, 0xFF);
}

/* Takes a channel and a factor already clamped to 0..1; returns the channel scaled, truncated. */
static Uint32 scaleChannel(Uint32 channel, float factor)
{
    return (Uint32)(channel * factor);
}

Uint32 shadeColor(Uint32 abgr, float percent)
{
    float factor = percent > 0 ? (percent < 1 ? percent : 1) : 0; /* NaN gives 0 */
    return RGBtoABGR(scaleChannel(ABGRtoR(abgr), factor), scaleChannel(ABGRtoG(abgr), factor),
                     scaleChannel(ABGRtoB(abgr), factor));
}

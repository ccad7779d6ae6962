/*
 * gfx_test.c - the 2015 kit's 373gfx calls, drawing headless (skeleton/engine/gfx.c).
 *
 * Each check prints "ok ..." or "FAIL ..."; the exit status is the number of
 * failures. Built with the sanitizers by tests/suites/kit-gfx.sh, so that a
 * call that writes outside the window or reads past a texture is caught.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "373assignment.h"
#include "window.h"

static int failures;

static void check(int passed, const char *what)
{
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    failures += !passed;
}

static int countColor(const Uint32 *pixels, int count, Uint32 color)
{
    int found = 0;
    for (int i = 0; i < count; i++)
        found += pixels[i] == color;
    return found;
}

int main(void)
{
    /* Before any window: nothing is drawn, nothing crashes. */
    setDrawColor(255, 0, 0, 255);
    drawLine(0, 0, 100, 100);
    fillRect(0, 0, 10, 10);
    drawRect(0, 0, 10, 10);
    clearRenderer();
    presentRenderer();
    displayFullscreenTexture(NULL);
    check(1, "every drawing call is harmless before initGFX");

    check(initGFX("bad", 0, 480) == -1 && strlen(gfxGetError()) > 0, "initGFX refuses a zero size and says why");
    check(initGFX("test", 64, 48) == 0 && strcmp(gfxGetError(), "") == 0, "initGFX opens a 64 x 48 window");
    int width, height;
    Uint32 *window = currentWindowTarget(&width, &height);
    check(window && width == 64 && height == 48, "the window is the picture the drawing calls change");

    setDrawColor(300, -5, 128, 255);
    fillRect(-10, -10, 20, 20);
    check(window[0] == RGBtoABGR(255, 0, 128) && window[9 * 64 + 9] == window[0] && window[10] != window[0],
          "fillRect clips at the window's edge; setDrawColor clamps each channel to 0..255");
    clearRenderer();
    check(countColor(window, 64 * 48, RGBtoABGR(0, 0, 0)) == 64 * 48, "clearRenderer paints the window black");

    setDrawColor(0, 255, 0, 255);
    drawLine(INT_MIN, 10, INT_MAX, 10);
    check(countColor(window, 64 * 48, RGBtoABGR(0, 255, 0)) == 64, "a line with ends far off the window draws its 64 visible pixels");
    clearRenderer();
    drawLine(0, 0, 63, 47);
    check(window[0] == RGBtoABGR(0, 255, 0) && window[47 * 64 + 63] == RGBtoABGR(0, 255, 0),
          "drawLine reaches both its ends");
    clearRenderer();
    drawLine(-100, -100, -50, -50);
    check(countColor(window, 64 * 48, RGBtoABGR(0, 0, 0)) == 64 * 48, "a line wholly off the window draws nothing");
    drawRect(2, 2, 10, 5);
    check(countColor(window, 64 * 48, RGBtoABGR(0, 255, 0)) == 2 * 10 + 2 * 3 && window[3 * 64 + 3] == RGBtoABGR(0, 0, 0),
          "drawRect draws the outline only");
    drawRect(INT_MAX - 1, INT_MAX - 1, INT_MAX, INT_MAX);
    fillRect(0, 0, INT_MAX, -1);
    check(1, "rectangles of extreme sizes neither crash nor overflow");

    Uint32 *texture = createTexture(2, 2);
    check(texture && texture[0] == 0, "createTexture makes a cleared texture");
    texture[0] = RGBtoABGR(1, 2, 3);
    texture[1] = RGBtoABGR(4, 5, 6);
    texture[2] = RGBtoABGR(7, 8, 9);
    texture[3] = RGBtoABGR(10, 11, 12);
    displayFullscreenTexture(texture);
    check(window[0] == texture[0] && window[63] == texture[1] && window[47 * 64] == texture[2] &&
              window[47 * 64 + 63] == texture[3] && window[23 * 64 + 31] == texture[0],
          "displayFullscreenTexture stretches a texture over the whole window");
    check(destroyTexture(texture) == 0 && destroyTexture(NULL) == 0, "destroyTexture frees it (and ignores NULL)");
    check(createTexture(0, 5) == NULL, "createTexture refuses a zero size");

    static Uint32 screen[WINDOW_WIDTH * WINDOW_HEIGHT]; /* static: no allocation to check, and too big for a stack */
    screen[0] = RGBtoABGR(9, 9, 9);
    displayFullscreenTexture(screen);
    check(window[0] == RGBtoABGR(9, 9, 9), "a screen-sized buffer such as screenBuffer shows scaled to the window");


    check(shadeColor(RGBtoABGR(255, 101, 3), 0.5f) == RGBtoABGR(127, 50, 1),
          "shadeColor scales each channel and truncates, as the 2015 kit's did");
    check(shadeColor(0x00FFFFFFu, 1.0f) == 0xFFFFFFFFu, "shadeColor makes alpha 0xFF");
    check(shadeColor(RGBtoABGR(200, 200, 200), NAN) == RGBtoABGR(0, 0, 0) &&
              shadeColor(RGBtoABGR(200, 200, 200), 7) == RGBtoABGR(200, 200, 200),
          "shadeColor clamps the illumination to 0..1 (NaN gives black)");
    check(ABGRtoR(RGBtoABGR(1, 2, 3)) == 1 && ABGRtoG(RGBtoABGR(1, 2, 3)) == 2 && ABGRtoB(RGBtoABGR(1, 2, 3)) == 3,
          "ABGRtoR, ABGRtoG and ABGRtoB take RGBtoABGR apart");
    check(DARKEN_COLOR(RGBtoABGR(200, 101, 3)) == RGBtoABGR(100, 50, 1), "DARKEN_COLOR halves each channel");

    Uint32 *xor = generateXorTexture(TEXTURE_SIZE, 0xFF, 0, 0xFF);
    check(xor && xor[0] == RGBtoABGR(0, 0, 0) && xor[1] == RGBtoABGR(4, 0, 4) &&
              xor[TEXTURE_SIZE * TEXTURE_SIZE - 1] == RGBtoABGR(0, 0, 0) && xor[TEXTURE_SIZE - 1] == RGBtoABGR(252, 0, 252),
          "generateXorTexture: texel (x, y) is (x ^ y) scaled to 0..255, masked per channel");
    free(xor);
    Uint32 *red = generateRedXorTexture(8), *gray = generateGrayXorTexture(8);
    check(red && gray && red[1] == RGBtoABGR(32, 0, 0) && gray[1] == RGBtoABGR(32, 32, 32),
          "the red and gray XOR textures keep only their channels");
    free(red);
    free(gray);
    check(generateXorTexture(0, 0xFF, 0xFF, 0xFF) == NULL, "generateXorTexture refuses a zero size");

    destroyGFX();
    fillRect(0, 0, 10, 10);
    check(currentWindowTarget(&width, &height) == NULL, "destroyGFX closes the window; drawing after it does nothing");
    printf("%d failed\n", failures);
    return failures;
}

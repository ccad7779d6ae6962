/*
 * textures.c - the four wall textures and flat colours, made by code.
 *
 * No image files: each texture is a small pattern plus deterministic noise, so
 * every build draws the same pixels. Each one is asymmetric (bricks offset,
 * a lit edge on one side) so that a texture drawn mirrored or shifted shows.
 */
#include "renderer.h"
#include "world.h"

const Uint32 COLORS[WALL_KINDS] = {
    RGBtoABGR(178, 34, 34),   /* R */
    RGBtoABGR(46, 139, 87),   /* G */
    RGBtoABGR(65, 105, 225),  /* B */
    RGBtoABGR(225, 225, 215), /* W */
};

static uint32_t texels[WALL_KINDS][TEXTURE_SIZE * TEXTURE_SIZE];
Uint32 *TEXTURES[WALL_KINDS] = {texels[0], texels[1], texels[2], texels[3]};

/* Takes texel coordinates and a salt; returns a well-mixed 32-bit value. */
static uint32_t hashTexel(int x, int y, uint32_t salt)
{
    uint32_t h = (uint32_t)x * 374761393u + (uint32_t)y * 668265263u + salt * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

/* Takes a base colour and a brightness change; returns the colour brightened or darkened. */
static uint32_t adjust(int r, int g, int b, int delta)
{
    r += delta; g += delta; b += delta;
    r = r < 0 ? 0 : r > 255 ? 255 : r;
    g = g < 0 ? 0 : g > 255 ? 255 : g;
    b = b < 0 ? 0 : b > 255 ? 255 : b;
    return RGBtoABGR(r, g, b);
}

static int noise(int x, int y, uint32_t salt, int amplitude)
{
    return (int)(hashTexel(x, y, salt) % (uint32_t)(2 * amplitude + 1)) - amplitude;
}

/* Red bricks, 16 texels high, every other course offset by half a brick. */
static uint32_t brickTexel(int x, int y)
{
    int course = y / 16;
    int shifted = (x + (course % 2) * 16) % TEXTURE_SIZE;
    int mortar = y % 16 == 0 || shifted % 32 == 0;
    if (mortar)
        return adjust(190, 185, 175, noise(x, y, 1, 10));
    int brick = course * 2 + shifted / 32;
    int shade = noise(brick, 0, 2, 18) + noise(x, y, 3, 12) + (y % 16 == 1 ? 25 : 0);
    return adjust(165, 45, 35, shade);
}

/* Green mossy stone in irregular blocks. */
static uint32_t stoneTexel(int x, int y)
{
    int blockRow = y / 21;
    int blockCol = (x + blockRow * 11) / 22;
    int edge = y % 21 == 0 || (x + blockRow * 11) % 22 == 0;
    if (edge)
        return adjust(30, 60, 35, noise(x, y, 4, 8));
    int moss = (int)(hashTexel(x / 3, y / 3, 5) % 7) == 0 ? 30 : 0;
    return adjust(70, 120 + moss, 80, noise(blockCol, blockRow, 6, 15) + noise(x, y, 7, 14));
}

/* Blue metal panels with rivets and a lit left edge. */
static uint32_t panelTexel(int x, int y)
{
    int px = x % 32, py = y % 32;
    if (px == 0 || py == 0)
        return adjust(20, 30, 70, 0);
    if (px == 1 || py == 1)
        return adjust(120, 150, 235, 0);
    int rivet = (px == 4 || px == 28) && (py == 4 || py == 28);
    if (rivet)
        return adjust(200, 210, 240, 0);
    return adjust(55, 85, 190, noise(x, y, 8, 6) - py / 4);
}

/* White marble: veins along a slanted sine-free pattern of hashed bands. */
static uint32_t marbleTexel(int x, int y)
{
    int band = (x * 3 + y * 2 + noise(x / 4, y / 4, 9, 6)) % 23;
    int vein = band == 0 || band == 1;
    int frame = x < 2 || y < 2 ? 20 : x > 61 || y > 61 ? -35 : 0;
    return adjust(vein ? 170 : 222, vein ? 170 : 222, vein ? 175 : 212, frame + noise(x, y, 10, 6));
}

/* Changes TEXTURES[]: fills all four. Cheap, and safe to call more than once. */
void prepareTextures(void)
{
    for (int y = 0; y < TEXTURE_SIZE; y++) {
        for (int x = 0; x < TEXTURE_SIZE; x++) {
            int at = y * TEXTURE_SIZE + x;
            texels[0][at] = brickTexel(x, y);
            texels[1][at] = stoneTexel(x, y);
            texels[2][at] = panelTexel(x, y);
            texels[3][at] = marbleTexel(x, y);
        }
    }
}

/*
 * canvas.c - the probe's side of canvas.h: a guarded screen and a guarded
 * test texture, prepared before each drawing call and read after it.
 */
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>
#include "probe/canvas.h"

#define CANVAS_ROWS (WINDOW_HEIGHT + 2 * CANVAS_GUARD_ROWS)
#define CANVAS_PIXELS ((size_t)CANVAS_ROWS * WINDOW_WIDTH)
/* Untouchable memory either side: a write this far off the screen (6500 rows) faults rather than lands. */
#define SCREEN_RESERVE ((size_t)16 << 20)
#define TEXTURE_RESERVE ((size_t)4 << 20)
#define TEXTURE_PIXELS (TEXTURE_SIZE * TEXTURE_SIZE)
/* What the texture's padding holds beyond its repeated edge rows. */
#define OUTSIDE_TEXTURE RGBtoABGR(0xFF, 0x00, 0xFF)

static uint32_t *canvas;          /* CANVAS_ROWS rows; the screen starts CANVAS_GUARD_ROWS rows in */
static uint32_t *texture;         /* TEXTURE_SIZE rows, with padding rows either side */
static uint32_t sentinelRow[WINDOW_WIDTH];

static size_t roundUp(size_t size, size_t page)
{
    return (size + page - 1) / page * page;
}

/* Maps `size` bytes readable and writable between `reserve` bytes of untouchable memory either side. */
static void *mapGuarded(size_t size, size_t reserve, size_t page)
{
    size = roundUp(size, page);
    char *base = mmap(NULL, reserve + size + reserve, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (base == MAP_FAILED)
        return NULL;
    if (mprotect(base + reserve, size, PROT_READ | PROT_WRITE) != 0)
        return NULL;
    return base + reserve;
}

/* Fills the test texture, and its padding: the edge rows repeated once, then OUTSIDE_TEXTURE. */
static void fillTexture(uint32_t *region, size_t regionPixels, size_t before)
{
    for (size_t i = 0; i < regionPixels; i++)
        region[i] = OUTSIDE_TEXTURE;
    for (int row = -1; row <= TEXTURE_SIZE; row++) {
        int source = row < 0 ? 0 : row >= TEXTURE_SIZE ? TEXTURE_SIZE - 1 : row;
        for (int col = 0; col < TEXTURE_SIZE; col++)
            region[before + (size_t)((row * TEXTURE_SIZE) + col)] = canvasTexel(source, col);
    }
}

static uint32_t *textureRegion;
static size_t textureRegionPixels, textureOffset;

int openCanvas(void)
{
    size_t page = (size_t)sysconf(_SC_PAGESIZE);
    canvas = mapGuarded(CANVAS_PIXELS * sizeof(uint32_t), SCREEN_RESERVE, page);
    /* One page of padding before the texture, and the rest of its last page and one more after it. */
    size_t textureBytes = roundUp(TEXTURE_PIXELS * sizeof(uint32_t), page) + 2 * page;
    textureRegion = mapGuarded(textureBytes, TEXTURE_RESERVE, page);
    if (!canvas || !textureRegion)
        return -1;
    for (int x = 0; x < WINDOW_WIDTH; x++)
        sentinelRow[x] = CANVAS_SENTINEL;
    for (size_t i = 0; i < CANVAS_PIXELS; i++)
        canvas[i] = CANVAS_SENTINEL;
    textureRegionPixels = textureBytes / sizeof(uint32_t);
    textureOffset = page / sizeof(uint32_t);
    texture = textureRegion + textureOffset;
    fillTexture(textureRegion, textureRegionPixels, textureOffset);
    return 0;
}

Uint32 *canvasTexture(void)
{
    return texture;
}

void prepareCanvas(const DrawCase *draw)
{
    uint32_t *screen = canvas + (size_t)CANVAS_GUARD_ROWS * WINDOW_WIDTH;
    screenBuffer = screen;
    /* The student's code may have written into the texture it was given: give the next call a fresh one. */
    fillTexture(textureRegion, textureRegionPixels, textureOffset);
    if (draw->x < 0 || draw->x >= WINDOW_WIDTH)
        return;
    for (int y = 0; y < WINDOW_HEIGHT; y++)
        screen[(size_t)y * WINDOW_WIDTH + draw->x] = y < draw->split ? CEILING_COLOR : FLOOR_COLOR;
}

/* Counts the pixels of one stretch of a row that are not the sentinel, notes the first, restores them. */
static void collectStray(uint32_t *pixels, int from, int to, int y, ColumnPixels *out)
{
    if (from >= to || memcmp(pixels + from, sentinelRow, sizeof(uint32_t) * (size_t)(to - from)) == 0)
        return;
    for (int x = from; x < to; x++) {
        if (pixels[x] == CANVAS_SENTINEL)
            continue;
        if (out->changedElsewhere++ == 0) {
            out->firstElsewhereX = x;
            out->firstElsewhereY = y;
        }
        pixels[x] = CANVAS_SENTINEL;
    }
}

void readCanvas(const DrawCase *draw, ColumnPixels *out)
{
    memset(out, 0, sizeof *out);
    int x = draw->x >= 0 && draw->x < WINDOW_WIDTH ? draw->x : -1;
    for (int row = 0; row < CANVAS_ROWS; row++) {
        int y = row - CANVAS_GUARD_ROWS;
        uint32_t *pixels = canvas + (size_t)row * WINDOW_WIDTH;
        int shown = x >= 0 && y >= -CANVAS_SHOWN_GUARD_ROWS && y < WINDOW_HEIGHT + CANVAS_SHOWN_GUARD_ROWS;
        if (!shown) {
            collectStray(pixels, 0, WINDOW_WIDTH, y, out);
            continue;
        }
        out->column[y + CANVAS_SHOWN_GUARD_ROWS] = pixels[x];
        pixels[x] = CANVAS_SENTINEL;
        collectStray(pixels, 0, x, y, out);
        collectStray(pixels, x + 1, WINDOW_WIDTH, y, out);
    }
}

/*
 * png_roundtrip.c - writes test images with pngWrite for tests/png_decode.py
 * to decode independently, and checks the encoder's error paths.
 *
 * Usage: png_roundtrip OUTDIR
 * For each image NAME it writes OUTDIR/NAME.png and OUTDIR/NAME.rgb, the
 * expected pixels: width and height as little-endian uint32, then R,G,B bytes
 * row by row. It prints one line per image: its size, the ratio of raw RGB
 * bytes to PNG bytes, and the best of TIMING_RUNS pngEncode times. It exits
 * non-zero, with a message, on any failure.
 *
 * Build: cc -std=gnu99 -Wall -Wextra -O2 -Iskeleton/engine \
 *            tests/unit/png_roundtrip.c skeleton/engine/png.c -o png_roundtrip
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* getpid, clock_gettime, mkdir */
#endif

#include "png.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define FLAT_LIMIT 10240 /* a flat 640x480 frame must compress below this many bytes */
#define TIMING_RUNS 3    /* the encode time printed is the best of this many */

static int failures = 0;

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "FAIL %s: %s\n", what, detail);
    failures++;
}

static uint32_t rgb(unsigned r, unsigned g, unsigned b)
{
    return 0xFF000000u | (uint32_t)(b & 0xFF) << 16 | (uint32_t)(g & 0xFF) << 8 | (uint32_t)(r & 0xFF);
}

/* xorshift32: the same numbers on every platform, unlike rand(). */
static uint32_t nextRandom(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return *state = x;
}

static double nowMs(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1000.0 + t.tv_nsec / 1e6;
}

static int fileExists(const char *path)
{
    struct stat info;
    return stat(path, &info) == 0;
}

/* ---- The images ---- */

typedef struct {
    int width, height;
    uint32_t *pixels;
} Image;

static Image newImage(int width, int height)
{
    Image image;
    image.width = width;
    image.height = height;
    image.pixels = malloc((size_t)width * (size_t)height * sizeof *image.pixels);
    if (!image.pixels) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    return image;
}

static void setPixel(Image *image, int x, int y, uint32_t colour)
{
    if (x >= 0 && x < image->width && y >= 0 && y < image->height)
        image->pixels[(size_t)y * (size_t)image->width + (size_t)x] = colour;
}

static void fillRect(Image *image, int x0, int y0, int w, int h, uint32_t colour)
{
    int x, y;
    for (y = y0; y < y0 + h; y++)
        for (x = x0; x < x0 + w; x++)
            setPixel(image, x, y, colour);
}

static void drawLine(Image *image, int x0, int y0, int x1, int y1, uint32_t colour)
{
    int dx = abs(x1 - x0), dy = -abs(y1 - y0);
    int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, error = dx + dy;

    for (;;) {
        int twiceError = 2 * error; /* both steps are decided on the error before either */
        setPixel(image, x0, y0, colour);
        if (x0 == x1 && y0 == y1)
            break;
        if (twiceError >= dy) {
            error += dy;
            x0 += sx;
        }
        if (twiceError <= dx) {
            error += dx;
            y0 += sy;
        }
    }
}

/* A 64x64 brick texture: mortar lines and a little per-texel variation. */
static uint32_t brickTexel(int col, int row)
{
    uint32_t state = (uint32_t)(col * 64 + row) * 2654435761u + 1;
    int offset = (row / 16) % 2 ? 16 : 0;
    unsigned jitter = nextRandom(&state) % 24;

    if (row % 16 == 0 || (col + offset) % 32 == 0)
        return rgb(180, 180, 170);
    return rgb(150 + jitter, 50 + jitter / 2, 40);
}

static uint32_t halfBright(uint32_t p)
{
    return rgb((p & 0xFF) / 2, ((p >> 8) & 0xFF) / 2, ((p >> 16) & 0xFF) / 2);
}

/* A triangle wave 0..amplitude..0 with the given period. */
static int triangle(int x, int period, int amplitude)
{
    int phase = x % period;
    return (phase < period / 2 ? phase : period - phase) * 2 * amplitude / period;
}

/* A ray-caster frame in columns x0..x0+width-1: ceiling, floor, and textured
   walls of varying height, alternate walls shaded, dark edges between walls. */
static void drawScene(Image *image, int x0, int width)
{
    int height = image->height, x, y;

    for (x = 0; x < width; x++) {
        int wall = x / 90;
        int wallHeight = 60 + triangle(x, 180, 300) + wall * 7;
        int top = (height - wallHeight) / 2, bottom = top + wallHeight;
        int textureCol = (x * 5 / 3) % 64;
        for (y = 0; y < height; y++) {
            uint32_t colour;
            if (y < top)
                colour = rgb(0x65, 0x65, 0x65);
            else if (y >= bottom)
                colour = rgb(0xAA, 0xAA, 0xAA);
            else if (x % 90 == 0)
                colour = rgb(0, 0, 0);
            else {
                colour = brickTexel(textureCol, (y - top) * 64 / wallHeight);
                if (wall % 2)
                    colour = halfBright(colour);
            }
            setPixel(image, x0 + x, y, colour);
        }
    }
}

/* A top-down map in columns 0..width-1: grid cells, walls, the player and a fan of rays. */
static void drawOverhead(Image *image, int width)
{
    static const char *map[8] = {"########", "#......#", "#..##..#", "#......#",
                                 "#.#..#.#", "#......#", "#...#..#", "########"};
    int cell = 60, originX = (width - 8 * cell) / 2, i, row, col;

    fillRect(image, 0, 0, width, image->height, rgb(30, 30, 30));
    for (row = 0; row < 8; row++)
        for (col = 0; col < 8; col++)
            fillRect(image, originX + col * cell + 1, row * cell + 1, cell - 1, cell - 1,
                     map[row][col] == '#' ? rgb(200, 40, 40) : rgb(240, 240, 240));
    for (i = 0; i < 64; i++)
        drawLine(image, originX + 150, 330, originX + 30 + i * 7, 70 + (i % 5) * 3, rgb(40, 200, 40));
    fillRect(image, originX + 145, 325, 11, 11, rgb(0, 0, 255));
}

static Image makePixel(void)
{
    Image image = newImage(1, 1);
    image.pixels[0] = 0x78563412u; /* alpha 0x78 must be dropped */
    return image;
}

static Image makeFlat(void)
{
    Image image = newImage(640, 480);
    fillRect(&image, 0, 0, 640, 480, rgb(0x65, 0x65, 0x65));
    return image;
}

static Image makeNoise(void)
{
    Image image = newImage(97, 31);
    uint32_t state = 12345;
    size_t i;
    for (i = 0; i < 97 * 31; i++)
        image.pixels[i] = nextRandom(&state); /* random alpha too */
    return image;
}

static Image makeGradient(void)
{
    Image image = newImage(256, 256);
    int x, y;
    for (y = 0; y < 256; y++)
        for (x = 0; x < 256; x++)
            setPixel(&image, x, y, rgb((unsigned)x, (unsigned)y, (unsigned)(255 - (x + y) / 2)));
    return image;
}

static Image makeStripes(void)
{
    Image image = newImage(640, 480);
    drawScene(&image, 0, 640);
    return image;
}

static Image makeWide(void)
{
    Image image = newImage(1280, 480);
    drawOverhead(&image, 640);
    drawScene(&image, 640, 640);
    return image;
}

static Image makeTall(void)
{
    Image image = newImage(1, 700);
    int y;
    for (y = 0; y < 700; y++)
        image.pixels[y] = rgb((unsigned)(y / 10), (unsigned)(y * 3), (unsigned)(y % 7 == 0 ? 255 : 0));
    return image;
}

/* ---- Writing and checking one image ---- */

static int writeExpected(const char *path, const Image *image)
{
    FILE *file = fopen(path, "wb");
    unsigned char header[8];
    size_t i, count = (size_t)image->width * (size_t)image->height;
    int k, ok;

    if (!file)
        return -1;
    for (k = 0; k < 4; k++) {
        header[k] = (unsigned char)((unsigned)image->width >> (8 * k));
        header[4 + k] = (unsigned char)((unsigned)image->height >> (8 * k));
    }
    ok = fwrite(header, 1, 8, file) == 8;
    for (i = 0; i < count && ok; i++) {
        uint32_t p = image->pixels[i];
        unsigned char bytes[3];
        bytes[0] = (unsigned char)(p & 0xFF);
        bytes[1] = (unsigned char)((p >> 8) & 0xFF);
        bytes[2] = (unsigned char)((p >> 16) & 0xFF);
        ok = fwrite(bytes, 1, 3, file) == 3;
    }
    return fclose(file) == 0 && ok ? 0 : -1;
}

/* 1 when the file holds exactly these bytes. */
static int fileHolds(const char *path, const unsigned char *bytes, size_t size)
{
    FILE *file = fopen(path, "rb");
    unsigned char *contents = malloc(size + 1);
    int same = 0;

    if (file && contents)
        same = fread(contents, 1, size + 1, file) == size && memcmp(contents, bytes, size) == 0;
    if (file)
        fclose(file);
    free(contents);
    return same;
}

/* Times pngEncode (best of TIMING_RUNS) and returns its output from the last run. */
static unsigned char *timedEncode(const Image *image, size_t *size, double *bestMs)
{
    unsigned char *png = NULL;
    int run;

    *bestMs = 1e30;
    for (run = 0; run < TIMING_RUNS; run++) {
        double start = nowMs(), elapsed;
        free(png);
        png = pngEncode(image->pixels, image->width, image->height, size);
        elapsed = nowMs() - start;
        if (elapsed < *bestMs)
            *bestMs = elapsed;
    }
    return png;
}

static size_t testImage(const char *outdir, const char *name, Image image)
{
    char pngPath[4096], rgbPath[4096];
    size_t size = 0, raw = (size_t)image.width * (size_t)image.height * 3;
    double ms;
    unsigned char *png = timedEncode(&image, &size, &ms);

    snprintf(pngPath, sizeof pngPath, "%s/%s.png", outdir, name);
    snprintf(rgbPath, sizeof rgbPath, "%s/%s.rgb", outdir, name);
    if (!png)
        fail(name, "pngEncode returned NULL");
    else if (pngWrite(pngPath, image.pixels, image.width, image.height) != 0)
        fail(name, strerror(errno));
    else if (!fileHolds(pngPath, png, size))
        fail(name, "the file pngWrite wrote differs from pngEncode's output");
    else if (writeExpected(rgbPath, &image) != 0)
        fail(name, "could not write the .rgb file");
    else
        printf("%-14s %4dx%-4d %8lu bytes  ratio %8.2f:1  encode %7.2f ms\n", name, image.width,
               image.height, (unsigned long)size, (double)raw / (double)size, ms);
    if (!png)
        size = 0;
    free(png);
    free(image.pixels);
    return size;
}

/* ---- Error paths ---- */

static void expectEncodeFails(const char *what, int width, int height)
{
    uint32_t pixel = 0;
    size_t size = 12345;

    errno = 0;
    if (pngEncode(&pixel, width, height, &size) != NULL)
        fail(what, "pngEncode did not return NULL");
    else if (errno != EINVAL)
        fail(what, "errno is not EINVAL");
}

static void expectWriteFails(const char *what, const char *path, int width, int height, int expectedErrno)
{
    uint32_t pixels[4] = {0, 0, 0, 0};
    char temporary[4200];

    snprintf(temporary, sizeof temporary, "%s.tmp-%ld", path, (long)getpid());
    errno = 0;
    if (pngWrite(path, pixels, width, height) != -1)
        fail(what, "pngWrite did not return -1");
    else if (errno != expectedErrno)
        fail(what, errno ? strerror(errno) : "errno is not set");
    if (fileExists(temporary))
        fail(what, "the temporary file was left behind");
}

static void testErrors(const char *outdir)
{
    char path[4096], directory[4096];
    int failuresBefore = failures;

    expectEncodeFails("width 0", 0, 10);
    expectEncodeFails("negative height", 10, -1);
    expectEncodeFails("65536 x 65536", 65536, 65536);
    expectEncodeFails("INT_MAX x INT_MAX", INT_MAX, INT_MAX);
    expectEncodeFails("INT_MAX x 1", INT_MAX, 1);

    snprintf(path, sizeof path, "%s/no-such-directory/image.png", outdir);
    expectWriteFails("missing directory", path, 2, 2, ENOENT);

    snprintf(path, sizeof path, "%s/bad-dimensions.png", outdir);
    expectWriteFails("bad dimensions", path, 0, 2, EINVAL);
    if (fileExists(path))
        fail("bad dimensions", "a file was written");

    /* rename() onto a directory fails after the temporary file exists: it must be removed */
    snprintf(directory, sizeof directory, "%s/a-directory", outdir);
    if (mkdir(directory, 0755) != 0 && errno != EEXIST)
        fail("rename failure", "could not make the directory");
    else {
        expectWriteFails("rename failure", directory, 2, 2, EISDIR);
        rmdir(directory);
    }
    if (failures == failuresBefore)
        printf("error paths    ok (bad sizes -> NULL/EINVAL, missing directory -> ENOENT, no temporary left)\n");
}

int main(int argc, char **argv)
{
    const char *outdir;
    size_t flatSize;

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
        return 2;
    }
    outdir = argv[1];

    testImage(outdir, "pixel_1x1", makePixel());
    flatSize = testImage(outdir, "flat_640x480", makeFlat());
    testImage(outdir, "noise_97x31", makeNoise());
    testImage(outdir, "gradient_256", makeGradient());
    testImage(outdir, "stripes_640x480", makeStripes());
    testImage(outdir, "wide_1280x480", makeWide());
    testImage(outdir, "tall_1x700", makeTall());
    if (flatSize >= FLAT_LIMIT)
        fail("flat_640x480", "compressed to 10 KiB or more");

    testErrors(outdir);

    if (failures > 0) {
        fprintf(stderr, "%d failure(s)\n", failures);
        return 1;
    }
    printf("all png checks passed\n");
    return 0;
}

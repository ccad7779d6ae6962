/*
 * png_decode_test.c - checks pngDecode and pngRead.
 *
 * Usage: png_decode_test [-n MUTANTS] [-s SEED] [FIXTUREDIR]
 *
 *   1. Round trips: images of several sizes and kinds are encoded with
 *      pngEncode and decoded with pngDecode; the pixels must come back
 *      exactly (the low 24 bits; alpha must be 0xFF). Also pngRead, the
 *      argument and size-limit checks, and the decode time of 640x480 frames.
 *   2. With FIXTUREDIR (made by tests/png_make_fixtures.py): every NAME.png
 *      with a NAME.rgba must decode to those pixels; every one with a
 *      NAME.error must be refused with NULL, errno EINVAL and a reason that
 *      contains the words on the file's "expect:" line.
 *   3. A mutation fuzz loop: MUTANTS (default 20000) copies of a few valid
 *      PNGs (the encoder's, and the small valid fixtures), each with seeded
 *      random byte changes, bit flips, truncations, insertions and deletions:
 *      (a) half anywhere in the file, half of those with their chunk CRCs
 *      repaired; (b) half only in the zlib stream, which is then put back in
 *      valid chunks so the damage reaches the inflater. (c) MUTANTS / 4 sets
 *      of random scanlines in stored blocks with a correct Adler-32 reach the
 *      filters: each must decode exactly when its filter bytes are 0 to 4.
 *      Each must decode to an image or be refused, never crash or read out
 *      of bounds: run it under ASan+UBSan and valgrind for that to mean
 *      something.
 *
 * Exits non-zero, with a message, on any failure.
 *
 * Build: cc -std=gnu99 -Wall -Wextra -O2 -Iskeleton/engine -Igrader tests/unit/png_decode_test.c \
 *            grader/compare/png_decode.c grader/core/inflate.c skeleton/engine/png.c \
 *            -o png_decode_test
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* clock_gettime, opendir, getpid */
#endif

#include "png.h"
#include "compare/png_decode.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define TIMING_RUNS 20        /* the decode time printed is the best of this many */
#define DEFAULT_MUTANTS 20000
#define MAX_FUZZ_SEEDS 32
#define MAX_FUZZ_SEED_BYTES 16384 /* larger fixtures are left out of the fuzz loop, to keep it quick */
#define MAX_GROWTH 64             /* bytes a mutant may grow by */

static int failures = 0;

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "FAIL %s: %s\n", what, detail);
    failures++;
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

static void *allocateOrDie(size_t size)
{
    void *memory = malloc(size ? size : 1);
    if (!memory) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    return memory;
}

/* ---- Images to encode ---- */

typedef struct {
    const char *name;
    int width, height;
    uint32_t *pixels;
} Image;

static Image newImage(const char *name, int width, int height)
{
    Image image;
    image.name = name;
    image.width = width;
    image.height = height;
    image.pixels = allocateOrDie((size_t)width * (size_t)height * sizeof *image.pixels);
    return image;
}

static uint32_t rgb(unsigned r, unsigned g, unsigned b)
{
    return 0xFF000000u | (uint32_t)(b & 0xFF) << 16 | (uint32_t)(g & 0xFF) << 8 | (uint32_t)(r & 0xFF);
}

/* Random in all 32 bits, alpha too: the encoder must drop it and the decoder give back 0xFF. */
static Image makeNoise(const char *name, int width, int height, uint32_t seed)
{
    Image image = newImage(name, width, height);
    size_t i;
    for (i = 0; i < (size_t)width * (size_t)height; i++)
        image.pixels[i] = nextRandom(&seed);
    return image;
}

static Image makeFlat(const char *name, int width, int height)
{
    Image image = newImage(name, width, height);
    size_t i;
    for (i = 0; i < (size_t)width * (size_t)height; i++)
        image.pixels[i] = 0x12656565u; /* grey, with an alpha byte to be dropped */
    return image;
}

/* Vertical stripes of varying width and shade: what wall slices look like. */
static Image makeStripes(const char *name, int width, int height)
{
    Image image = newImage(name, width, height);
    int x, y;
    for (y = 0; y < height; y++)
        for (x = 0; x < width; x++) {
            unsigned band = (unsigned)(x / (3 + x % 7)), shade = (band * 37) & 0xFF;
            image.pixels[(size_t)y * (size_t)width + (size_t)x] = rgb(shade, 255 - shade, (band * 11) & 0xFF);
        }
    return image;
}

/* A ray-caster frame: ceiling, floor, and textured walls whose height changes across the screen. */
static Image makeFrame(const char *name, int width, int height)
{
    Image image = newImage(name, width, height);
    int x, y;
    for (x = 0; x < width; x++) {
        int phase = x % 180, wallHeight = 60 + (phase < 90 ? phase : 180 - phase) * 4;
        int top = (height - wallHeight) / 2, bottom = top + wallHeight;
        for (y = 0; y < height; y++) {
            uint32_t colour;
            if (y < top)
                colour = rgb(0x65, 0x65, 0x65);
            else if (y >= bottom)
                colour = rgb(0xAA, 0xAA, 0xAA);
            else {
                int row = (y - top) * 64 / wallHeight, col = (x * 5 / 3) % 64;
                unsigned jitter = (unsigned)(col * 7 + row * 13) % 24;
                colour = row % 16 == 0 || col % 32 == 0 ? rgb(180, 180, 170) : rgb(150 + jitter, 50 + jitter / 2, 40);
                if ((x / 90) % 2)
                    colour = rgb((colour & 0xFF) / 2, ((colour >> 8) & 0xFF) / 2, ((colour >> 16) & 0xFF) / 2);
            }
            image.pixels[(size_t)y * (size_t)width + (size_t)x] = colour;
        }
    }
    return image;
}

/* Two frames side by side, 1280 wide, as the viewer's "both" view makes. */
static Image makeWide(const char *name)
{
    Image left = makeFrame("left", 640, 480), right = makeStripes("right", 640, 480), image = newImage(name, 1280, 480);
    int y;
    for (y = 0; y < 480; y++) {
        memcpy(image.pixels + (size_t)y * 1280, left.pixels + (size_t)y * 640, 640 * sizeof *image.pixels);
        memcpy(image.pixels + (size_t)y * 1280 + 640, right.pixels + (size_t)y * 640, 640 * sizeof *image.pixels);
    }
    free(left.pixels);
    free(right.pixels);
    return image;
}

/* ---- 1. Round trips ---- */

/* Compares decoded pixels with the originals: equal in the low 24 bits, alpha 0xFF. */
static int samePixels(const Image *image, const uint32_t *decoded, char *detail, size_t detailSize)
{
    size_t i, count = (size_t)image->width * (size_t)image->height;

    for (i = 0; i < count; i++) {
        if ((decoded[i] & 0xFFFFFFu) != (image->pixels[i] & 0xFFFFFFu) || decoded[i] >> 24 != 0xFF) {
            snprintf(detail, detailSize, "pixel (%lu, %lu) is %08lx, expected %06lx with alpha ff",
                     (unsigned long)(i % (size_t)image->width), (unsigned long)(i / (size_t)image->width),
                     (unsigned long)decoded[i], (unsigned long)(image->pixels[i] & 0xFFFFFFu));
            return 0;
        }
    }
    return 1;
}

static void testRoundTrip(Image image)
{
    size_t size = 0;
    unsigned char *png = pngEncode(image.pixels, image.width, image.height, &size);
    char why[256] = "", detail[256];
    int width = -1, height = -1;
    uint32_t *decoded = NULL;

    if (!png)
        fail(image.name, "pngEncode returned NULL");
    else if (!(decoded = pngDecode(png, size, &width, &height, why, sizeof why)))
        fail(image.name, why[0] ? why : "pngDecode returned NULL without a reason");
    else if (width != image.width || height != image.height) {
        snprintf(detail, sizeof detail, "decoded as %dx%d, encoded as %dx%d", width, height, image.width, image.height);
        fail(image.name, detail);
    } else if (!samePixels(&image, decoded, detail, sizeof detail))
        fail(image.name, detail);
    else if (why[0] != '\0')
        fail(image.name, "a successful decode left a message in the error buffer");
    else
        printf("round trip %-16s %4dx%-4d %8lu bytes  ok\n", image.name, image.width, image.height,
               (unsigned long)size);
    free(decoded);
    free(png);
    free(image.pixels);
}

/* Decodes the image best-of-TIMING_RUNS times and prints the best and mean. */
static void timeDecode(const char *name, const unsigned char *png, size_t size)
{
    double best = 1e30, total = 0;
    int run, width, height;

    for (run = 0; run < TIMING_RUNS; run++) {
        double start = nowMs(), elapsed;
        uint32_t *pixels = pngDecode(png, size, &width, &height, NULL, 0);
        elapsed = nowMs() - start;
        if (!pixels) {
            fail(name, "pngDecode failed while being timed");
            return;
        }
        free(pixels);
        total += elapsed;
        if (elapsed < best)
            best = elapsed;
    }
    printf("decode time %-28s %4dx%-4d %8lu bytes  best %6.2f ms  mean %6.2f ms (of %d)\n", name, width, height,
           (unsigned long)size, best, total / TIMING_RUNS, TIMING_RUNS);
}

static void timeEncodedDecode(Image image)
{
    size_t size;
    unsigned char *png = pngEncode(image.pixels, image.width, image.height, &size);

    if (!png)
        fail(image.name, "pngEncode returned NULL");
    else
        timeDecode(image.name, png, size);
    free(png);
    free(image.pixels);
}

/* ---- pngRead, arguments and limits ---- */

/* CRC-32 as PNG chunks use it, a bit at a time: slow, short, and independent of png_decode.c. */
static uint32_t crc32Of(const unsigned char *bytes, size_t count)
{
    uint32_t crc = 0xFFFFFFFFu;
    int bit;

    while (count-- > 0) {
        crc ^= *bytes++;
        for (bit = 0; bit < 8; bit++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1)));
    }
    return crc ^ 0xFFFFFFFFu;
}

static uint32_t loadBig32(const unsigned char *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void storeBig32(unsigned char *p, uint32_t value)
{
    p[0] = (unsigned char)(value >> 24);
    p[1] = (unsigned char)(value >> 16);
    p[2] = (unsigned char)(value >> 8);
    p[3] = (unsigned char)value;
}

/* Recomputes the CRC of every whole chunk, so that damage inside a chunk gets past the CRC check. */
static void repairCrcs(unsigned char *bytes, size_t size)
{
    size_t at = 8;

    while (at + 12 <= size) {
        uint32_t length = loadBig32(bytes + at);
        if (length > size - at - 12)
            break;
        storeBig32(bytes + at + 8 + length, crc32Of(bytes + at + 4, 4 + (size_t)length));
        at += 12 + (size_t)length;
    }
}

/* Expects the decode to be refused with errno EINVAL and a reason containing expect (if not NULL). */
static void expectRefused(const char *what, const unsigned char *png, size_t size, const char *expect)
{
    char why[256] = "", detail[400];
    int width = -1, height = -1;
    uint32_t *pixels;

    errno = 0;
    pixels = pngDecode(png, size, &width, &height, why, sizeof why);
    if (pixels)
        fail(what, "was decoded, but must be refused");
    else if (errno != EINVAL)
        fail(what, errno ? strerror(errno) : "errno is not set");
    else if (why[0] == '\0')
        fail(what, "no reason was given");
    else if (expect && !strstr(why, expect)) {
        snprintf(detail, sizeof detail, "the reason \"%s\" does not mention \"%s\"", why, expect);
        fail(what, detail);
    } else if (width != 0 || height != 0)
        fail(what, "width and height were not set to 0");
    free(pixels);
}

/* An encoded 1x1 image whose IHDR then claims width x height, with its CRC made right. */
static unsigned char *pngClaimingSize(uint32_t width, uint32_t height, size_t *size)
{
    uint32_t pixel = 0xFF0000FFu;
    unsigned char *png = pngEncode(&pixel, 1, 1, size);

    if (!png) {
        fprintf(stderr, "pngEncode failed\n");
        exit(2);
    }
    storeBig32(png + 16, width);
    storeBig32(png + 20, height);
    repairCrcs(png, *size);
    return png;
}

static void expectSizeRefused(uint32_t width, uint32_t height)
{
    char what[64];
    size_t size;
    unsigned char *png = pngClaimingSize(width, height, &size);

    snprintf(what, sizeof what, "a header claiming %lux%lu", (unsigned long)width, (unsigned long)height);
    expectRefused(what, png, size, "too large");
    free(png);
}

/* The largest sides accepted must really decode. */
static void expectSizeAccepted(int width, int height)
{
    char what[64];
    Image image = makeNoise("edge", width, height, 99);

    snprintf(what, sizeof what, "edge_%dx%d", width, height);
    image.name = what;
    testRoundTrip(image);
}

static void testLimitsAndArguments(void)
{
    uint32_t pixel = rgb(1, 2, 3);
    size_t size;
    unsigned char *png = pngEncode(&pixel, 1, 1, &size);
    char why[256], tiny[8];
    int width, height, failuresBefore = failures;
    uint32_t *pixels;

    expectSizeRefused(16385, 1);
    expectSizeRefused(1, 16385);
    expectSizeRefused(8193, 8192); /* each side allowed, but over 64 Mi pixels */
    expectSizeRefused(0x80000000u, 0x80000000u);
    expectSizeRefused(0xFFFFFFFFu, 1);
    expectSizeAccepted(16384, 1);
    expectSizeAccepted(1, 16384);

    errno = 0;
    if (pngDecode(NULL, 10, &width, &height, why, sizeof why) != NULL || errno != EINVAL || why[0] == '\0')
        fail("NULL data", "not refused with EINVAL and a reason");
    if (pngDecode(png, size, NULL, &height, why, sizeof why) != NULL || errno != EINVAL)
        fail("NULL width", "not refused with EINVAL");
    if (pngDecode(png, 0, &width, &height, why, sizeof why) != NULL || errno != EINVAL)
        fail("zero size", "not refused with EINVAL");
    /* no error buffer, or a very small one, must still work and not overflow */
    pixels = pngDecode(png, size - 1, &width, &height, NULL, 0);
    if (pixels || errno != EINVAL)
        fail("truncated, no error buffer", "not refused with EINVAL");
    memset(tiny, 'x', sizeof tiny);
    if (pngDecode(png, size - 1, &width, &height, tiny, 1) != NULL || tiny[0] != '\0' || tiny[1] != 'x')
        fail("a 1-byte error buffer", "not left holding just the terminator");
    if (pngDecode(png, size - 1, &width, &height, tiny, sizeof tiny - 1) != NULL
        || strlen(tiny) != sizeof tiny - 2 || tiny[sizeof tiny - 1] != 'x')
        fail("a 7-byte error buffer", "the reason was not cut to fit");
    free(png);
    if (failures == failuresBefore)
        printf("limits and arguments ok (16385 wide/high and >64 Mi pixels refused, 16384 decoded; NULLs refused)\n");
}

static void testRead(void)
{
    char path[256], why[256];
    const char *directory = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    Image image = makeStripes("read", 123, 45);
    int width, height, failuresBefore = failures;
    uint32_t *pixels;

    snprintf(path, sizeof path, "%s/png_decode_test-%ld.png", directory, (long)getpid());
    if (pngWrite(path, image.pixels, image.width, image.height) != 0)
        fail("pngWrite", strerror(errno));
    else if (!(pixels = pngRead(path, &width, &height, why, sizeof why)))
        fail("pngRead", why);
    else {
        if (width != image.width || height != image.height || !samePixels(&image, pixels, why, sizeof why))
            fail("pngRead", "the pixels read back differ");
        free(pixels);
    }
    remove(path);
    free(image.pixels);

    errno = 0;
    why[0] = '\0';
    if (pngRead(path, &width, &height, why, sizeof why) != NULL || errno != ENOENT || why[0] == '\0')
        fail("pngRead of a missing file", "not NULL with errno ENOENT and a reason");
    errno = 0;
    if (pngRead(directory, &width, &height, why, sizeof why) != NULL || errno != EISDIR)
        fail("pngRead of a directory", errno ? strerror(errno) : "errno is not set");
    errno = 0;
    if (pngRead(NULL, &width, &height, why, sizeof why) != NULL || errno != EINVAL)
        fail("pngRead of NULL", "not refused with EINVAL");
    if (failures == failuresBefore)
        printf("pngRead ok (reads back what pngWrite wrote; missing file -> ENOENT, directory -> EISDIR)\n");
}

/* ---- 2. Fixtures ---- */

typedef struct {
    unsigned char *bytes;
    size_t size;
} Bytes;

/* The whole file, or bytes NULL if it cannot be read. */
static Bytes readFile(const char *path)
{
    Bytes file = {NULL, 0};
    FILE *in = fopen(path, "rb");
    long length;

    if (!in)
        return file;
    if (fseek(in, 0, SEEK_END) == 0 && (length = ftell(in)) >= 0 && fseek(in, 0, SEEK_SET) == 0) {
        file.bytes = allocateOrDie((size_t)length);
        file.size = fread(file.bytes, 1, (size_t)length, in);
        if (file.size != (size_t)length) {
            free(file.bytes);
            file.bytes = NULL;
        }
    }
    fclose(in);
    return file;
}

static int compareNames(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The names (without ".png") of the PNGs in the directory, sorted; *count of them. */
static char **listPngs(const char *directory, int *count)
{
    DIR *dir = opendir(directory);
    struct dirent *entry;
    char **names = NULL;
    int capacity = 0;

    *count = 0;
    if (!dir)
        return NULL;
    while ((entry = readdir(dir)) != NULL) {
        size_t length = strlen(entry->d_name);
        if (length > 4 && strcmp(entry->d_name + length - 4, ".png") == 0) {
            if (*count == capacity) {
                capacity = capacity ? 2 * capacity : 64;
                names = realloc(names, (size_t)capacity * sizeof *names);
                if (!names) {
                    fprintf(stderr, "out of memory\n");
                    exit(2);
                }
            }
            names[*count] = allocateOrDie(length - 3);
            memcpy(names[*count], entry->d_name, length - 4);
            names[*count][length - 4] = '\0';
            (*count)++;
        }
    }
    closedir(dir);
    qsort(names, (size_t)*count, sizeof *names, compareNames);
    return names;
}

static uint32_t loadLittle32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* Decodes with pngRead and compares with the .rgba file. */
static void checkGoodFixture(const char *name, const char *pngPath, Bytes expected)
{
    char why[256] = "", detail[320];
    int width, height;
    uint32_t *pixels = pngRead(pngPath, &width, &height, why, sizeof why);
    size_t i, count;

    if (expected.size < 8) {
        fail(name, "the .rgba file is too short");
        free(pixels);
        return;
    }
    count = (size_t)loadLittle32(expected.bytes) * loadLittle32(expected.bytes + 4);
    if (!pixels) {
        snprintf(detail, sizeof detail, "refused: %s", why);
        fail(name, detail);
        return;
    }
    if ((uint32_t)width != loadLittle32(expected.bytes) || (uint32_t)height != loadLittle32(expected.bytes + 4)
        || expected.size != 8 + 4 * count) {
        snprintf(detail, sizeof detail, "decoded as %dx%d, the .rgba file says %lux%lu", width, height,
                 (unsigned long)loadLittle32(expected.bytes), (unsigned long)loadLittle32(expected.bytes + 4));
        fail(name, detail);
        free(pixels);
        return;
    }
    for (i = 0; i < count; i++) {
        const unsigned char *p = expected.bytes + 8 + 4 * i;
        uint32_t want = (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
        if (pixels[i] != want) {
            snprintf(detail, sizeof detail, "pixel %lu is %08lx, expected %08lx (ABGR)", (unsigned long)i,
                     (unsigned long)pixels[i], (unsigned long)want);
            fail(name, detail);
            break;
        }
    }
    if (i == count)
        printf("fixture ok      %-34s %5dx%-5d\n", name, width, height);
    free(pixels);
}

/* The text after "expect: " in the .error file, lower-cased, or "" if it has none. */
static void expectedWords(Bytes errorFile, char *words, size_t size)
{
    const char *text = (const char *)errorFile.bytes, *end = text + errorFile.size, *at;
    size_t n = 0;

    words[0] = '\0';
    for (at = text; at + 8 <= end; at++)
        if (memcmp(at, "expect: ", 8) == 0 && (at == text || at[-1] == '\n'))
            break;
    if (at + 8 > end)
        return;
    for (at += 8; at < end && *at != '\n' && n + 1 < size; at++)
        words[n++] = (char)tolower((unsigned char)*at);
    words[n] = '\0';
}

static void lowerCase(char *text)
{
    for (; *text; text++)
        *text = (char)tolower((unsigned char)*text);
}

static void checkBadFixture(const char *name, const char *pngPath, Bytes errorFile)
{
    char why[256] = "", lower[256], words[128], detail[512];
    int width, height;
    uint32_t *pixels;

    errno = 0;
    pixels = pngRead(pngPath, &width, &height, why, sizeof why);
    expectedWords(errorFile, words, sizeof words);
    strcpy(lower, why);
    lowerCase(lower);
    if (pixels)
        fail(name, "was decoded, but must be refused");
    else if (errno != EINVAL)
        fail(name, errno ? strerror(errno) : "errno is not set");
    else if (why[0] == '\0')
        fail(name, "refused without a reason");
    else if (!strstr(lower, words)) {
        snprintf(detail, sizeof detail, "refused, but the reason \"%s\" does not mention \"%s\"", why, words);
        fail(name, detail);
    } else
        printf("fixture refused %-34s %s\n", name, why);
    free(pixels);
}

/* Checks every fixture; keeps the small valid ones in seeds for the fuzz loop. */
static void testFixtures(const char *directory, Bytes *seeds, int *seedCount)
{
    int count, i, good = 0, bad = 0;
    char **names = listPngs(directory, &count);
    char path[4096], summary[128];

    if (!names || count == 0) {
        fail(directory, "no fixtures found (run tests/png_make_fixtures.py DIR first)");
        free(names);
        return;
    }
    for (i = 0; i < count; i++) {
        char pngPath[4096];
        Bytes expected, errorFile;
        snprintf(pngPath, sizeof pngPath, "%s/%s.png", directory, names[i]);
        snprintf(path, sizeof path, "%s/%s.rgba", directory, names[i]);
        expected = readFile(path);
        snprintf(path, sizeof path, "%s/%s.error", directory, names[i]);
        errorFile = readFile(path);
        if (expected.bytes && errorFile.bytes)
            fail(names[i], "has both a .rgba and a .error file");
        else if (expected.bytes) {
            Bytes png = readFile(pngPath);
            checkGoodFixture(names[i], pngPath, expected);
            if (png.bytes && png.size <= MAX_FUZZ_SEED_BYTES && *seedCount < MAX_FUZZ_SEEDS)
                seeds[(*seedCount)++] = png;
            else
                free(png.bytes);
            good++;
        } else if (errorFile.bytes) {
            checkBadFixture(names[i], pngPath, errorFile);
            bad++;
        } else
            fail(names[i], "has neither a .rgba nor a .error file");
        free(expected.bytes);
        free(errorFile.bytes);
        free(names[i]);
    }
    free(names);
    snprintf(summary, sizeof summary, "%d valid fixtures decoded, %d broken ones refused", good, bad);
    if (good == 0 || bad == 0)
        fail(directory, "needs both valid and broken fixtures");
    printf("fixtures: %s\n", summary);
}

/* ---- 3. The mutation fuzz loop ---- */

/* Reasons seen, with their numbers taken out, and how often. */
#define MAX_REASONS 64

typedef struct {
    char text[96];
    int count;
} Reason;

typedef struct {
    Reason reasons[MAX_REASONS];
    int reasonCount, decoded, refused, crcRepaired;
} FuzzTally;

static void tallyReason(FuzzTally *tally, const char *why)
{
    char text[96];
    size_t n = 0;
    int i;

    for (; *why && n + 1 < sizeof text; why++) {
        if (isdigit((unsigned char)*why)) {
            if (n == 0 || text[n - 1] != '#')
                text[n++] = '#';
        } else
            text[n++] = *why;
    }
    text[n] = '\0';
    for (i = 0; i < tally->reasonCount; i++)
        if (strcmp(tally->reasons[i].text, text) == 0) {
            tally->reasons[i].count++;
            return;
        }
    if (tally->reasonCount < MAX_REASONS) {
        strcpy(tally->reasons[tally->reasonCount].text, text);
        tally->reasons[tally->reasonCount++].count = 1;
    }
}

static int compareReasons(const void *a, const void *b)
{
    return ((const Reason *)b)->count - ((const Reason *)a)->count;
}

/* Applies one to four random changes; returns the new size (at most size + MAX_GROWTH). */
static size_t mutate(unsigned char *bytes, size_t size, uint32_t *state)
{
    static const unsigned char interesting[4] = {0x00, 0xFF, 0x7F, 0x80};
    int changes = 1 + (int)(nextRandom(state) % 4), grown = 0;

    while (changes-- > 0 && size > 0) {
        size_t at = nextRandom(state) % size, n = 1 + nextRandom(state) % 8, i;
        switch (nextRandom(state) % 6) {
        case 0:
            bytes[at] = (unsigned char)nextRandom(state);
            break;
        case 1:
            bytes[at] ^= (unsigned char)(1u << (nextRandom(state) % 8));
            break;
        case 2:
            size = at;
            break;
        case 3:
            if (grown + (int)n <= MAX_GROWTH) {
                memmove(bytes + at + n, bytes + at, size - at);
                for (i = 0; i < n; i++)
                    bytes[at + i] = (unsigned char)nextRandom(state);
                size += n;
                grown += (int)n;
            }
            break;
        case 4:
            n = n < size - at ? n : size - at;
            memmove(bytes + at, bytes + at + n, size - at - n);
            size -= n;
            break;
        default:
            for (i = 0; i < n % 4 + 1 && at + i < size; i++)
                bytes[at + i] = interesting[nextRandom(state) % 4];
            break;
        }
    }
    return size;
}

/* Decodes one mutant; whatever comes back must be a proper image or a proper refusal. Returns 1 if it decoded. */
static int decodeMutant(const unsigned char *bytes, size_t size, FuzzTally *tally, const char *mode, int mutant)
{
    char why[256] = "", detail[400];
    int width = -1, height = -1;
    uint32_t *pixels;

    errno = 0;
    pixels = pngDecode(bytes, size, &width, &height, why, sizeof why);
    if (pixels) {
        size_t i, count = (size_t)width * (size_t)height;
        uint32_t mix = 0;
        if (width <= 0 || height <= 0 || width > 16384 || height > 16384 || count > (64u << 20))
            fail("fuzz", "a decoded image has impossible dimensions");
        for (i = 0; i < count; i++) /* every pixel is read, so valgrind sees any left unset */
            mix = mix * 31 + pixels[i];
        if (mix == 0x5EED5EEDu)
            printf("(an unlikely checksum)\n");
        tally->decoded++;
        free(pixels);
        return 1;
    }
    tally->refused++;
    if ((errno != EINVAL && errno != ENOMEM) || why[0] == '\0') {
        snprintf(detail, sizeof detail, "%s mutant %d refused with errno %d and reason \"%s\"", mode, mutant, errno,
                 why);
        fail("fuzz", detail);
    }
    tallyReason(tally, why);
    return 0;
}

static void printTally(FuzzTally *tally, int shownAtMost)
{
    int shown;

    qsort(tally->reasons, (size_t)tally->reasonCount, sizeof tally->reasons[0], compareReasons);
    for (shown = 0; shown < tally->reasonCount && shown < shownAtMost; shown++)
        printf("    %6d  %s\n", tally->reasons[shown].count, tally->reasons[shown].text);
    if (tally->reasonCount > shown)
        printf("    (and %d rarer reasons)\n", tally->reasonCount - shown);
}

/* A valid PNG cut into what comes before its IDAT chunks, their joined data, and what comes after. */
typedef struct {
    Bytes head, stream, tail;
} SplitPng;

static SplitPng splitPng(const Bytes *png)
{
    SplitPng split = {{png->bytes, 8}, {NULL, 0}, {NULL, 0}};
    size_t at = 8, firstIdat = 0, afterIdat = 0;

    split.stream.bytes = allocateOrDie(png->size);
    while (at + 12 <= png->size) {
        uint32_t length = loadBig32(png->bytes + at);
        if (length > png->size - at - 12)
            break;
        if (memcmp(png->bytes + at + 4, "IDAT", 4) == 0) {
            if (firstIdat == 0)
                firstIdat = at;
            memcpy(split.stream.bytes + split.stream.size, png->bytes + at + 8, length);
            split.stream.size += length;
            afterIdat = at + 12 + length;
        }
        at += 12 + (size_t)length;
    }
    split.head.size = firstIdat;
    split.tail.bytes = png->bytes + afterIdat;
    split.tail.size = png->size - afterIdat;
    return split;
}

static size_t appendChunk(unsigned char *out, const char *type, const unsigned char *data, size_t length)
{
    storeBig32(out, (uint32_t)length);
    memcpy(out + 4, type, 4);
    if (length > 0) /* IEND has no data, and memcpy may not be given NULL even for 0 bytes */
        memcpy(out + 8, data, length);
    storeBig32(out + 8 + length, crc32Of(out + 4, 4 + length));
    return 12 + length;
}

/* head, the stream in one to three IDAT chunks cut at random, then tail. Returns the size. */
static size_t reframe(unsigned char *out, const SplitPng *split, const unsigned char *stream, size_t size,
                      uint32_t *state)
{
    size_t at = split->head.size, done = 0;
    int pieces = 1 + (int)(nextRandom(state) % 3);

    memcpy(out, split->head.bytes, split->head.size);
    while (pieces-- > 0) {
        size_t length = pieces == 0 || size == done ? size - done : nextRandom(state) % (size - done + 1);
        at += appendChunk(out + at, "IDAT", stream + done, length);
        done += length;
    }
    memcpy(out + at, split->tail.bytes, split->tail.size);
    return at + split->tail.size;
}

/* Modes (a) and (b): the whole file mutated (CRCs repaired half the time), or only its zlib stream. */
static void fuzzMutants(const Bytes *seeds, int seedCount, int mutants, uint32_t seed)
{
    FuzzTally wholeTally, streamTally;
    SplitPng splits[MAX_FUZZ_SEEDS];
    unsigned char *buffer, *stream;
    size_t largest = 0;
    uint32_t state = seed ? seed : 1;
    double start = nowMs();
    int i;

    memset(&wholeTally, 0, sizeof wholeTally);
    memset(&streamTally, 0, sizeof streamTally);
    for (i = 0; i < seedCount; i++) {
        largest = seeds[i].size > largest ? seeds[i].size : largest;
        splits[i] = splitPng(&seeds[i]);
    }
    buffer = allocateOrDie(largest + MAX_GROWTH + 3 * 12);
    stream = allocateOrDie(largest + MAX_GROWTH);
    for (i = 0; i < mutants; i++) {
        const Bytes *original = &seeds[i % seedCount];
        const SplitPng *split = &splits[i % seedCount];
        size_t size;
        if (i % 2 == 0) {
            memcpy(buffer, original->bytes, original->size);
            size = mutate(buffer, original->size, &state);
            if (nextRandom(&state) & 1) {
                repairCrcs(buffer, size);
                wholeTally.crcRepaired++;
            }
            decodeMutant(buffer, size, &wholeTally, "whole-file", i);
        } else {
            memcpy(stream, split->stream.bytes, split->stream.size);
            size = mutate(stream, split->stream.size, &state);
            size = reframe(buffer, split, stream, size, &state);
            decodeMutant(buffer, size, &streamTally, "stream", i);
        }
    }
    free(buffer);
    free(stream);
    for (i = 0; i < seedCount; i++)
        free(splits[i].stream.bytes);
    printf("fuzz: %d mutants of %d valid PNGs (seed %lu) in %.0f ms\n", mutants, seedCount, (unsigned long)seed,
           nowMs() - start);
    printf("  (a) whole file mutated, %d of them with CRCs repaired: %d decoded, %d refused\n",
           wholeTally.crcRepaired, wholeTally.decoded, wholeTally.refused);
    printTally(&wholeTally, 8);
    printf("  (b) only the zlib stream mutated, then put in valid chunks: %d decoded, %d refused\n",
           streamTally.decoded, streamTally.refused);
    printTally(&streamTally, 12);
}

/* Adler-32 as RFC 1950 defines it, the slow way: independent of png_decode.c. */
static uint32_t adler32Of(const unsigned char *bytes, size_t count)
{
    uint32_t a = 1, b = 0;

    while (count-- > 0) {
        a = (a + *bytes++) % 65521u;
        b = (b + a) % 65521u;
    }
    return b << 16 | a;
}

/* A PNG of the scanlines (filter bytes included) in stored deflate blocks cut at random. Returns its size. */
static size_t pngOfScanlines(unsigned char *out, uint32_t width, uint32_t height, int colourType,
                             const unsigned char *scanlines, size_t length, unsigned char *zlib, uint32_t *state)
{
    static const unsigned char signature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
    unsigned char header[13] = {0};
    size_t at = 0, z = 2, done = 0;

    zlib[0] = 0x78;
    zlib[1] = 0x01;
    do {
        size_t piece = length - done == 0 ? 0 : 1 + nextRandom(state) % (length - done);
        zlib[z] = piece == length - done; /* BFINAL on the last, stored type 0 */
        zlib[z + 1] = (unsigned char)(piece & 0xFF);
        zlib[z + 2] = (unsigned char)(piece >> 8);
        zlib[z + 3] = (unsigned char)(~piece & 0xFF);
        zlib[z + 4] = (unsigned char)((~piece >> 8) & 0xFF);
        memcpy(zlib + z + 5, scanlines + done, piece);
        z += 5 + piece;
        done += piece;
    } while (done < length);
    storeBig32(zlib + z, adler32Of(scanlines, length));
    z += 4;

    memcpy(out, signature, 8);
    at = 8;
    storeBig32(header, width);
    storeBig32(header + 4, height);
    header[8] = 8;
    header[9] = (unsigned char)colourType;
    at += appendChunk(out + at, "IHDR", header, 13);
    at += appendChunk(out + at, "IDAT", zlib, z);
    at += appendChunk(out + at, "IEND", NULL, 0);
    return at;
}

static int channelsFor(int colourType)
{
    return colourType == 0 ? 1 : colourType == 2 ? 3 : colourType == 4 ? 2 : 4;
}

/* Rows stored with filter type 0 decode to their bytes as they are, whatever the rows around them. */
static int unfilteredRowsMatch(const uint32_t *pixels, uint32_t width, uint32_t height, int colourType,
                               const unsigned char *scanlines)
{
    int channels = channelsFor(colourType);
    size_t rowBytes = (size_t)width * (size_t)channels;
    uint32_t x, y;

    for (y = 0; y < height; y++) {
        const unsigned char *row = scanlines + (size_t)y * (1 + rowBytes);
        if (row[0] != 0)
            continue;
        for (x = 0; x < width; x++) {
            const unsigned char *s = row + 1 + (size_t)x * (size_t)channels;
            uint32_t want = colourType == 0   ? rgb(s[0], s[0], s[0])
                            : colourType == 4 ? (rgb(s[0], s[0], s[0]) & 0xFFFFFFu) | (uint32_t)s[1] << 24
                            : colourType == 2 ? rgb(s[0], s[1], s[2])
                                              : (rgb(s[0], s[1], s[2]) & 0xFFFFFFu) | (uint32_t)s[3] << 24;
            if (pixels[(size_t)y * width + x] != want)
                return 0;
        }
    }
    return 1;
}

/* Mode (c): random scanlines with mostly valid filter bytes, in a well-formed file, so that the
   damage reaches the filters. A file decodes exactly when every filter byte is 0 to 4. */
static void fuzzScanlines(int cases, uint32_t seed)
{
    static const int colourTypes[4] = {0, 2, 4, 6};
    enum { MAX_WIDTH = 40, MAX_HEIGHT = 12, MAX_SCANLINES = MAX_HEIGHT * (1 + 4 * MAX_WIDTH) };
    unsigned char scanlines[MAX_SCANLINES], zlib[MAX_SCANLINES * 6 + 16], png[MAX_SCANLINES * 6 + 128];
    uint32_t state = seed * 2654435761u + 1;
    int i, decoded = 0, refused = 0;
    char detail[128];

    for (i = 0; i < cases; i++) {
        uint32_t width = 1 + nextRandom(&state) % MAX_WIDTH, height = 1 + nextRandom(&state) % MAX_HEIGHT, y;
        int colourType = colourTypes[nextRandom(&state) % 4], channels = channelsFor(colourType);
        size_t rowBytes = width * (size_t)channels, length = height * (1 + rowBytes), k, size;
        int valid = 1, gotWidth, gotHeight;
        uint32_t *pixels;

        for (k = 0; k < length; k++)
            scanlines[k] = (unsigned char)nextRandom(&state);
        for (y = 0; y < height; y++) {
            unsigned char *type = scanlines + y * (1 + rowBytes);
            *type = nextRandom(&state) % 64 == 0 ? (unsigned char)(5 + nextRandom(&state) % 251)
                                                  : (unsigned char)(nextRandom(&state) % 5);
            valid &= *type <= 4;
        }
        size = pngOfScanlines(png, width, height, colourType, scanlines, length, zlib, &state);
        pixels = pngDecode(png, size, &gotWidth, &gotHeight, NULL, 0);
        if (!pixels != !valid || (pixels && (gotWidth != (int)width || gotHeight != (int)height))) {
            snprintf(detail, sizeof detail, "case %d (%lux%lu, colour type %d) was %s", i, (unsigned long)width,
                     (unsigned long)height, colourType, pixels ? "decoded, but must be refused" : "refused");
            fail("scanline fuzz", detail);
        } else if (pixels && !unfilteredRowsMatch(pixels, width, height, colourType, scanlines)) {
            snprintf(detail, sizeof detail, "case %d: a row with filter type 0 decoded to other pixels", i);
            fail("scanline fuzz", detail);
        }
        decoded += pixels != NULL;
        refused += pixels == NULL;
        free(pixels);
    }
    printf("  (c) %d random scanline sets, all colour types and filters, in stored blocks: %d decoded, %d refused"
           " (as their filter bytes require)\n", cases, decoded, refused);
}

/* The encoder's own output, for the fuzz loop to start from. */
static void addEncodedSeed(Bytes *seeds, int *seedCount, Image image)
{
    Bytes png;

    png.bytes = pngEncode(image.pixels, image.width, image.height, &png.size);
    if (!png.bytes)
        fail(image.name, "pngEncode returned NULL");
    else if (*seedCount < MAX_FUZZ_SEEDS)
        seeds[(*seedCount)++] = png;
    else
        free(png.bytes);
    free(image.pixels);
}

int main(int argc, char **argv)
{
    Bytes seeds[MAX_FUZZ_SEEDS];
    int seedCount = 0, mutants = DEFAULT_MUTANTS, i;
    uint32_t seed = 20240601u;
    const char *fixtures = NULL;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-n") == 0 && i + 1 < argc)
            mutants = atoi(argv[++i]);
        else if (strcmp(argv[i], "-s") == 0 && i + 1 < argc)
            seed = (uint32_t)strtoul(argv[++i], NULL, 10);
        else if (argv[i][0] != '-' && !fixtures)
            fixtures = argv[i];
        else {
            fprintf(stderr, "usage: %s [-n MUTANTS] [-s SEED] [FIXTUREDIR]\n", argv[0]);
            return 2;
        }
    }

    testRoundTrip(makeNoise("noise_1x1", 1, 1, 7));
    testRoundTrip(makeNoise("noise_7x3", 7, 3, 8));
    testRoundTrip(makeFlat("flat_7x3", 7, 3));
    testRoundTrip(makeNoise("noise_97x31", 97, 31, 9));
    testRoundTrip(makeNoise("noise_1x700", 1, 700, 10));
    testRoundTrip(makeFlat("flat_640x480", 640, 480));
    testRoundTrip(makeStripes("stripes_640x480", 640, 480));
    testRoundTrip(makeFrame("frame_640x480", 640, 480));
    testRoundTrip(makeNoise("noise_640x480", 640, 480, 11));
    testRoundTrip(makeWide("both_1280x480"));
    testRoundTrip(makeNoise("noise_1280x480", 1280, 480, 12));
    testLimitsAndArguments();
    testRead();

    timeEncodedDecode(makeFrame("frame 640x480 (pngEncode)", 640, 480));
    timeEncodedDecode(makeStripes("stripes 640x480 (pngEncode)", 640, 480));
    timeEncodedDecode(makeNoise("noise 640x480 (pngEncode)", 640, 480, 13));

    if (fixtures) {
        char path[4096];
        Bytes frame;
        testFixtures(fixtures, seeds, &seedCount);
        snprintf(path, sizeof path, "%s/frame_640x480.png", fixtures);
        frame = readFile(path);
        if (frame.bytes)
            timeDecode("frame 640x480 (Python zlib -6)", frame.bytes, frame.size);
        free(frame.bytes);
    }

    addEncodedSeed(seeds, &seedCount, makeNoise("seed 1x1", 1, 1, 14));
    addEncodedSeed(seeds, &seedCount, makeNoise("seed 7x3", 7, 3, 15));
    addEncodedSeed(seeds, &seedCount, makeNoise("seed 37x23", 37, 23, 16));
    addEncodedSeed(seeds, &seedCount, makeStripes("seed 64x48", 64, 48));
    addEncodedSeed(seeds, &seedCount, makeFrame("seed 120x90", 120, 90));
    addEncodedSeed(seeds, &seedCount, makeFlat("seed 50x50", 50, 50));
    if (mutants > 0 && seedCount > 0) {
        fuzzMutants(seeds, seedCount, mutants, seed);
        fuzzScanlines(mutants / 4, seed);
    }
    for (i = 0; i < seedCount; i++)
        free(seeds[i].bytes);

    if (failures > 0) {
        fprintf(stderr, "%d failure(s)\n", failures);
        return 1;
    }
    printf("all png decode checks passed\n");
    return 0;
}

/*
 * png_encode.c - times the engine's pngEncode on real pictures, for
 * tests/bench/png.sh.
 *
 * Usage: png_encode RUNS FILE.png...
 * Each file is read with the grader's decoder (its pixels are what gets
 * encoded; the file's own bytes do not matter), then encoded RUNS times. One
 * line per file: its size, the bytes pngEncode gives (what the viewer's --png
 * and make handout would write for those pixels), and the median encode time
 * of the RUNS, by the wall clock and by the process's CPU time (which a busy
 * machine disturbs less). Exits 1, with a message, if a file cannot be read
 * or encoded; 2 on bad usage.
 *
 * Build: cc -std=gnu99 -O2 -Iskeleton/engine -Igrader tests/bench/png_encode.c \
 *            skeleton/engine/png.c grader/compare/png_decode.c grader/core/inflate.c -o png_encode
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#endif

#include "png.h"
#include "compare/png_decode.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_RUNS 101

static double secondsOf(clockid_t clock)
{
    struct timespec t;
    clock_gettime(clock, &t);
    return (double)t.tv_sec + (double)t.tv_nsec / 1e9;
}

static int compareDoubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The median of count values (sorted in place); the mean of the middle two for an even count. */
static double medianOf(double *values, int count)
{
    qsort(values, (size_t)count, sizeof *values, compareDoubles);
    return count % 2 ? values[count / 2] : (values[count / 2 - 1] + values[count / 2]) / 2;
}

/* Encodes the file's pixels runs times and prints its line. Returns 0, or 1 on failure. */
static int benchFile(const char *path, int runs)
{
    double wall[MAX_RUNS], cpu[MAX_RUNS];
    char why[200];
    int width, height, run;
    size_t size = 0;
    uint32_t *pixels = pngRead(path, &width, &height, why, sizeof why);
    const char *name = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;

    if (!pixels) {
        fprintf(stderr, "png_encode: %s: %s\n", path, why);
        return 1;
    }
    for (run = 0; run < runs; run++) {
        double wallStart = secondsOf(CLOCK_MONOTONIC), cpuStart = secondsOf(CLOCK_PROCESS_CPUTIME_ID);
        unsigned char *png = pngEncode(pixels, width, height, &size);
        cpu[run] = secondsOf(CLOCK_PROCESS_CPUTIME_ID) - cpuStart;
        wall[run] = secondsOf(CLOCK_MONOTONIC) - wallStart;
        if (!png) {
            fprintf(stderr, "png_encode: %s: pngEncode failed\n", path);
            free(pixels);
            return 1;
        }
        free(png);
    }
    printf("  %-24s %4dx%-4d %8lu bytes   median %7.2f ms (by CPU time %7.2f ms)\n", name, width, height,
           (unsigned long)size, 1000 * medianOf(wall, runs), 1000 * medianOf(cpu, runs));
    free(pixels);
    return 0;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 0, i, failed = 0;

    if (argc < 3 || runs < 1 || runs > MAX_RUNS) {
        fprintf(stderr, "usage: png_encode RUNS FILE.png... (RUNS from 1 to %d)\n", MAX_RUNS);
        return 2;
    }
    for (i = 2; i < argc; i++)
        failed |= benchFile(argv[i], runs);
    return failed;
}

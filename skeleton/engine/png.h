/*
 * png.h - a small, dependency-free PNG writer (png.c is the whole of it).
 *
 * It turns a block of pixels into an 8-bit RGB PNG (colour type 2, no
 * interlacing), held in memory or written to a file. It needs only the C
 * standard library and POSIX (getpid and lstat, for pngWrite); the zlib
 * stream inside is made in png.c too, with real compression: each row gets
 * the PNG filter that suits it best, repeats are found with LZ77, and each
 * block is Huffman-coded with the codes that suit it. The same pixels always
 * give the same bytes.
 *
 * Pixel format: width x height uint32_t pixels, row-major, so pixel (x, y) is
 * abgr[y * width + x]. Each pixel is ABGR as the renderer stores it:
 *     red = p & 0xFF, green = (p >> 8) & 0xFF, blue = (p >> 16) & 0xFF;
 * the alpha byte (p >> 24) is ignored, since the PNG has no alpha channel.
 *
 * The two functions:
 *     pngEncode  returns the PNG bytes in a malloc'd buffer (you free it).
 *     pngWrite   encodes and saves to a file, replacing it all at once.
 *
 * Errors: dimensions must be positive, and the image must not be too large:
 * its filtered data, height * (1 + 3 * width) bytes, must stay under 2 GiB.
 * pngEncode returns NULL for bad arguments (errno EINVAL) or when memory runs
 * out (errno ENOMEM). pngWrite returns -1 with errno set: EINVAL or ENOMEM as
 * above, or whatever the failing fopen/fwrite/fflush/fclose/rename reported.
 *
 * Example:
 *     if (pngWrite("frame.png", screenBuffer, WINDOW_WIDTH, WINDOW_HEIGHT) != 0)
 *         perror("frame.png");
 *
 * (Reading PNGs back is the grader's job: grader/compare/png_decode.h.)
 */
#ifndef PNG_H
#define PNG_H

#include <stddef.h>
#include <stdint.h>

/* Encodes width x height ABGR pixels (pixel (x,y) at [y*width+x]) as an 8-bit RGB PNG in memory.
   Returns a malloc'd buffer the caller frees, its length in *size; NULL on bad dimensions (<= 0, or too
   large to fit; errno EINVAL) or allocation failure (errno ENOMEM). */
unsigned char *pngEncode(const uint32_t *abgr, int width, int height, size_t *size);

/* Encodes and writes to path. Returns 0, or -1 with errno set (EINVAL for bad dimensions). Writes to a
   temporary file beside path and renames it into place, so a reader never sees half a file. */
int pngWrite(const char *path, const uint32_t *abgr, int width, int height);

#endif

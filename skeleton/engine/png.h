/*
 * png.h - a small, dependency-free PNG encoder and decoder.
 *
 * Encoding: turns a block of pixels into an 8-bit RGB PNG (colour type 2,
 * no interlacing), held in memory or written to a file. It needs only the C
 * standard library (and POSIX getpid() for pngWrite's temporary name); the
 * zlib stream inside is produced here too, with real compression: each row
 * gets the PNG filter that suits it best, repeats are found with LZ77, and
 * the result is coded with Huffman codes built for each block.
 *
 * Decoding: reads back what this encoder and a student's tools (image
 * editors, screenshot tools, Python's zlib) write: 8-bit grey, grey+alpha,
 * RGB or RGBA, not interlaced, not palette-based. The zlib stream is inflated
 * here as well. Everything in the file is checked (each chunk's CRC, the
 * Adler-32, every Huffman table and back-reference), so a damaged file is
 * refused with a one-line reason and is never read out of bounds.
 *
 * Pixel format: width x height uint32_t pixels, row-major, so pixel (x, y) is
 * abgr[y * width + x]. Each pixel is ABGR as the renderer stores it:
 *     red = p & 0xFF, green = (p >> 8) & 0xFF, blue = (p >> 16) & 0xFF;
 * the encoder ignores the alpha byte (p >> 24), since its PNG has no alpha
 * channel; the decoder fills it from the file, or with 0xFF if it has none.
 *
 * The four functions:
 *     pngEncode  returns the PNG bytes in a malloc'd buffer (you free it).
 *     pngWrite   encodes and saves to a file, replacing it all at once.
 *     pngDecode  returns the pixels of a PNG held in memory (you free them).
 *     pngRead    reads a PNG file and decodes it.
 *
 * Errors: dimensions must be positive, and the image must not be too large:
 * its filtered data, height * (1 + 3 * width) bytes, must stay under 2 GiB.
 * pngEncode returns NULL for bad arguments (errno EINVAL) or when memory runs
 * out (errno ENOMEM). pngWrite returns -1 with errno set: EINVAL or ENOMEM as
 * above, or whatever the failing fopen/fwrite/fflush/fclose/rename reported.
 * pngDecode and pngRead return NULL with errno EINVAL (malformed or
 * unsupported data), ENOMEM, or (pngRead) the error of the failed read, and
 * say why in the caller's buffer.
 *
 * Examples:
 *     if (pngWrite("frame.png", screenBuffer, WINDOW_WIDTH, WINDOW_HEIGHT) != 0)
 *         perror("frame.png");
 *
 *     char why[160];
 *     int width, height;
 *     uint32_t *texture = pngRead("wall.png", &width, &height, why, sizeof why);
 *     if (!texture)
 *         fprintf(stderr, "wall.png: %s\n", why);
 */
#ifndef PNG_H
#define PNG_H

#include <stddef.h>
#include <stdint.h>

/* Encodes width x height pixels (row-major, pixel (x,y) at [y*width+x]) as an 8-bit RGB PNG (colour type 2) in memory.
   Pixels are ABGR uint32_t: red = p & 0xFF, green = (p >> 8) & 0xFF, blue = (p >> 16) & 0xFF; alpha (the high byte) is dropped.
   Returns a malloc'd buffer the caller frees, its length in *size; NULL on bad dimensions (<= 0, or too large to fit) or allocation failure. */
unsigned char *pngEncode(const uint32_t *abgr, int width, int height, size_t *size);

/* Encodes and writes to path. Returns 0, or -1 with errno set (EINVAL for bad dimensions). Writes to a temporary file beside path and renames it into place, so a reader never sees half a file. */
int pngWrite(const char *path, const uint32_t *abgr, int width, int height);

/* Decodes a PNG held in memory into ABGR pixels (the encoder's format: red in the low byte, alpha 0xFF
   for colour types without alpha). Supports what a student's tools and this encoder produce: 8-bit depth,
   colour types 0 (grey), 2 (RGB), 4 (grey+alpha), 6 (RGBA), no interlace; any IDAT split; all five filters;
   zlib streams with stored, fixed-Huffman and dynamic-Huffman blocks. Returns a malloc'd width*height array
   (the caller frees) and sets *width, *height; on any error returns NULL, sets errno (EINVAL for malformed or
   unsupported data, ENOMEM), and, when error is not NULL, writes a one-line reason into it. Never reads out of
   bounds, however damaged the input: every length, CRC, Huffman table and back-reference is checked. Images
   larger than 16384 x 16384 or 64 Mi pixels are refused. */
uint32_t *pngDecode(const unsigned char *data, size_t size, int *width, int *height, char *error, size_t errorSize);

/* Reads a file and decodes it; same results; errno from the read on I/O failure. */
uint32_t *pngRead(const char *path, int *width, int *height, char *error, size_t errorSize);

#endif

/*
 * png_decode.h - a small, dependency-free PNG decoder, for the comparison's
 * stored reference frames (the engine's skeleton/engine/png.h writes them).
 *
 * It reads back what the engine's encoder and a student's tools (image
 * editors, screenshot tools, Python's zlib) write: 8-bit grey, grey+alpha,
 * RGB or RGBA, not interlaced, not palette-based. The zlib stream's deflate
 * data is inflated by the grader's one inflater (core/inflate.h). Everything
 * in the file is checked (each chunk's CRC, the Adler-32, every Huffman table
 * and back-reference), so a damaged file is refused with a one-line reason
 * and is never read out of bounds.
 *
 * Pixel format: the engine's, width x height uint32_t pixels, row-major, so
 * pixel (x, y) is abgr[y * width + x], each ABGR:
 *     red = p & 0xFF, green = (p >> 8) & 0xFF, blue = (p >> 16) & 0xFF,
 *     alpha = p >> 24 (from the file, or 0xFF if it has none).
 *
 * The two functions:
 *     pngDecode  returns the pixels of a PNG held in memory (you free them).
 *     pngRead    reads a PNG file and decodes it.
 * Both return NULL with errno EINVAL (malformed or unsupported data), ENOMEM,
 * or (pngRead) the error of the failed read, and say why in the caller's
 * buffer.
 *
 * Example:
 *     char why[160];
 *     int width, height;
 *     uint32_t *frame = pngRead("reference-scene.png", &width, &height, why, sizeof why);
 *     if (!frame)
 *         fprintf(stderr, "reference-scene.png: %s\n", why);
 */
#ifndef PNG_DECODE_H
#define PNG_DECODE_H

#include <stddef.h>
#include <stdint.h>

/* Decodes a PNG held in memory into ABGR pixels (red in the low byte, alpha 0xFF for colour types
   without alpha). Supports 8-bit depth, colour types 0 (grey), 2 (RGB), 4 (grey+alpha), 6 (RGBA), no
   interlace; any IDAT split; all five filters; zlib streams with stored, fixed-Huffman and
   dynamic-Huffman blocks. Returns a malloc'd width*height array (the caller frees) and sets *width,
   *height; on any error returns NULL, sets errno (EINVAL for malformed or unsupported data, ENOMEM),
   and, when error is not NULL, writes a one-line reason into it. Never reads out of bounds, however
   damaged the input: every length, CRC, Huffman table and back-reference is checked. Images larger
   than 16384 x 16384 or 64 Mi pixels are refused. */
uint32_t *pngDecode(const unsigned char *data, size_t size, int *width, int *height, char *error, size_t errorSize);

/* Reads a file and decodes it; same results; errno from the read on I/O failure. */
uint32_t *pngRead(const char *path, int *width, int *height, char *error, size_t errorSize);

#endif

/*
 * png_decode.c - the PNG decoder described in png_decode.h.
 *
 * The pipeline, one section each below:
 *   PNG chunks, each checked -> the IDAT data joined -> zlib stream inflated
 *   -> row filters undone -> pixels.
 * The formats are those of RFC 1950 (zlib) and the PNG specification
 * (ISO/IEC 15948); the deflate data inside the zlib stream (RFC 1951) is
 * inflated by the grader's one inflater, core/inflate.h, and the zlib
 * header and Adler-32 around it are checked here.
 *
 * Why this is not beside the engine's encoder (skeleton/engine/png.c): only
 * the grader's comparison reads PNGs, so the student's engine holds just the
 * writer. The two share nothing but the formats; the few tables both need
 * (CRC-32, Adler-32, deflate's length and distance bases) are the formats'
 * own constants, written out in the engine (which a student builds without
 * the grader) and in the grader.
 *
 * Its memory is the exception core/memory.h names: a picture's size is what
 * an untrusted file claims, so running out fails that one picture with a
 * message rather than the grader.
 */
#include "compare/png_decode.h"
#include "core/inflate.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------------ */
/* A byte buffer that grows as it is appended to                            */
/* ------------------------------------------------------------------------ */

/* Once an allocation fails, failed is set and every later append is ignored,
   so callers check once at the end instead of after every byte. */
typedef struct {
    unsigned char *bytes;
    size_t length, capacity;
    int failed;
} ByteBuffer;

static int reserveBytes(ByteBuffer *buffer, size_t extra)
{
    size_t needed, capacity;
    unsigned char *grown;

    if (buffer->failed)
        return 0;
    if (extra <= buffer->capacity - buffer->length)
        return 1;
    if (extra > SIZE_MAX - buffer->length) {
        buffer->failed = 1;
        return 0;
    }
    needed = buffer->length + extra;
    capacity = buffer->capacity ? buffer->capacity : 256;
    while (capacity < needed)
        capacity = capacity > SIZE_MAX / 2 ? needed : capacity * 2;
    grown = realloc(buffer->bytes, capacity);
    if (!grown) {
        buffer->failed = 1;
        return 0;
    }
    buffer->bytes = grown;
    buffer->capacity = capacity;
    return 1;
}

static void appendBytes(ByteBuffer *buffer, const void *data, size_t count)
{
    if (count > 0 && reserveBytes(buffer, count)) {
        memcpy(buffer->bytes + buffer->length, data, count);
        buffer->length += count;
    }
}

/* ------------------------------------------------------------------------ */
/* Checksums: CRC-32 for PNG chunks, Adler-32 for the zlib stream           */
/* ------------------------------------------------------------------------ */

/* The table is rebuilt for every image (2048 cheap steps) so the decoder
   keeps no global state and is safe to call from several threads. */
static void buildCrcTable(uint32_t table[256])
{
    uint32_t n, c;
    int k;

    for (n = 0; n < 256; n++) {
        c = n;
        for (k = 0; k < 8; k++)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
}

static uint32_t updateCrc(const uint32_t table[256], uint32_t crc, const unsigned char *data, size_t count)
{
    while (count-- > 0)
        crc = table[(crc ^ *data++) & 0xFF] ^ (crc >> 8);
    return crc;
}

/* 5552 is the most bytes the two 32-bit sums can take, starting below 65521,
   before they could overflow; so the slow modulo runs once per 5552 bytes. */
#define ADLER_MODULUS 65521u
#define ADLER_RUN 5552

static uint32_t adler32(const unsigned char *data, size_t count)
{
    uint32_t a = 1, b = 0;

    while (count > 0) {
        size_t run = count < ADLER_RUN ? count : ADLER_RUN;
        count -= run;
        while (run-- > 0) {
            a += *data++;
            b += a;
        }
        a %= ADLER_MODULUS;
        b %= ADLER_MODULUS;
    }
    return (b << 16) | a;
}

/* ------------------------------------------------------------------------ */
/* The formats' constants                                                   */
/* ------------------------------------------------------------------------ */

enum { FILTER_NONE, FILTER_SUB, FILTER_UP, FILTER_AVERAGE, FILTER_PAETH, FILTER_COUNT };

/* Of left, above and upper left, the one nearest left + above - upperLeft (ties in that order). */
static unsigned char paethPredictor(int left, int above, int upperLeft)
{
    int estimate = left + above - upperLeft;
    int toLeft = abs(estimate - left), toAbove = abs(estimate - above), toUpperLeft = abs(estimate - upperLeft);
    int nearer = toAbove <= toUpperLeft ? above : upperLeft;

    return (unsigned char)(toLeft <= toAbove && toLeft <= toUpperLeft ? left : nearer);
}

/* Every PNG file starts with these bytes. */
static const unsigned char pngSignature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};

/* The errno a failed call left, or EIO if it left none. */
static int errnoOr(int fallback)
{
    return errno != 0 ? errno : fallback;
}

/* ------------------------------------------------------------------------ */
/* Why a decode failed                                                      */
/* ------------------------------------------------------------------------ */

#if defined(__GNUC__)
#define PRINTF_LIKE(formatIndex, firstArgument) __attribute__((format(printf, formatIndex, firstArgument)))
#else
#define PRINTF_LIKE(formatIndex, firstArgument)
#endif

/* Only the first failure is recorded: anything that fails after it is
   usually a consequence, and the first says best what is wrong. */
typedef struct {
    char *text;  /* the caller's buffer for the reason */
    size_t size; /* 0 when there is no buffer */
    int number;  /* the errno value to return; 0 while nothing has failed */
} DecodeError;

/* Records why the data is refused (errno EINVAL) and returns -1, for the caller to return. */
static int PRINTF_LIKE(2, 3) refuse(DecodeError *error, const char *format, ...)
{
    va_list arguments;

    if (error->number == 0) {
        error->number = EINVAL;
        if (error->size > 0) {
            va_start(arguments, format);
            vsnprintf(error->text, error->size, format, arguments);
            va_end(arguments);
        }
    }
    return -1;
}

static int runOutOfMemory(DecodeError *error)
{
    if (error->number == 0) {
        error->number = ENOMEM;
        if (error->size > 0)
            snprintf(error->text, error->size, "out of memory");
    }
    return -1;
}

/* ------------------------------------------------------------------------ */
/* The zlib stream around the deflate data (RFC 1950)                       */
/* ------------------------------------------------------------------------ */

static uint32_t loadBigEndian32(const unsigned char *in)
{
    return (uint32_t)in[0] << 24 | (uint32_t)in[1] << 16 | (uint32_t)in[2] << 8 | in[3];
}

/* The two bytes before the deflate data (RFC 1950 section 2.2). */
static int checkZlibHeader(const unsigned char *data, size_t size, DecodeError *error)
{
    unsigned method, flags;

    if (size < 2)
        return refuse(error, "the image data is too short to be a zlib stream");
    method = data[0];
    flags = data[1];
    if ((method << 8 | flags) % 31 != 0)
        return refuse(error, "bad zlib header: its check bits are wrong");
    if ((method & 15) != 8)
        return refuse(error, "bad zlib header: compression method %u is not deflate", method & 15);
    if (method >> 4 > 7)
        return refuse(error, "bad zlib header: window size code %u is over 7", method >> 4);
    if (flags & 0x20)
        return refuse(error, "bad zlib header: it needs a preset dictionary, which PNG does not allow");
    return 0;
}

/* After the deflate data comes the Adler-32 of what it inflates to, and then
   nothing: a byte more means the data is not what was written, so it is
   refused too. */
static int checkZlibTrailer(const unsigned char *trailer, size_t size, const unsigned char *inflated,
                            size_t inflatedSize, DecodeError *error)
{
    uint32_t stored, computed;

    if (size < 4)
        return refuse(error, "the zlib stream ends before its Adler-32 checksum (truncated)");
    if (size > 4)
        return refuse(error, "%zu unexpected bytes follow the end of the zlib stream", size - 4);
    stored = loadBigEndian32(trailer);
    computed = adler32(inflated, inflatedSize);
    if (stored != computed)
        return refuse(error, "bad Adler-32 checksum: the zlib stream says %08lx, its data gives %08lx",
                      (unsigned long)stored, (unsigned long)computed);
    return 0;
}

/* Inflates the zlib stream into *out, a new buffer of exactly expected bytes, which must be what it holds. The
   inflater stops at expected bytes, so a damaged file costs no more memory than its image would. */
static int inflateZlib(const unsigned char *data, size_t size, size_t expected, unsigned char **out,
                       DecodeError *error)
{
    InflateResult result;
    InflateStatus status;
    int checked;

    if (checkZlibHeader(data, size, error) != 0)
        return -1;
    status = inflateToBuffer(data + 2, size - 2, expected, out, &result);
    if (status == INFLATE_TOO_BIG)
        return refuse(error, "the compressed data inflates to more than the %zu bytes the image needs", expected);
    if (status == INFLATE_NO_MEMORY)
        return runOutOfMemory(error);
    if (status != INFLATE_OK)
        return refuse(error, "%s", result.reason);
    checked = checkZlibTrailer(data + 2 + result.consumed, size - 2 - result.consumed, *out, result.produced, error);
    if (checked == 0 && result.produced < expected)
        checked = refuse(error, "the image data is too short: %zu bytes, where the image needs %zu", result.produced,
                         expected);
    if (checked != 0) {
        free(*out);
        *out = NULL;
    }
    return checked;
}

/* ------------------------------------------------------------------------ */
/* Undoing the row filters                                                  */
/* ------------------------------------------------------------------------ */

/* Undoes one row's filter in place. prior is the row above, already
   unfiltered (zeros above the first row); a pixel left of the row's start
   counts as zero, so the first pixel's bytes are handled on their own. */
static void undoFilter(int type, unsigned char *restrict row, const unsigned char *restrict prior, size_t count,
                       size_t bytesPerPixel)
{
    size_t i;

    switch (type) {
    case FILTER_NONE:
        break;
    case FILTER_SUB:
        for (i = bytesPerPixel; i < count; i++)
            row[i] = (unsigned char)(row[i] + row[i - bytesPerPixel]);
        break;
    case FILTER_UP:
        for (i = 0; i < count; i++)
            row[i] = (unsigned char)(row[i] + prior[i]);
        break;
    case FILTER_AVERAGE:
        for (i = 0; i < bytesPerPixel; i++)
            row[i] = (unsigned char)(row[i] + (prior[i] >> 1));
        for (; i < count; i++)
            row[i] = (unsigned char)(row[i] + ((row[i - bytesPerPixel] + prior[i]) >> 1));
        break;
    default: /* Paeth, whose predictor is prior[i] when left and upper left are zero */
        for (i = 0; i < bytesPerPixel; i++)
            row[i] = (unsigned char)(row[i] + prior[i]);
        for (; i < count; i++) {
            unsigned char predicted = paethPredictor(row[i - bytesPerPixel], prior[i], prior[i - bytesPerPixel]);
            row[i] = (unsigned char)(row[i] + predicted);
        }
        break;
    }
}

enum { COLOUR_GREY = 0, COLOUR_RGB = 2, COLOUR_PALETTE = 3, COLOUR_GREY_ALPHA = 4, COLOUR_RGBA = 6 };

/* What the chunks say: the image header, and the zlib stream the IDAT chunks carry between them. */
typedef struct {
    uint32_t width, height;
    int colourType, channels;
    const unsigned char *stream; /* the zlib stream: in the file itself while there is one IDAT, else in joined */
    size_t streamLength;
    ByteBuffer joined;
} PngContents;

/* The bytes of one row's samples, after its filter type byte. */
static size_t rowBytesOf(const PngContents *png)
{
    return (size_t)png->width * (size_t)png->channels;
}

/* The inflated data: every row is its filter type byte and then its samples. */
static size_t scanlineBytesOf(const PngContents *png)
{
    return (size_t)png->height * (1 + rowBytesOf(png));
}

static int undoFilters(unsigned char *scanlines, const PngContents *png, DecodeError *error)
{
    size_t rowBytes = rowBytesOf(png);
    unsigned char *zeros = calloc(rowBytes, 1); /* the row above the first */
    const unsigned char *prior = zeros;
    uint32_t y;

    if (!zeros)
        return runOutOfMemory(error);
    for (y = 0; y < png->height; y++) {
        unsigned char *row = scanlines + (size_t)y * (1 + rowBytes);
        if (row[0] >= FILTER_COUNT) {
            free(zeros);
            return refuse(error, "row %lu has filter type %d, but only types 0 to 4 exist", (unsigned long)y,
                          row[0]);
        }
        undoFilter(row[0], row + 1, prior, rowBytes, (size_t)png->channels);
        prior = row + 1;
    }
    free(zeros);
    return 0;
}

/* ------------------------------------------------------------------------ */
/* From samples to ABGR pixels                                              */
/* ------------------------------------------------------------------------ */

static uint32_t abgrOf(unsigned red, unsigned green, unsigned blue, unsigned alpha)
{
    return (uint32_t)alpha << 24 | (uint32_t)blue << 16 | (uint32_t)green << 8 | red;
}

static void convertRow(const unsigned char *in, uint32_t width, int colourType, uint32_t *out)
{
    uint32_t x;

    switch (colourType) {
    case COLOUR_GREY:
        for (x = 0; x < width; x++, in++)
            out[x] = abgrOf(in[0], in[0], in[0], 0xFF);
        break;
    case COLOUR_GREY_ALPHA:
        for (x = 0; x < width; x++, in += 2)
            out[x] = abgrOf(in[0], in[0], in[0], in[1]);
        break;
    case COLOUR_RGB:
        for (x = 0; x < width; x++, in += 3)
            out[x] = abgrOf(in[0], in[1], in[2], 0xFF);
        break;
    default:
        for (x = 0; x < width; x++, in += 4)
            out[x] = abgrOf(in[0], in[1], in[2], in[3]);
        break;
    }
}

/* The pixels of the unfiltered scanlines, in a new array; NULL if memory runs out. */
static uint32_t *convertToAbgr(const unsigned char *scanlines, const PngContents *png, DecodeError *error)
{
    size_t rowBytes = rowBytesOf(png);
    uint32_t *pixels = malloc((size_t)png->width * (size_t)png->height * sizeof *pixels);
    uint32_t y;

    if (!pixels) {
        runOutOfMemory(error);
        return NULL;
    }
    for (y = 0; y < png->height; y++)
        convertRow(scanlines + (size_t)y * (1 + rowBytes) + 1, png->width, png->colourType,
                   pixels + (size_t)y * png->width);
    return pixels;
}

/* ------------------------------------------------------------------------ */
/* Reading the chunks                                                       */
/* ------------------------------------------------------------------------ */

/* Decoding is refused beyond these, before any memory is set aside for the image. */
#define MAX_DECODE_SIDE 16384u
#define MAX_DECODE_PIXELS (64u << 20)
#define MAX_CHUNK_LENGTH 0x7FFFFFFFu /* the PNG specification's limit */

typedef struct {
    uint32_t length;
    char type[5]; /* four letters and a terminating zero */
    const unsigned char *data;
} Chunk;

/* Where the reader is in the file's sequence of chunks. */
typedef struct {
    int chunksRead;
    int idatState; /* IDAT_NOT_YET, IDAT_RUNNING or IDAT_OVER: IDAT chunks must come one after another */
    int sawEnd;
} ChunkOrder;

enum { IDAT_NOT_YET, IDAT_RUNNING, IDAT_OVER };

/* Chunk types are four ASCII letters; checking keeps garbage out of messages. */
static int isChunkType(const unsigned char *type)
{
    int i;

    for (i = 0; i < 4; i++)
        if (!((type[i] >= 'A' && type[i] <= 'Z') || (type[i] >= 'a' && type[i] <= 'z')))
            return 0;
    return 1;
}

/* A lowercase first letter marks a chunk a decoder may skip without understanding it. */
static int isAncillary(const Chunk *chunk)
{
    return chunk->type[0] >= 'a';
}

static int isChunkNamed(const Chunk *chunk, const char *type)
{
    return memcmp(chunk->type, type, 4) == 0;
}

/* Reads the chunk at *offset and moves past it. Returns 0, or -1 if it is cut short, misnamed or fails its CRC. */
static int readChunk(const unsigned char *file, size_t size, size_t *offset, const uint32_t crcTable[256],
                     Chunk *chunk, DecodeError *error)
{
    const unsigned char *at = file + *offset;
    size_t left = size - *offset;
    uint32_t crc;

    if (left < 12)
        return refuse(error, "the file is truncated in the middle of a chunk header at byte %zu", *offset);
    if (!isChunkType(at + 4))
        return refuse(error, "the chunk at byte %zu has an invalid type (not four letters)", *offset);
    chunk->length = loadBigEndian32(at);
    memcpy(chunk->type, at + 4, 4);
    chunk->type[4] = '\0';
    if (chunk->length > MAX_CHUNK_LENGTH)
        return refuse(error, "the %s chunk claims %lu bytes, more than a PNG chunk may hold", chunk->type,
                      (unsigned long)chunk->length);
    if (chunk->length > left - 12)
        return refuse(error, "the file is truncated inside the %s chunk", chunk->type);
    chunk->data = at + 8;
    crc = updateCrc(crcTable, 0xFFFFFFFFu, at + 4, 4 + (size_t)chunk->length) ^ 0xFFFFFFFFu;
    if (crc != loadBigEndian32(chunk->data + chunk->length))
        return refuse(error, "bad CRC in the %s chunk (the file is damaged)", chunk->type);
    *offset += 12 + (size_t)chunk->length;
    return 0;
}

static int channelsOf(int colourType)
{
    return colourType == COLOUR_GREY ? 1 : colourType == COLOUR_GREY_ALPHA ? 2 : colourType == COLOUR_RGB ? 3 : 4;
}

static int readColourFormat(const unsigned char *header, PngContents *png, DecodeError *error)
{
    int depth = header[8], colourType = header[9];

    if (colourType == COLOUR_PALETTE)
        return refuse(error, "palette images are not supported (colour type 3); save it as RGB or RGBA");
    if (colourType != COLOUR_GREY && colourType != COLOUR_RGB && colourType != COLOUR_GREY_ALPHA
        && colourType != COLOUR_RGBA)
        return refuse(error, "invalid colour type %d", colourType);
    if (depth != 8)
        return refuse(error, "bit depth %d is not supported: only 8-bit images are", depth);
    png->colourType = colourType;
    png->channels = channelsOf(colourType);
    return 0;
}

static int readHeader(const Chunk *chunk, PngContents *png, DecodeError *error)
{
    const unsigned char *header = chunk->data;
    uint32_t width, height;

    if (chunk->length != 13)
        return refuse(error, "the IHDR chunk is %lu bytes long, not 13", (unsigned long)chunk->length);
    width = loadBigEndian32(header);
    height = loadBigEndian32(header + 4);
    if (width == 0 || height == 0)
        return refuse(error, "the image is %lu x %lu: zero width or height", (unsigned long)width,
                      (unsigned long)height);
    if (width > MAX_DECODE_SIDE || height > MAX_DECODE_SIDE || (uint64_t)width * height > MAX_DECODE_PIXELS)
        return refuse(error, "the image is %lu x %lu, too large: at most %u x %u and %u Mi pixels are decoded",
                      (unsigned long)width, (unsigned long)height, MAX_DECODE_SIDE, MAX_DECODE_SIDE,
                      MAX_DECODE_PIXELS >> 20);
    if (readColourFormat(header, png, error) != 0)
        return -1;
    if (header[10] != 0)
        return refuse(error, "unknown compression method %d in IHDR", header[10]);
    if (header[11] != 0)
        return refuse(error, "unknown filter method %d in IHDR", header[11]);
    if (header[12] == 1)
        return refuse(error, "interlaced images are not supported; save it without interlacing");
    if (header[12] != 0)
        return refuse(error, "unknown interlace method %d in IHDR", header[12]);
    png->width = width;
    png->height = height;
    return 0;
}

/* Most files hold their stream in one IDAT chunk, which is used where it
   lies; only a stream split over several is copied, to join its pieces. */
static int addStreamPiece(PngContents *png, const Chunk *chunk, DecodeError *error)
{
    if (!png->stream) {
        png->stream = chunk->data;
        png->streamLength = chunk->length;
        return 0;
    }
    if (png->joined.length == 0)
        appendBytes(&png->joined, png->stream, png->streamLength);
    appendBytes(&png->joined, chunk->data, chunk->length);
    if (png->joined.failed)
        return runOutOfMemory(error);
    png->stream = png->joined.bytes;
    png->streamLength = png->joined.length;
    return 0;
}

/* Acts on one chunk, in its place in the order. */
static int takeChunk(const Chunk *chunk, ChunkOrder *order, PngContents *png, DecodeError *error)
{
    int isData = isChunkNamed(chunk, "IDAT");

    if (order->chunksRead++ == 0 && !isChunkNamed(chunk, "IHDR"))
        return refuse(error, "the first chunk is %s, not IHDR: the image header is missing", chunk->type);
    if (order->idatState == IDAT_RUNNING && !isData)
        order->idatState = IDAT_OVER;
    if (isChunkNamed(chunk, "IHDR")) {
        if (order->chunksRead > 1)
            return refuse(error, "the file has a second IHDR chunk");
        return readHeader(chunk, png, error);
    }
    if (isData) {
        if (order->idatState == IDAT_OVER)
            return refuse(error, "the IDAT chunks are not consecutive");
        order->idatState = IDAT_RUNNING;
        return addStreamPiece(png, chunk, error);
    }
    if (isChunkNamed(chunk, "IEND")) {
        order->sawEnd = 1;
        return order->idatState == IDAT_NOT_YET ? refuse(error, "the file has no IDAT chunk: no image data") : 0;
    }
    /* A truecolour image may suggest a palette for screens with few colours; it can be ignored. */
    if (isChunkNamed(chunk, "PLTE"))
        return png->channels >= 3 ? 0 : refuse(error, "a greyscale image has a PLTE chunk");
    if (!isAncillary(chunk))
        return refuse(error, "unknown critical chunk %s", chunk->type);
    return 0; /* tEXt, gAMA, pHYs and the like: nothing in them changes the pixels here */
}

/* Checks the signature and reads every chunk up to IEND; anything after IEND is ignored. */
static int readChunks(const unsigned char *file, size_t size, PngContents *png, DecodeError *error)
{
    uint32_t crcTable[256];
    ChunkOrder order = {0, IDAT_NOT_YET, 0};
    size_t offset = sizeof pngSignature;

    if (size < sizeof pngSignature || memcmp(file, pngSignature, sizeof pngSignature) != 0)
        return refuse(error, "not a PNG file (bad signature)");
    buildCrcTable(crcTable);
    while (!order.sawEnd) {
        Chunk chunk;
        if (offset == size)
            return refuse(error, "the file ends without an IEND chunk (truncated)");
        if (readChunk(file, size, &offset, crcTable, &chunk, error) != 0
            || takeChunk(&chunk, &order, png, error) != 0)
            return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------ */
/* Decoding and reading files                                               */
/* ------------------------------------------------------------------------ */

static void clearSize(int *width, int *height)
{
    if (width)
        *width = 0;
    if (height)
        *height = 0;
}

uint32_t *pngDecode(const unsigned char *data, size_t size, int *width, int *height, char *error, size_t errorSize)
{
    DecodeError why;
    PngContents png;
    unsigned char *scanlines = NULL;
    uint32_t *pixels = NULL;

    why.text = error;
    why.size = error ? errorSize : 0;
    why.number = 0;
    if (why.size > 0)
        error[0] = '\0';
    memset(&png, 0, sizeof png);
    if (!data || !width || !height)
        refuse(&why, "pngDecode was given a NULL pointer for its data, width or height");
    else if (readChunks(data, size, &png, &why) == 0
             && inflateZlib(png.stream, png.streamLength, scanlineBytesOf(&png), &scanlines, &why) == 0
             && undoFilters(scanlines, &png, &why) == 0)
        pixels = convertToAbgr(scanlines, &png, &why);
    free(scanlines);
    free(png.joined.bytes);
    if (!pixels) {
        clearSize(width, height);
        errno = why.number != 0 ? why.number : EINVAL;
        return NULL;
    }
    *width = (int)png.width;
    *height = (int)png.height;
    return pixels;
}

#define READ_PIECE (1u << 16) /* bytes asked of fread at a time: the file's size is not known in advance */

/* Reads the whole file into *contents (a fresh buffer the caller frees). Returns 0 or an errno value. */
static int readWholeFile(const char *path, ByteBuffer *contents)
{
    FILE *file;
    int error = 0;

    errno = 0;
    file = fopen(path, "rb");
    if (!file)
        return errnoOr(EIO);
    for (;;) {
        size_t got;
        if (!reserveBytes(contents, READ_PIECE)) {
            error = ENOMEM;
            break;
        }
        errno = 0;
        got = fread(contents->bytes + contents->length, 1, READ_PIECE, file);
        contents->length += got;
        if (got < READ_PIECE) {
            if (ferror(file))
                error = errnoOr(EIO);
            break;
        }
    }
    fclose(file);
    return error;
}

uint32_t *pngRead(const char *path, int *width, int *height, char *error, size_t errorSize)
{
    ByteBuffer contents = {NULL, 0, 0, 0};
    uint32_t *pixels;
    int failure;

    failure = path ? readWholeFile(path, &contents) : EINVAL;
    if (failure != 0) {
        free(contents.bytes);
        clearSize(width, height);
        if (error && errorSize > 0)
            snprintf(error, errorSize, "cannot read %s: %s", path ? path : "(no path)", strerror(failure));
        errno = failure;
        return NULL;
    }
    pixels = pngDecode(contents.bytes, contents.length, width, height, error, errorSize);
    failure = errno; /* free may not change it, but C does not promise so */
    free(contents.bytes);
    errno = failure;
    return pixels;
}

/*
 * png_decode.c - the PNG decoder described in png_decode.h.
 *
 * The pipeline, one section each below:
 *   PNG chunks, each checked -> the IDAT data joined -> zlib stream inflated
 *   -> row filters undone -> pixels.
 * The formats are those of RFC 1950 (zlib), RFC 1951 (deflate) and the PNG
 * specification (ISO/IEC 15948).
 *
 * Why this is not beside the engine's encoder (skeleton/engine/png.c): only
 * the grader's comparison reads PNGs, so the student's engine holds just the
 * writer. The two share nothing but the formats; the few tables both need
 * (CRC-32, Adler-32, deflate's length and distance bases) are the formats'
 * own constants, written out in each.
 */
#include "compare/png_decode.h"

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

#define MAX_CODE_BITS 15          /* deflate's limit for literal/length and distance codes */
#define LITLEN_SYMBOLS 286        /* 0-255 literals, 256 end of block, 257-285 lengths */
#define DISTANCE_SYMBOLS 30
#define CODE_LENGTH_SYMBOLS 19
#define END_OF_BLOCK 256
#define FIRST_LENGTH_SYMBOL 257

static uint16_t reverseBits(unsigned code, int length)
{
    unsigned reversed = 0;

    while (length-- > 0) {
        reversed = (reversed << 1) | (code & 1);
        code >>= 1;
    }
    return (uint16_t)reversed;
}

#define LENGTH_CODES 29

static const uint16_t lengthBase[LENGTH_CODES] = {
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
    35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char lengthExtraBits[LENGTH_CODES] = {
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2,
    3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t distanceBase[DISTANCE_SYMBOLS] = {
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193,
    257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char distanceExtraBits[DISTANCE_SYMBOLS] = {
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6,
    7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

#define REPEAT_PREVIOUS 16   /* the previous length 3-6 times (2 extra bits) */
#define REPEAT_ZERO_SHORT 17 /* 3-10 zeros (3 extra bits) */
#define REPEAT_ZERO_LONG 18  /* 11-138 zeros (7 extra bits) */

/* The order in which the code-length code's own lengths are sent. */
static const unsigned char codeLengthOrder[CODE_LENGTH_SYMBOLS] = {
    16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

static int runExtraBits(int symbol)
{
    return symbol == REPEAT_PREVIOUS ? 2 : symbol == REPEAT_ZERO_SHORT ? 3 : symbol == REPEAT_ZERO_LONG ? 7 : 0;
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

static int refuseEarlyEnd(DecodeError *error)
{
    return refuse(error, "the compressed image data ends too soon (truncated)");
}

/* ------------------------------------------------------------------------ */
/* Reading bits                                                             */
/* ------------------------------------------------------------------------ */

/* Deflate fills each byte from its least significant bit. Up to 64 bits are held at a time. Past the end of the data the
   reader offers zero bits, so a Huffman code can be looked up without
   checking how much data is left; running out is caught in dropBits, which
   will not consume bits the data never had. */
typedef struct {
    const unsigned char *next, *end;
    uint64_t bits;
    int bitCount;
} BitReader;

static void refillBits(BitReader *reader)
{
    while (reader->bitCount <= 56 && reader->next < reader->end) {
        reader->bits |= (uint64_t)*reader->next++ << reader->bitCount;
        reader->bitCount += 8;
    }
}

/* The next count (at most 16) bits, first bit lowest, without consuming them. */
static unsigned peekBits(BitReader *reader, int count)
{
    if (reader->bitCount < count)
        refillBits(reader);
    return (unsigned)(reader->bits & ((1u << count) - 1));
}

/* Returns 0, or -1 if fewer than count bits are left. */
static int dropBits(BitReader *reader, int count)
{
    if (count > reader->bitCount)
        return -1;
    reader->bits >>= count;
    reader->bitCount -= count;
    return 0;
}

/* Reads count (at most 16) bits into *value, first bit lowest. Returns 0, or -1 if the data runs out. */
static int readBits(BitReader *reader, int count, unsigned *value)
{
    *value = peekBits(reader, count);
    return dropBits(reader, count);
}

/* Skips to the next byte boundary and hands back the whole bytes still held
   (they are the last ones taken from the data), so that what follows can be
   read straight from reader->next. */
static void alignReaderToByte(BitReader *reader)
{
    reader->next -= reader->bitCount / 8;
    reader->bits = 0;
    reader->bitCount = 0;
}

/* ------------------------------------------------------------------------ */
/* Huffman decoding tables                                                  */
/* ------------------------------------------------------------------------ */

/* A code of up to FAST_BITS bits is found with one look-up of the next
   FAST_BITS bits; a longer one by trying each longer length in turn against
   the canonical code. 2^10 entries cover almost every code in practice and
   are still cheap to rebuild for every block. */
#define FAST_BITS 10
#define FAST_SIZE (1 << FAST_BITS)
#define MAX_DECODE_SYMBOLS 288 /* the fixed literal/length code has 288, two of them never used */

typedef struct {
    uint16_t fast[FAST_SIZE];               /* by the next FAST_BITS bits: symbol << 4 | length, 0 if longer */
    uint16_t count[MAX_CODE_BITS + 1];      /* how many codes have each length */
    uint16_t firstCode[MAX_CODE_BITS + 1];  /* the numerically first code of each length */
    uint16_t firstIndex[MAX_CODE_BITS + 1]; /* where that code's symbol is in symbols */
    uint16_t symbols[MAX_DECODE_SYMBOLS];   /* every coded symbol, in code order */
} HuffmanDecoder;

/* A code that leaves part of the code space unused is accepted only where
   zlib, which wrote most of the world's PNGs, accepts one: a literal/length
   or distance code with a single one-bit code, or a distance code with no
   codes at all (a block without matches). Every other gap means damage. */
enum { CODE_MUST_BE_COMPLETE, CODE_MAY_BE_SPARSE };

#define SYMBOL_INVALID (-1)  /* the next bits are no code's */
#define SYMBOL_PAST_END (-2) /* the data ends inside a code */

static int countCodeLengths(HuffmanDecoder *decoder, const unsigned char *lengths, int symbolCount, int rule,
                            const char *name, DecodeError *error)
{
    int symbol, bits, total = 0;
    long unusedCodes = 1; /* codes of the current length not yet taken, nor begun by a shorter code */

    memset(decoder->count, 0, sizeof decoder->count);
    for (symbol = 0; symbol < symbolCount; symbol++)
        decoder->count[lengths[symbol]]++;
    decoder->count[0] = 0;
    for (bits = 1; bits <= MAX_CODE_BITS; bits++) {
        unusedCodes = 2 * unusedCodes - decoder->count[bits];
        if (unusedCodes < 0)
            return refuse(error, "the %s code is over-subscribed (its lengths do not form a prefix code)", name);
        total += decoder->count[bits];
    }
    if (unusedCodes > 0 && !(rule == CODE_MAY_BE_SPARSE && (total == 0 || (total == 1 && decoder->count[1] == 1))))
        return refuse(error, "the %s code is incomplete", name);
    return 0;
}

/* Every FAST_BITS-bit window that begins with this code (as read: first bit lowest) leads to the symbol. */
static void addFastEntry(HuffmanDecoder *decoder, int symbol, int length, unsigned code)
{
    unsigned window;

    for (window = reverseBits(code, length); window < FAST_SIZE; window += 1u << length)
        decoder->fast[window] = (uint16_t)(symbol << 4 | length);
}

/* Builds the decoder of the canonical code with these lengths (0 for an unused symbol; none over
   MAX_CODE_BITS). Returns 0, or -1 if the lengths are not a code that rule accepts. */
static int buildHuffmanDecoder(HuffmanDecoder *decoder, const unsigned char *lengths, int symbolCount, int rule,
                               const char *name, DecodeError *error)
{
    uint16_t nextIndex[MAX_CODE_BITS + 1];
    unsigned code = 0, index = 0;
    int bits, symbol;

    if (countCodeLengths(decoder, lengths, symbolCount, rule, name, error) != 0)
        return -1;
    for (bits = 1; bits <= MAX_CODE_BITS; bits++) {
        decoder->firstCode[bits] = (uint16_t)code;
        decoder->firstIndex[bits] = nextIndex[bits] = (uint16_t)index;
        code = (code + decoder->count[bits]) << 1;
        index += decoder->count[bits];
    }
    memset(decoder->fast, 0, sizeof decoder->fast);
    for (symbol = 0; symbol < symbolCount; symbol++) {
        int length = lengths[symbol];
        if (length > 0) {
            unsigned position = nextIndex[length]++;
            unsigned symbolCode = decoder->firstCode[length] + (position - decoder->firstIndex[length]);
            decoder->symbols[position] = (uint16_t)symbol;
            if (length <= FAST_BITS)
                addFastEntry(decoder, symbol, length, symbolCode);
        }
    }
    return 0;
}

/* The reason a SYMBOL_PAST_END or SYMBOL_INVALID came back. */
static int refuseBadSymbol(DecodeError *error, int symbol, const char *name)
{
    if (symbol == SYMBOL_PAST_END)
        return refuseEarlyEnd(error);
    return refuse(error, "invalid %s code in the compressed image data", name);
}

/* Returns the next symbol, SYMBOL_INVALID, or SYMBOL_PAST_END. */
static int decodeSymbol(BitReader *reader, const HuffmanDecoder *decoder)
{
    unsigned window = peekBits(reader, MAX_CODE_BITS);
    unsigned entry = decoder->fast[window & (FAST_SIZE - 1)], code;
    int bits;

    if (entry != 0)
        return dropBits(reader, (int)(entry & 15)) == 0 ? (int)(entry >> 4) : SYMBOL_PAST_END;
    /* no code of FAST_BITS or fewer bits starts the window, so try the longer lengths */
    code = reverseBits(window, MAX_CODE_BITS); /* first bit highest, as canonical codes are numbered */
    for (bits = FAST_BITS + 1; bits <= MAX_CODE_BITS; bits++) {
        unsigned offset = (code >> (MAX_CODE_BITS - bits)) - decoder->firstCode[bits]; /* wraps if below */
        if (offset < decoder->count[bits]) {
            int symbol = decoder->symbols[decoder->firstIndex[bits] + offset];
            return dropBits(reader, bits) == 0 ? symbol : SYMBOL_PAST_END;
        }
    }
    /* the zero bits offered past the end may be what matched no code */
    return reader->bitCount < MAX_CODE_BITS ? SYMBOL_PAST_END : SYMBOL_INVALID;
}

/* ------------------------------------------------------------------------ */
/* Inflating the zlib stream                                                */
/* ------------------------------------------------------------------------ */

/* The output grows as it is written, up to the size the image header calls
   for, so a damaged file that claims a huge image costs only as much memory
   as its data really inflates to. */
typedef struct {
    BitReader in;
    unsigned char *out;
    size_t length, capacity, limit;
    DecodeError *error;
    /* A stream can hold any number of fixed-code blocks, some only ten bits
       long; building the fixed codes once keeps each of those cheap. */
    int haveFixedCodes;
    HuffmanDecoder fixedLiterals, fixedDistances;
} Inflater;

/* Makes room for count more bytes. Returns 0, or -1 past the limit or when memory runs out. */
static int makeRoom(Inflater *inflater, size_t count)
{
    size_t capacity = inflater->capacity;
    unsigned char *grown;

    if (count > inflater->limit - inflater->length)
        return refuse(inflater->error, "the compressed data inflates to more than the %zu bytes the image needs",
                      inflater->limit);
    if (count <= capacity - inflater->length)
        return 0;
    while (count > capacity - inflater->length)
        capacity = capacity > inflater->limit / 2 ? inflater->limit : 2 * capacity;
    grown = realloc(inflater->out, capacity);
    if (!grown)
        return runOutOfMemory(inflater->error);
    inflater->out = grown;
    inflater->capacity = capacity;
    return 0;
}

static int putLiteral(Inflater *inflater, int byte)
{
    if (inflater->length == inflater->capacity && makeRoom(inflater, 1) != 0)
        return -1;
    inflater->out[inflater->length++] = (unsigned char)byte;
    return 0;
}

/* Copies length bytes from distance back. The two may overlap: distance 1
   repeats one byte length times, since deflate means each byte to be read
   after the one before it is written. The bytes from `from` on then repeat
   with period distance, so after `done` bytes (a multiple of distance) the
   first done + distance of them can be copied in one memcpy without
   overlapping; the pieces double, and a long run takes a few memcpy calls
   rather than a loop over every byte, which flat rows are full of. A short
   match is copied a byte at a time: that is cheaper than calling memcpy. */
#define SHORT_MATCH 16

static int copyMatch(Inflater *inflater, size_t length, size_t distance)
{
    unsigned char *to;
    const unsigned char *from;
    size_t done = 0;

    if (distance > inflater->length)
        return refuse(inflater->error, "invalid distance %zu at byte %zu: it reaches back before the data starts",
                      distance, inflater->length);
    if (makeRoom(inflater, length) != 0)
        return -1;
    to = inflater->out + inflater->length;
    from = to - distance;
    inflater->length += length;
    if (length <= SHORT_MATCH) {
        for (; done < length; done++)
            to[done] = from[done];
        return 0;
    }
    while (done < length) {
        size_t piece = done + distance < length - done ? done + distance : length - done;
        memcpy(to + done, from, piece);
        done += piece;
    }
    return 0;
}

/* A length symbol has been read: reads the rest of the match and copies it. */
static int inflateMatch(Inflater *inflater, int lengthSymbol, const HuffmanDecoder *distances)
{
    int lengthCode = lengthSymbol - FIRST_LENGTH_SYMBOL, distanceCode;
    unsigned lengthExtra, distanceExtra;

    if (lengthCode >= LENGTH_CODES)
        return refuse(inflater->error, "invalid length symbol %d in the compressed image data", lengthSymbol);
    if (readBits(&inflater->in, lengthExtraBits[lengthCode], &lengthExtra) != 0)
        return refuseEarlyEnd(inflater->error);
    distanceCode = decodeSymbol(&inflater->in, distances);
    if (distanceCode < 0)
        return refuseBadSymbol(inflater->error, distanceCode, "distance");
    if (distanceCode >= DISTANCE_SYMBOLS)
        return refuse(inflater->error, "invalid distance symbol %d in the compressed image data", distanceCode);
    if (readBits(&inflater->in, distanceExtraBits[distanceCode], &distanceExtra) != 0)
        return refuseEarlyEnd(inflater->error);
    return copyMatch(inflater, lengthBase[lengthCode] + lengthExtra, distanceBase[distanceCode] + distanceExtra);
}

/* The symbols of a fixed or dynamic block, up to its end-of-block symbol. */
static int inflateCodedBlock(Inflater *inflater, const HuffmanDecoder *literals, const HuffmanDecoder *distances)
{
    for (;;) {
        int symbol = decodeSymbol(&inflater->in, literals);
        if (symbol < 0)
            return refuseBadSymbol(inflater->error, symbol, "literal/length");
        if (symbol < END_OF_BLOCK) {
            if (putLiteral(inflater, symbol) != 0)
                return -1;
        } else if (symbol == END_OF_BLOCK) {
            return 0;
        } else if (inflateMatch(inflater, symbol, distances) != 0) {
            return -1;
        }
    }
}

static int inflateStoredBlock(Inflater *inflater)
{
    BitReader *in = &inflater->in;
    size_t length, check;

    alignReaderToByte(in);
    if (in->end - in->next < 4)
        return refuseEarlyEnd(inflater->error);
    length = in->next[0] | (size_t)in->next[1] << 8;
    check = in->next[2] | (size_t)in->next[3] << 8;
    if (check != (~length & 0xFFFF))
        return refuse(inflater->error, "a stored block's length check fails (LEN %zu, NLEN %zu)", length, check);
    in->next += 4;
    if (length > (size_t)(in->end - in->next))
        return refuseEarlyEnd(inflater->error);
    if (makeRoom(inflater, length) != 0)
        return -1;
    memcpy(inflater->out + inflater->length, in->next, length);
    inflater->length += length;
    in->next += length;
    return 0;
}

/* The fixed codes of RFC 1951 section 3.2.6. The distance code is given all
   32 of its five-bit codes, which makes it complete; 30 and 31 are refused
   when they are read, as the two unused literal/length codes are. */
static int buildFixedCodes(Inflater *inflater)
{
    unsigned char lengths[MAX_DECODE_SYMBOLS];

    memset(lengths, 8, 144);
    memset(lengths + 144, 9, 256 - 144);
    memset(lengths + 256, 7, 280 - 256);
    memset(lengths + 280, 8, MAX_DECODE_SYMBOLS - 280);
    if (buildHuffmanDecoder(&inflater->fixedLiterals, lengths, MAX_DECODE_SYMBOLS, CODE_MUST_BE_COMPLETE,
                            "fixed literal/length", inflater->error) != 0)
        return -1;
    memset(lengths, 5, 32);
    if (buildHuffmanDecoder(&inflater->fixedDistances, lengths, 32, CODE_MUST_BE_COMPLETE, "fixed distance",
                            inflater->error) != 0)
        return -1;
    inflater->haveFixedCodes = 1;
    return 0;
}

static int inflateFixedBlock(Inflater *inflater)
{
    if (!inflater->haveFixedCodes && buildFixedCodes(inflater) != 0)
        return -1;
    return inflateCodedBlock(inflater, &inflater->fixedLiterals, &inflater->fixedDistances);
}

/* Reads total code lengths, themselves coded with the code-length code, into lengths. */
static int readCodeLengths(Inflater *inflater, const HuffmanDecoder *codeLengthCode, unsigned char *lengths,
                           int total)
{
    int i = 0;

    while (i < total) {
        int symbol = decodeSymbol(&inflater->in, codeLengthCode), value = 0, repeat;
        unsigned extra;

        if (symbol < 0)
            return refuseBadSymbol(inflater->error, symbol, "code length");
        if (symbol < REPEAT_PREVIOUS) {
            lengths[i++] = (unsigned char)symbol;
            continue;
        }
        if (symbol == REPEAT_PREVIOUS) {
            if (i == 0)
                return refuse(inflater->error, "a dynamic block repeats a code length before giving one");
            value = lengths[i - 1];
        }
        if (readBits(&inflater->in, runExtraBits(symbol), &extra) != 0)
            return refuseEarlyEnd(inflater->error);
        repeat = (int)extra + (symbol == REPEAT_ZERO_LONG ? 11 : 3);
        if (repeat > total - i)
            return refuse(inflater->error, "a dynamic block's code lengths run past the %d it declared", total);
        memset(lengths + i, value, (size_t)repeat);
        i += repeat;
    }
    return 0;
}

/* The header of a dynamic block (RFC 1951 section 3.2.7), then its data. */
static int inflateDynamicBlock(Inflater *inflater)
{
    BitReader *in = &inflater->in;
    unsigned litLenCount, distanceCount, codeLengthCount, i;
    unsigned char codeLengthLengths[CODE_LENGTH_SYMBOLS] = {0};
    unsigned char lengths[LITLEN_SYMBOLS + DISTANCE_SYMBOLS];
    HuffmanDecoder codeLengthCode, literals, distances;

    if (readBits(in, 5, &litLenCount) != 0 || readBits(in, 5, &distanceCount) != 0
        || readBits(in, 4, &codeLengthCount) != 0)
        return refuseEarlyEnd(inflater->error);
    litLenCount += FIRST_LENGTH_SYMBOL;
    distanceCount += 1;
    codeLengthCount += 4;
    if (litLenCount > LITLEN_SYMBOLS || distanceCount > DISTANCE_SYMBOLS)
        return refuse(inflater->error, "a dynamic block declares %u literal/length and %u distance codes"
                      " (at most %d and %d)", litLenCount, distanceCount, LITLEN_SYMBOLS, DISTANCE_SYMBOLS);
    for (i = 0; i < codeLengthCount; i++) {
        unsigned length;
        if (readBits(in, 3, &length) != 0)
            return refuseEarlyEnd(inflater->error);
        codeLengthLengths[codeLengthOrder[i]] = (unsigned char)length;
    }
    if (buildHuffmanDecoder(&codeLengthCode, codeLengthLengths, CODE_LENGTH_SYMBOLS, CODE_MUST_BE_COMPLETE,
                            "code length", inflater->error) != 0
        || readCodeLengths(inflater, &codeLengthCode, lengths, (int)(litLenCount + distanceCount)) != 0)
        return -1;
    if (lengths[END_OF_BLOCK] == 0)
        return refuse(inflater->error, "a dynamic block has no end-of-block code");
    if (buildHuffmanDecoder(&literals, lengths, (int)litLenCount, CODE_MAY_BE_SPARSE, "literal/length",
                            inflater->error) != 0
        || buildHuffmanDecoder(&distances, lengths + litLenCount, (int)distanceCount, CODE_MAY_BE_SPARSE, "distance",
                               inflater->error) != 0)
        return -1;
    return inflateCodedBlock(inflater, &literals, &distances);
}

static int inflateBlocks(Inflater *inflater)
{
    unsigned final = 0, type;

    while (!final) {
        int status;
        if (readBits(&inflater->in, 1, &final) != 0 || readBits(&inflater->in, 2, &type) != 0)
            return refuseEarlyEnd(inflater->error);
        if (type == 0)
            status = inflateStoredBlock(inflater);
        else if (type == 1)
            status = inflateFixedBlock(inflater);
        else if (type == 2)
            status = inflateDynamicBlock(inflater);
        else
            return refuse(inflater->error, "a deflate block has the reserved block type 3");
        if (status != 0)
            return -1;
    }
    return 0;
}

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

/* After the last block comes the Adler-32 and then nothing: a byte more
   means the data is not what was written, so it is refused too. */
static int checkZlibTrailer(Inflater *inflater)
{
    BitReader *in = &inflater->in;
    uint32_t stored, computed;

    alignReaderToByte(in);
    if (in->end - in->next < 4)
        return refuse(inflater->error, "the zlib stream ends before its Adler-32 checksum (truncated)");
    if (in->end - in->next > 4)
        return refuse(inflater->error, "%ld unexpected bytes follow the end of the zlib stream",
                      (long)(in->end - in->next - 4));
    stored = loadBigEndian32(in->next);
    computed = adler32(inflater->out, inflater->length);
    if (stored != computed)
        return refuse(inflater->error, "bad Adler-32 checksum: the zlib stream says %08lx, its data gives %08lx",
                      (unsigned long)stored, (unsigned long)computed);
    return 0;
}

/* Where the output buffer starts: a frame's data seldom inflates to more
   than 16 times its size, and the buffer grows if it does. */
static size_t initialCapacity(size_t compressedSize, size_t expected)
{
    size_t guess = compressedSize < (SIZE_MAX - 65536) / 16 ? 16 * compressedSize + 65536 : SIZE_MAX;

    return guess < expected ? guess : expected;
}

/* Inflates the zlib stream into *out, a new buffer of exactly expected bytes, which must be what it holds. */
static int inflateZlib(const unsigned char *data, size_t size, size_t expected, unsigned char **out,
                       DecodeError *error)
{
    Inflater inflater;
    int status;

    if (checkZlibHeader(data, size, error) != 0)
        return -1;
    inflater.in.next = data + 2;
    inflater.in.end = data + size;
    inflater.in.bits = 0;
    inflater.in.bitCount = 0;
    inflater.length = 0;
    inflater.limit = expected;
    inflater.capacity = initialCapacity(size, expected);
    inflater.out = malloc(inflater.capacity);
    inflater.error = error;
    inflater.haveFixedCodes = 0;
    if (!inflater.out)
        return runOutOfMemory(error);
    status = inflateBlocks(&inflater) == 0 && checkZlibTrailer(&inflater) == 0 ? 0 : -1;
    if (status == 0 && inflater.length < expected)
        status = refuse(error, "the image data is too short: %zu bytes, where the image needs %zu", inflater.length,
                        expected);
    if (status != 0) {
        free(inflater.out);
        return -1;
    }
    *out = inflater.out;
    return 0;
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

/*
 * inflate.c - the DEFLATE decoder described in inflate.h (RFC 1951).
 *
 * Huffman codes are decoded with one table look-up for codes of up to
 * FAST_BITS bits and a search by length for the rare longer ones, from a
 * 64-bit bit buffer; back-references are copied with memcpy in doubling
 * pieces. That keeps a 640 x 480 frame's 900 KiB quick to inflate, which the
 * comparison and a class page do for every student.
 *
 * The output is kept in one buffer, which back-references read from. Into a
 * buffer (inflateToBuffer) it grows up to the cap; to a sink (inflateStream)
 * it is WINDOW_SIZE * 2 bytes, and when it fills, what the sink has not had
 * is handed on and only the last WINDOW_SIZE bytes, as far back as a
 * back-reference reaches, are kept; so memory stays small whatever an
 * archive holds.
 *
 * Its memory is the exception core/memory.h names: how much it needs is
 * what an untrusted file says, so running out fails that one stream
 * (INFLATE_NO_MEMORY) rather than the grader.
 */
#include "core/inflate.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------------ */
/* The format's constants (RFC 1951 section 3.2.5)                          */
/* ------------------------------------------------------------------------ */

#define MAX_CODE_BITS 15   /* the longest literal/length or distance code */
#define LITLEN_SYMBOLS 286 /* 0-255 literals, 256 end of block, 257-285 lengths */
#define DISTANCE_SYMBOLS 30
#define CODE_LENGTH_SYMBOLS 19
#define END_OF_BLOCK 256
#define FIRST_LENGTH_SYMBOL 257
#define LENGTH_CODES 29
#define WINDOW_SIZE 32768u /* the farthest a back-reference reaches */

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

static uint16_t reverseBits(unsigned code, int length)
{
    unsigned reversed = 0;

    while (length-- > 0) {
        reversed = (reversed << 1) | (code & 1);
        code >>= 1;
    }
    return (uint16_t)reversed;
}

/* ------------------------------------------------------------------------ */
/* Reading bits                                                             */
/* ------------------------------------------------------------------------ */

/* Deflate fills each byte from its least significant bit. Up to 64 bits are
   held at a time. Past the end of the data the reader offers zero bits, so a
   Huffman code can be looked up without checking how much data is left;
   running out is caught in dropBits, which will not consume bits the data
   never had. */
typedef struct {
    const unsigned char *start, *next, *end;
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

/* The bytes read so far; one partly read counts whole. */
static size_t bytesConsumed(const BitReader *reader)
{
    return (size_t)(reader->next - reader->start) - (size_t)(reader->bitCount / 8);
}

/* ------------------------------------------------------------------------ */
/* The decoder's state, and why it stopped                                  */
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

typedef struct {
    BitReader in;
    unsigned char *out;      /* the output, or (to a sink) its last bytes */
    size_t length, capacity; /* bytes in out, and its size */
    size_t dropped;          /* output handed on and no longer in out (to a sink only) */
    size_t handedOn;         /* of out's bytes, how many the sink has had */
    size_t cap;
    InflateSink sink; /* NULL when all of the output stays in out */
    void *context;
    InflateStatus status;
    InflateResult *result;
    /* A stream can hold any number of fixed-code blocks, some only ten bits
       long; building the fixed codes once keeps each of those cheap. */
    int haveFixedCodes;
    HuffmanDecoder fixedLiterals, fixedDistances;
} Inflater;

#if defined(__GNUC__)
#define PRINTF_LIKE(formatIndex, firstArgument) __attribute__((format(printf, formatIndex, firstArgument)))
#else
#define PRINTF_LIKE(formatIndex, firstArgument)
#endif

/* Records why decoding stops and returns -1, for the caller to return. Only
   the first failure is recorded: what fails after it is a consequence. */
static int PRINTF_LIKE(3, 4) stop(Inflater *inflater, InflateStatus status, const char *format, ...)
{
    va_list arguments;

    if (inflater->status == INFLATE_OK) {
        inflater->status = status;
        va_start(arguments, format);
        vsnprintf(inflater->result->reason, sizeof inflater->result->reason, format, arguments);
        va_end(arguments);
    }
    return -1;
}

static int refuseEarlyEnd(Inflater *inflater)
{
    return stop(inflater, INFLATE_CORRUPT, "the compressed data ends too soon (truncated)");
}

/* ------------------------------------------------------------------------ */
/* Huffman decoding tables                                                  */
/* ------------------------------------------------------------------------ */

/* A code that leaves part of the code space unused is accepted only where
   zlib, which wrote most of the world's deflate data, accepts one: a
   literal/length or distance code with a single one-bit code, or a distance
   code with no codes at all (a block without matches). Every other gap
   means damage. */
enum { CODE_MUST_BE_COMPLETE, CODE_MAY_BE_SPARSE };

#define SYMBOL_INVALID (-1)  /* the next bits are no code's */
#define SYMBOL_PAST_END (-2) /* the data ends inside a code */

static int countCodeLengths(Inflater *inflater, HuffmanDecoder *decoder, const unsigned char *lengths,
                            int symbolCount, int rule, const char *name)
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
            return stop(inflater, INFLATE_CORRUPT,
                        "the %s code is over-subscribed (its lengths do not form a prefix code)", name);
        total += decoder->count[bits];
    }
    if (unusedCodes > 0 && !(rule == CODE_MAY_BE_SPARSE && (total == 0 || (total == 1 && decoder->count[1] == 1))))
        return stop(inflater, INFLATE_CORRUPT, "the %s code is incomplete", name);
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
static int buildHuffmanDecoder(Inflater *inflater, HuffmanDecoder *decoder, const unsigned char *lengths,
                               int symbolCount, int rule, const char *name)
{
    uint16_t nextIndex[MAX_CODE_BITS + 1];
    unsigned code = 0, index = 0;
    int bits, symbol;

    if (countCodeLengths(inflater, decoder, lengths, symbolCount, rule, name) != 0)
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
static int refuseBadSymbol(Inflater *inflater, int symbol, const char *name)
{
    if (symbol == SYMBOL_PAST_END)
        return refuseEarlyEnd(inflater);
    return stop(inflater, INFLATE_CORRUPT, "invalid %s code in the compressed data", name);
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
/* The output                                                               */
/* ------------------------------------------------------------------------ */

static size_t producedOf(const Inflater *inflater)
{
    return inflater->dropped + inflater->length;
}

/* Gives the sink what it has not had and keeps only the last WINDOW_SIZE bytes, at the start of out. */
static int handOn(Inflater *inflater)
{
    size_t keep = inflater->length < WINDOW_SIZE ? inflater->length : WINDOW_SIZE;

    if (inflater->length > inflater->handedOn
        && inflater->sink(inflater->context, inflater->out + inflater->handedOn,
                          inflater->length - inflater->handedOn) != 0)
        return stop(inflater, INFLATE_SINK_STOPPED, "the receiver of the output stopped it");
    memmove(inflater->out, inflater->out + inflater->length - keep, keep);
    inflater->dropped += inflater->length - keep;
    inflater->length = inflater->handedOn = keep;
    return 0;
}

/* Makes room in out for count more bytes (to a sink, at most WINDOW_SIZE of them). Returns 0, or
   -1 past the cap, when the sink stops or when memory runs out. */
static int makeRoom(Inflater *inflater, size_t count)
{
    size_t capacity = inflater->capacity;
    unsigned char *grown;

    if (count > inflater->cap - producedOf(inflater))
        return stop(inflater, INFLATE_TOO_BIG, "the compressed data inflates to more than the %zu bytes allowed",
                    inflater->cap);
    if (count <= capacity - inflater->length)
        return 0;
    if (inflater->sink)
        return handOn(inflater);
    while (count > capacity - inflater->length) {
        capacity = capacity > inflater->cap / 2 ? inflater->cap : capacity < 256 ? 256 : 2 * capacity;
        if (capacity > inflater->cap)
            capacity = inflater->cap;
    }
    grown = realloc(inflater->out, capacity);
    if (!grown)
        return stop(inflater, INFLATE_NO_MEMORY, "out of memory");
    inflater->out = grown;
    inflater->capacity = capacity;
    return 0;
}

static int putLiteral(Inflater *inflater, int byte)
{
    if ((inflater->length == inflater->capacity || producedOf(inflater) == inflater->cap)
        && makeRoom(inflater, 1) != 0)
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

    if (distance > producedOf(inflater))
        return stop(inflater, INFLATE_CORRUPT,
                    "invalid distance %zu at byte %zu: it reaches back before the data starts", distance,
                    producedOf(inflater));
    if (makeRoom(inflater, length) != 0)
        return -1;
    to = inflater->out + inflater->length; /* after makeRoom, which may move the output */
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

/* ------------------------------------------------------------------------ */
/* The blocks (RFC 1951 section 3.2.3)                                      */
/* ------------------------------------------------------------------------ */

/* A length symbol has been read: reads the rest of the match and copies it. */
static int inflateMatch(Inflater *inflater, int lengthSymbol, const HuffmanDecoder *distances)
{
    int lengthCode = lengthSymbol - FIRST_LENGTH_SYMBOL, distanceCode;
    unsigned lengthExtra, distanceExtra;

    if (lengthCode >= LENGTH_CODES)
        return stop(inflater, INFLATE_CORRUPT, "invalid length symbol %d in the compressed data", lengthSymbol);
    if (readBits(&inflater->in, lengthExtraBits[lengthCode], &lengthExtra) != 0)
        return refuseEarlyEnd(inflater);
    distanceCode = decodeSymbol(&inflater->in, distances);
    if (distanceCode < 0)
        return refuseBadSymbol(inflater, distanceCode, "distance");
    if (distanceCode >= DISTANCE_SYMBOLS)
        return stop(inflater, INFLATE_CORRUPT, "invalid distance symbol %d in the compressed data", distanceCode);
    if (readBits(&inflater->in, distanceExtraBits[distanceCode], &distanceExtra) != 0)
        return refuseEarlyEnd(inflater);
    return copyMatch(inflater, lengthBase[lengthCode] + lengthExtra, distanceBase[distanceCode] + distanceExtra);
}

/* The symbols of a fixed or dynamic block, up to its end-of-block symbol. */
static int inflateCodedBlock(Inflater *inflater, const HuffmanDecoder *literals, const HuffmanDecoder *distances)
{
    for (;;) {
        int symbol = decodeSymbol(&inflater->in, literals);
        if (symbol < 0)
            return refuseBadSymbol(inflater, symbol, "literal/length");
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

/* A stored block's bytes are copied WINDOW_SIZE at a time, as much as a sink's buffer takes at once. */
static int inflateStoredBlock(Inflater *inflater)
{
    BitReader *in = &inflater->in;
    size_t length, check;

    alignReaderToByte(in);
    if (in->end - in->next < 4)
        return refuseEarlyEnd(inflater);
    length = in->next[0] | (size_t)in->next[1] << 8;
    check = in->next[2] | (size_t)in->next[3] << 8;
    if (check != (~length & 0xFFFF))
        return stop(inflater, INFLATE_CORRUPT, "a stored block's length check fails (LEN %zu, NLEN %zu)", length,
                    check);
    in->next += 4;
    if (length > (size_t)(in->end - in->next))
        return refuseEarlyEnd(inflater);
    while (length > 0) {
        size_t piece = length < WINDOW_SIZE ? length : WINDOW_SIZE;
        if (makeRoom(inflater, piece) != 0)
            return -1;
        memcpy(inflater->out + inflater->length, in->next, piece);
        inflater->length += piece;
        in->next += piece;
        length -= piece;
    }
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
    if (buildHuffmanDecoder(inflater, &inflater->fixedLiterals, lengths, MAX_DECODE_SYMBOLS, CODE_MUST_BE_COMPLETE,
                            "fixed literal/length") != 0)
        return -1;
    memset(lengths, 5, 32);
    if (buildHuffmanDecoder(inflater, &inflater->fixedDistances, lengths, 32, CODE_MUST_BE_COMPLETE,
                            "fixed distance") != 0)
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
            return refuseBadSymbol(inflater, symbol, "code length");
        if (symbol < REPEAT_PREVIOUS) {
            lengths[i++] = (unsigned char)symbol;
            continue;
        }
        if (symbol == REPEAT_PREVIOUS) {
            if (i == 0)
                return stop(inflater, INFLATE_CORRUPT, "a dynamic block repeats a code length before giving one");
            value = lengths[i - 1];
        }
        if (readBits(&inflater->in, runExtraBits(symbol), &extra) != 0)
            return refuseEarlyEnd(inflater);
        repeat = (int)extra + (symbol == REPEAT_ZERO_LONG ? 11 : 3);
        if (repeat > total - i)
            return stop(inflater, INFLATE_CORRUPT, "a dynamic block's code lengths run past the %d it declared",
                        total);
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
        return refuseEarlyEnd(inflater);
    litLenCount += FIRST_LENGTH_SYMBOL;
    distanceCount += 1;
    codeLengthCount += 4;
    if (litLenCount > LITLEN_SYMBOLS || distanceCount > DISTANCE_SYMBOLS)
        return stop(inflater, INFLATE_CORRUPT,
                    "a dynamic block declares %u literal/length and %u distance codes (at most %d and %d)",
                    litLenCount, distanceCount, LITLEN_SYMBOLS, DISTANCE_SYMBOLS);
    for (i = 0; i < codeLengthCount; i++) {
        unsigned length;
        if (readBits(in, 3, &length) != 0)
            return refuseEarlyEnd(inflater);
        codeLengthLengths[codeLengthOrder[i]] = (unsigned char)length;
    }
    if (buildHuffmanDecoder(inflater, &codeLengthCode, codeLengthLengths, CODE_LENGTH_SYMBOLS,
                            CODE_MUST_BE_COMPLETE, "code length") != 0
        || readCodeLengths(inflater, &codeLengthCode, lengths, (int)(litLenCount + distanceCount)) != 0)
        return -1;
    if (lengths[END_OF_BLOCK] == 0)
        return stop(inflater, INFLATE_CORRUPT, "a dynamic block has no end-of-block code");
    if (buildHuffmanDecoder(inflater, &literals, lengths, (int)litLenCount, CODE_MAY_BE_SPARSE, "literal/length")
            != 0
        || buildHuffmanDecoder(inflater, &distances, lengths + litLenCount, (int)distanceCount, CODE_MAY_BE_SPARSE,
                               "distance") != 0)
        return -1;
    return inflateCodedBlock(inflater, &literals, &distances);
}

static int inflateBlocks(Inflater *inflater)
{
    unsigned final = 0, type;

    while (!final) {
        int status;
        if (readBits(&inflater->in, 1, &final) != 0 || readBits(&inflater->in, 2, &type) != 0)
            return refuseEarlyEnd(inflater);
        if (type == 0)
            status = inflateStoredBlock(inflater);
        else if (type == 1)
            status = inflateFixedBlock(inflater);
        else if (type == 2)
            status = inflateDynamicBlock(inflater);
        else
            return stop(inflater, INFLATE_CORRUPT, "a deflate block has the reserved block type 3");
        if (status != 0)
            return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------ */
/* The two ways in                                                          */
/* ------------------------------------------------------------------------ */

/* Starts an inflater on the input with an output buffer of capacity bytes; returns 0, or -1 when memory runs out. */
static int startInflater(Inflater *inflater, const unsigned char *input, size_t length, size_t cap, size_t capacity,
                         InflateResult *result)
{
    memset(result, 0, sizeof *result);
    memset(inflater, 0, sizeof *inflater); /* INFLATE_OK, no sink, nothing made, no fixed codes yet */
    inflater->in.start = inflater->in.next = input;
    inflater->in.end = input + length;
    inflater->capacity = capacity;
    inflater->cap = cap;
    inflater->result = result;
    inflater->out = malloc(capacity > 0 ? capacity : 1);
    return inflater->out ? 0 : stop(inflater, INFLATE_NO_MEMORY, "out of memory");
}

/* Inflates every block and fills in the result; the output stays in inflater->out. */
static InflateStatus runInflater(Inflater *inflater)
{
    if (inflateBlocks(inflater) == 0 && inflater->sink)
        handOn(inflater);
    inflater->result->consumed = bytesConsumed(&inflater->in);
    inflater->result->produced = producedOf(inflater);
    return inflater->status;
}

InflateStatus inflateStream(const unsigned char *input, size_t length, size_t cap, InflateSink sink, void *context,
                            InflateResult *result)
{
    Inflater inflater;
    InflateStatus status;

    if (startInflater(&inflater, input, length, cap, 2 * WINDOW_SIZE, result) != 0)
        return inflater.status;
    inflater.sink = sink;
    inflater.context = context;
    status = runInflater(&inflater);
    free(inflater.out);
    return status;
}

/* Where the output buffer starts: deflate data seldom inflates to more
   than 16 times its size, and the buffer grows if it does. */
static size_t initialCapacity(size_t compressedSize, size_t cap)
{
    size_t guess = compressedSize < (SIZE_MAX - 65536) / 16 ? 16 * compressedSize + 65536 : SIZE_MAX;

    return guess < cap ? guess : cap;
}

InflateStatus inflateToBuffer(const unsigned char *input, size_t length, size_t cap, unsigned char **output,
                              InflateResult *result)
{
    Inflater inflater;
    InflateStatus status;

    *output = NULL;
    if (startInflater(&inflater, input, length, cap, initialCapacity(length, cap), result) != 0)
        return inflater.status;
    status = runInflater(&inflater);
    if (status == INFLATE_OK)
        *output = inflater.out;
    else
        free(inflater.out);
    return status;
}

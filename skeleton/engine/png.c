/*
 * png.c - the PNG writer described in png.h.
 *
 * The pipeline, one section each below:
 *   pixels -> filtered scanlines -> LZ77 tokens -> Huffman-coded deflate
 *   blocks -> zlib stream -> PNG chunks (signature, IHDR, IDAT..., IEND).
 * The formats are those of RFC 1950 (zlib), RFC 1951 (deflate) and the PNG
 * specification (ISO/IEC 15948).
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* getpid */
#endif

#include "png.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The filtered data is indexed with int32_t positions in the LZ77 tables. */
#define MAX_FILTERED_BYTES 0x7FFFFFFFu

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

static void appendByte(ByteBuffer *buffer, unsigned char value)
{
    if (buffer->length < buffer->capacity)
        buffer->bytes[buffer->length++] = value;
    else
        appendBytes(buffer, &value, 1);
}

static void storeBigEndian32(unsigned char *out, uint32_t value)
{
    out[0] = (unsigned char)(value >> 24);
    out[1] = (unsigned char)(value >> 16);
    out[2] = (unsigned char)(value >> 8);
    out[3] = (unsigned char)value;
}

static void appendBigEndian32(ByteBuffer *buffer, uint32_t value)
{
    unsigned char bytes[4];
    storeBigEndian32(bytes, value);
    appendBytes(buffer, bytes, 4);
}

/* ------------------------------------------------------------------------ */
/* Checksums: CRC-32 for PNG chunks, Adler-32 for the zlib stream           */
/* ------------------------------------------------------------------------ */

/* The table is rebuilt for every image (2048 cheap steps) so the encoder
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
/* Scanline filters                                                         */
/* ------------------------------------------------------------------------ */

enum { FILTER_NONE, FILTER_SUB, FILTER_UP, FILTER_AVERAGE, FILTER_PAETH, FILTER_COUNT };

#define BYTES_PER_PIXEL 3

/* The image data: every row is its filter type byte and then 3 * width bytes. */
static size_t filteredSizeFor(int width, int height) /* 0 when the dimensions are unusable */
{
    size_t rowBytes;

    if (width <= 0 || height <= 0)
        return 0;
    if ((size_t)width > (MAX_FILTERED_BYTES - 1) / BYTES_PER_PIXEL)
        return 0;
    rowBytes = 1 + BYTES_PER_PIXEL * (size_t)width;
    if ((size_t)height > MAX_FILTERED_BYTES / rowBytes)
        return 0;
    return rowBytes * (size_t)height;
}

static void unpackRow(const uint32_t *abgr, int width, unsigned char *rgb)
{
    int x;

    for (x = 0; x < width; x++) {
        uint32_t p = abgr[x];
        *rgb++ = (unsigned char)(p & 0xFF);
        *rgb++ = (unsigned char)((p >> 8) & 0xFF);
        *rgb++ = (unsigned char)((p >> 16) & 0xFF);
    }
}

/* Of left, above and upper left, the one nearest left + above - upperLeft (ties in that order). */
static unsigned char paethPredictor(int left, int above, int upperLeft)
{
    int estimate = left + above - upperLeft;
    int toLeft = abs(estimate - left), toAbove = abs(estimate - above), toUpperLeft = abs(estimate - upperLeft);
    int nearer = toAbove <= toUpperLeft ? above : upperLeft;

    return (unsigned char)(toLeft <= toAbove && toLeft <= toUpperLeft ? left : nearer);
}

/* Filters count bytes of row (prior is the unfiltered row above) into out.
   The BYTES_PER_PIXEL bytes before row[0] and prior[0] must be readable: the
   pixel to the left, or zero padding at the start of a row, which is the
   value the spec gives that missing pixel. So no neighbour needs a bounds check. */
static void applyFilter(int type, const unsigned char *restrict row, const unsigned char *restrict prior,
                        size_t count, unsigned char *restrict out)
{
    const unsigned char *left = row - BYTES_PER_PIXEL, *upperLeft = prior - BYTES_PER_PIXEL;
    size_t i;

    switch (type) {
    case FILTER_NONE:
        memcpy(out, row, count);
        break;
    case FILTER_SUB:
        for (i = 0; i < count; i++)
            out[i] = (unsigned char)(row[i] - left[i]);
        break;
    case FILTER_UP:
        for (i = 0; i < count; i++)
            out[i] = (unsigned char)(row[i] - prior[i]);
        break;
    case FILTER_AVERAGE:
        for (i = 0; i < count; i++)
            out[i] = (unsigned char)(row[i] - ((left[i] + prior[i]) >> 1));
        break;
    default:
        for (i = 0; i < count; i++)
            out[i] = (unsigned char)(row[i] - paethPredictor(left[i], prior[i], upperLeft[i]));
        break;
    }
}

/* Filtered bytes read as signed: small magnitudes mean the prediction was
   close, and rows of small, similar values are what LZ77 and Huffman coding
   shrink best. This is the heuristic the PNG specification recommends. */
static uint64_t sumOfAbsoluteValues(const unsigned char *bytes, size_t count)
{
    uint64_t total = 0;
    size_t i;

    for (i = 0; i < count; i++) {
        unsigned b = bytes[i];
        total += b < 128 ? b : 256 - b;
    }
    return total;
}

/* Scoring goes a piece at a time so that a filter can be given up as soon as
   it is already worse than the best so far; most rows of a frame have a clear
   winner (Up, on vertical stripes), and this skips most of the losers' work. */
#define SCORE_PIECE 256

/* Filters the row into out and returns its score, or something above giveUpAbove once it is clearly worse. */
static uint64_t filterAndScore(int type, const unsigned char *row, const unsigned char *prior, size_t count,
                               unsigned char *out, uint64_t giveUpAbove)
{
    uint64_t score = 0;
    size_t start, piece;

    for (start = 0; start < count && score <= giveUpAbove; start += piece) {
        piece = count - start < SCORE_PIECE ? count - start : SCORE_PIECE;
        applyFilter(type, row + start, prior + start, piece, out + start);
        score += sumOfAbsoluteValues(out + start, piece);
    }
    return score;
}

/* Up is tried first because it wins most rows of a frame (walls are vertical
   stripes, ceiling and floor are flat), which lets the others give up early;
   a score of zero cannot be beaten, so then the rest are not tried at all. */
static const int filterTrialOrder[FILTER_COUNT] = {FILTER_UP, FILTER_SUB, FILTER_PAETH, FILTER_AVERAGE, FILTER_NONE};

/* Tries the five filters on the row; leaves the winner in *best and returns its type. */
static int chooseFilter(const unsigned char *row, const unsigned char *prior, size_t count,
                        unsigned char **best, unsigned char **trial)
{
    uint64_t bestScore = UINT64_MAX;
    int i, bestType = FILTER_NONE;

    for (i = 0; i < FILTER_COUNT && bestScore > 0; i++) {
        int type = filterTrialOrder[i];
        uint64_t score = filterAndScore(type, row, prior, count, *trial, bestScore);
        if (score < bestScore) {
            unsigned char *swap = *best;
            *best = *trial;
            *trial = swap;
            bestScore = score;
            bestType = type;
        }
    }
    return bestType;
}

/* Writes every row, filtered, to out (filteredSizeFor bytes). Returns 0, or -1 if out of memory. */
static int filterScanlines(const uint32_t *abgr, int width, int height, unsigned char *out)
{
    size_t count = BYTES_PER_PIXEL * (size_t)width, padded = BYTES_PER_PIXEL + count;
    unsigned char *work = calloc(2 * padded + 2 * count, 1);
    unsigned char *row, *prior, *best, *trial;
    int y;

    if (!work)
        return -1;
    prior = work + BYTES_PER_PIXEL; /* all zero: the row above the first row */
    row = prior + padded;
    best = work + 2 * padded;
    trial = best + count;
    for (y = 0; y < height; y++) {
        unsigned char *swap;
        unpackRow(abgr + (size_t)y * (size_t)width, width, row);
        *out++ = (unsigned char)chooseFilter(row, prior, count, &best, &trial);
        memcpy(out, best, count);
        out += count;
        swap = prior;
        prior = row;
        row = swap;
    }
    free(work);
    return 0;
}

/* ------------------------------------------------------------------------ */
/* Huffman codes                                                            */
/* ------------------------------------------------------------------------ */

#define MAX_CODE_BITS 15          /* deflate's limit for literal/length and distance codes */
#define MAX_CODE_LENGTH_BITS 7    /* and for the code that codes the code lengths */
#define LITLEN_SYMBOLS 286        /* 0-255 literals, 256 end of block, 257-285 lengths */
#define DISTANCE_SYMBOLS 30
#define CODE_LENGTH_SYMBOLS 19
#define END_OF_BLOCK 256
#define FIRST_LENGTH_SYMBOL 257

typedef struct {
    uint32_t weight;
    int symbol;
} Leaf;

static int compareLeaves(const void *a, const void *b)
{
    const Leaf *x = a, *y = b;

    if (x->weight != y->weight)
        return x->weight < y->weight ? -1 : 1;
    return x->symbol - y->symbol;
}

/*
 * Fills lengths[0..count-1] with the code lengths of an optimal prefix code
 * whose codes are at most maxBits long (0 for unused symbols).
 *
 * Why package-merge rather than a Huffman tree: deflate caps code lengths,
 * and a plain Huffman tree can exceed the cap on skewed counts. Package-merge
 * gives the best code within the cap directly. Picture maxBits lists, one per
 * code length: list 0 holds a coin per symbol (weight = frequency); each later
 * list merges those coins with "packages", the pairs of adjacent items of the
 * list before. Taking the cheapest 2n - 2 items of the last list, and the
 * items inside the packages taken, every coin taken adds a bit to its
 * symbol's length. Within a list the items taken are always its cheapest, so
 * it is enough to remember which positions of each list hold coins.
 *
 * At least two symbols always get a code, both length 1 if need be: a lone
 * code would be zero bits long, and decoders such as zlib reject a code whose
 * lengths do not fill the code space.
 */
static void buildCodeLengths(const uint32_t *frequencies, int count, int maxBits, unsigned char *lengths)
{
    Leaf leaves[LITLEN_SYMBOLS];
    uint32_t weights[2][2 * LITLEN_SYMBOLS];            /* the current list and the one before it */
    unsigned char isCoin[MAX_CODE_BITS][2 * LITLEN_SYMBOLS];
    int listLength[MAX_CODE_BITS];
    int n = 0, level, i, take;

    memset(lengths, 0, (size_t)count);
    for (i = 0; i < count; i++) {
        if (frequencies[i] > 0) {
            leaves[n].weight = frequencies[i];
            leaves[n].symbol = i;
            n++;
        }
    }
    if (n < 2) {
        int only = n == 1 ? leaves[0].symbol : 0;
        lengths[only] = 1;
        lengths[only == 0 ? 1 : 0] = 1;
        return;
    }
    qsort(leaves, (size_t)n, sizeof leaves[0], compareLeaves);

    for (i = 0; i < n; i++) {
        weights[0][i] = leaves[i].weight;
        isCoin[0][i] = 1;
    }
    listLength[0] = n;
    for (level = 1; level < maxBits; level++) {
        const uint32_t *before = weights[(level - 1) & 1];
        uint32_t *list = weights[level & 1];
        int packages = listLength[level - 1] / 2, coin = 0, package = 0, k = 0;

        while (coin < n || package < packages) {
            uint32_t packageWeight = package < packages ? before[2 * package] + before[2 * package + 1] : 0;
            int takeCoin = package == packages || (coin < n && leaves[coin].weight <= packageWeight);
            list[k] = takeCoin ? leaves[coin++].weight : packageWeight;
            isCoin[level][k++] = (unsigned char)takeCoin;
            package += !takeCoin;
        }
        listLength[level] = k;
    }

    take = 2 * n - 2;
    for (level = maxBits - 1; level >= 0; level--) {
        int coinsTaken = 0;
        for (i = 0; i < take; i++)
            coinsTaken += isCoin[level][i];
        for (i = 0; i < coinsTaken; i++)
            lengths[leaves[i].symbol]++;
        take = 2 * (take - coinsTaken);
    }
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

/* The canonical code of RFC 1951 section 3.2.2, stored bit-reversed because
   deflate sends Huffman codes most significant bit first into a stream that
   is otherwise filled from the least significant bit. */
static void assignCanonicalCodes(const unsigned char *lengths, int count, uint16_t *codes)
{
    int lengthCount[MAX_CODE_BITS + 1] = {0};
    unsigned nextCode[MAX_CODE_BITS + 1];
    unsigned code = 0;
    int bits, symbol;

    for (symbol = 0; symbol < count; symbol++)
        if (lengths[symbol] > 0)
            lengthCount[lengths[symbol]]++;
    for (bits = 1; bits <= MAX_CODE_BITS; bits++) {
        code = (code + (unsigned)lengthCount[bits - 1]) << 1;
        nextCode[bits] = code;
    }
    for (symbol = 0; symbol < count; symbol++)
        codes[symbol] = lengths[symbol] ? reverseBits(nextCode[lengths[symbol]]++, lengths[symbol]) : 0;
}

/* ------------------------------------------------------------------------ */
/* Deflate's length and distance alphabets (RFC 1951 section 3.2.5)         */
/* ------------------------------------------------------------------------ */

#define MIN_MATCH 3
#define MAX_MATCH 258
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

/* One LZ77 output item: a literal byte, or a match and the codes of its length and distance. */
typedef struct {
    uint16_t length;   /* the byte itself, for a literal */
    uint16_t distance; /* 0 for a literal */
    unsigned char lengthCode, distanceCode;
} Token;

/* ------------------------------------------------------------------------ */
/* The codes of one dynamic block (RFC 1951 section 3.2.7)                  */
/* ------------------------------------------------------------------------ */

/* One symbol of the code-length alphabet and the value of its extra bits. */
typedef struct {
    unsigned char symbol, extra;
} LengthRun;

typedef struct {
    uint32_t litLenFrequency[LITLEN_SYMBOLS], distanceFrequency[DISTANCE_SYMBOLS];
    unsigned char litLenLengths[LITLEN_SYMBOLS], distanceLengths[DISTANCE_SYMBOLS];
    uint16_t litLenCodes[LITLEN_SYMBOLS], distanceCodes[DISTANCE_SYMBOLS];
    LengthRun runs[LITLEN_SYMBOLS + DISTANCE_SYMBOLS];
    int runCount;
    unsigned char codeLengthLengths[CODE_LENGTH_SYMBOLS];
    uint16_t codeLengthCodes[CODE_LENGTH_SYMBOLS];
    int litLenCount, distanceCount, codeLengthCount; /* HLIT + 257, HDIST + 1, HCLEN + 4 */
} BlockCodes;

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

static void countSymbols(const Token *tokens, size_t count, BlockCodes *codes)
{
    size_t i;

    memset(codes->litLenFrequency, 0, sizeof codes->litLenFrequency);
    memset(codes->distanceFrequency, 0, sizeof codes->distanceFrequency);
    for (i = 0; i < count; i++) {
        if (tokens[i].distance == 0) {
            codes->litLenFrequency[tokens[i].length]++;
        } else {
            codes->litLenFrequency[FIRST_LENGTH_SYMBOL + tokens[i].lengthCode]++;
            codes->distanceFrequency[tokens[i].distanceCode]++;
        }
    }
    codes->litLenFrequency[END_OF_BLOCK] = 1;
}

/* How many lengths must be sent: trailing zeros are dropped, down to a minimum. */
static int lengthsToSend(const unsigned char *lengths, int count, int minimum)
{
    while (count > minimum && lengths[count - 1] == 0)
        count--;
    return count;
}

static void appendRun(BlockCodes *codes, int symbol, int extra)
{
    codes->runs[codes->runCount].symbol = (unsigned char)symbol;
    codes->runs[codes->runCount].extra = (unsigned char)extra;
    codes->runCount++;
}

/* Sends count copies of the code length value, using the repeat codes where they are allowed. */
static void appendRepeatedLength(BlockCodes *codes, int value, int count)
{
    if (value == 0) {
        while (count >= 11) {
            int run = count < 138 ? count : 138;
            appendRun(codes, REPEAT_ZERO_LONG, run - 11);
            count -= run;
        }
        if (count >= 3) {
            appendRun(codes, REPEAT_ZERO_SHORT, count - 3);
            count = 0;
        }
    } else {
        appendRun(codes, value, 0);
        count--;
        while (count >= 3) {
            int run = count < 6 ? count : 6;
            appendRun(codes, REPEAT_PREVIOUS, run - 3);
            count -= run;
        }
    }
    while (count-- > 0)
        appendRun(codes, value, 0);
}

/* The literal/length and distance lengths form one sequence, and runs may cross between them. */
static void encodeCodeLengths(BlockCodes *codes)
{
    unsigned char all[LITLEN_SYMBOLS + DISTANCE_SYMBOLS];
    int total = codes->litLenCount + codes->distanceCount, i = 0;

    memcpy(all, codes->litLenLengths, (size_t)codes->litLenCount);
    memcpy(all + codes->litLenCount, codes->distanceLengths, (size_t)codes->distanceCount);
    codes->runCount = 0;
    while (i < total) {
        int run = 1;
        while (i + run < total && all[i + run] == all[i])
            run++;
        appendRepeatedLength(codes, all[i], run);
        i += run;
    }
}

static void buildCodeLengthCode(BlockCodes *codes)
{
    uint32_t frequency[CODE_LENGTH_SYMBOLS] = {0};
    unsigned char ordered[CODE_LENGTH_SYMBOLS];
    int i;

    for (i = 0; i < codes->runCount; i++)
        frequency[codes->runs[i].symbol]++;
    buildCodeLengths(frequency, CODE_LENGTH_SYMBOLS, MAX_CODE_LENGTH_BITS, codes->codeLengthLengths);
    assignCanonicalCodes(codes->codeLengthLengths, CODE_LENGTH_SYMBOLS, codes->codeLengthCodes);
    for (i = 0; i < CODE_LENGTH_SYMBOLS; i++)
        ordered[i] = codes->codeLengthLengths[codeLengthOrder[i]];
    codes->codeLengthCount = lengthsToSend(ordered, CODE_LENGTH_SYMBOLS, 4);
}

static void buildBlockCodes(const Token *tokens, size_t count, BlockCodes *codes)
{
    countSymbols(tokens, count, codes);
    buildCodeLengths(codes->litLenFrequency, LITLEN_SYMBOLS, MAX_CODE_BITS, codes->litLenLengths);
    buildCodeLengths(codes->distanceFrequency, DISTANCE_SYMBOLS, MAX_CODE_BITS, codes->distanceLengths);
    assignCanonicalCodes(codes->litLenLengths, LITLEN_SYMBOLS, codes->litLenCodes);
    assignCanonicalCodes(codes->distanceLengths, DISTANCE_SYMBOLS, codes->distanceCodes);
    codes->litLenCount = lengthsToSend(codes->litLenLengths, LITLEN_SYMBOLS, FIRST_LENGTH_SYMBOL);
    codes->distanceCount = lengthsToSend(codes->distanceLengths, DISTANCE_SYMBOLS, 1);
    encodeCodeLengths(codes);
    buildCodeLengthCode(codes);
}

/* The exact size of the block coded with these codes, header included. */
static uint64_t dynamicBlockBits(const BlockCodes *codes)
{
    uint64_t bits = 3 + 5 + 5 + 4 + 3 * (uint64_t)codes->codeLengthCount;
    int i;

    for (i = 0; i < codes->runCount; i++)
        bits += codes->codeLengthLengths[codes->runs[i].symbol] + (uint64_t)runExtraBits(codes->runs[i].symbol);
    for (i = 0; i < LITLEN_SYMBOLS; i++) {
        int extra = i >= FIRST_LENGTH_SYMBOL ? lengthExtraBits[i - FIRST_LENGTH_SYMBOL] : 0;
        bits += (uint64_t)codes->litLenFrequency[i] * (uint64_t)(codes->litLenLengths[i] + extra);
    }
    for (i = 0; i < DISTANCE_SYMBOLS; i++)
        bits += (uint64_t)codes->distanceFrequency[i] * (uint64_t)(codes->distanceLengths[i] + distanceExtraBits[i]);
    return bits;
}

#define STORED_MAX 65535 /* a stored block holds at most this many bytes */

/* Each stored block costs a 3-bit header, padding to a byte (at most 7 bits here), and LEN and NLEN. */
static uint64_t storedBlockBits(size_t length)
{
    uint64_t blocks = length == 0 ? 1 : (length + STORED_MAX - 1) / STORED_MAX;
    return blocks * (3 + 7 + 32) + 8 * (uint64_t)length;
}

/* ------------------------------------------------------------------------ */
/* Writing bits and blocks                                                  */
/* ------------------------------------------------------------------------ */

/* Deflate fills each byte from its least significant bit. */
typedef struct {
    ByteBuffer bytes;
    uint32_t pending;
    int pendingBits;
} BitWriter;

static void putBits(BitWriter *writer, unsigned value, int count)
{
    writer->pending |= (uint32_t)value << writer->pendingBits;
    writer->pendingBits += count;
    while (writer->pendingBits >= 8) {
        appendByte(&writer->bytes, (unsigned char)writer->pending);
        writer->pending >>= 8;
        writer->pendingBits -= 8;
    }
}

static void alignToByte(BitWriter *writer)
{
    if (writer->pendingBits > 0)
        putBits(writer, 0, 8 - writer->pendingBits);
}

static void putBlockHeader(BitWriter *writer, int final, int type)
{
    putBits(writer, (unsigned)(final ? 1 : 0) | (unsigned)type << 1, 3);
}

static void writeStoredBlocks(BitWriter *writer, const unsigned char *data, size_t length, int final)
{
    do {
        size_t count = length < STORED_MAX ? length : STORED_MAX;
        unsigned char lengths[4];

        putBlockHeader(writer, final && count == length, 0);
        alignToByte(writer);
        lengths[0] = (unsigned char)(count & 0xFF);
        lengths[1] = (unsigned char)(count >> 8);
        lengths[2] = (unsigned char)(~count & 0xFF);
        lengths[3] = (unsigned char)((~count >> 8) & 0xFF);
        appendBytes(&writer->bytes, lengths, 4);
        appendBytes(&writer->bytes, data, count);
        data += count;
        length -= count;
    } while (length > 0);
}

static void putSymbol(BitWriter *writer, const uint16_t *codes, const unsigned char *lengths, int symbol)
{
    putBits(writer, codes[symbol], lengths[symbol]);
}

static void writeCodeLengths(BitWriter *writer, const BlockCodes *codes)
{
    int i;

    putBits(writer, (unsigned)(codes->litLenCount - FIRST_LENGTH_SYMBOL), 5);
    putBits(writer, (unsigned)(codes->distanceCount - 1), 5);
    putBits(writer, (unsigned)(codes->codeLengthCount - 4), 4);
    for (i = 0; i < codes->codeLengthCount; i++)
        putBits(writer, codes->codeLengthLengths[codeLengthOrder[i]], 3);
    for (i = 0; i < codes->runCount; i++) {
        int symbol = codes->runs[i].symbol;
        putSymbol(writer, codes->codeLengthCodes, codes->codeLengthLengths, symbol);
        putBits(writer, codes->runs[i].extra, runExtraBits(symbol));
    }
}

static void writeTokens(BitWriter *writer, const BlockCodes *codes, const Token *tokens, size_t count)
{
    size_t i;

    for (i = 0; i < count; i++) {
        int length = tokens[i].length, distance = tokens[i].distance;
        if (distance == 0) {
            putSymbol(writer, codes->litLenCodes, codes->litLenLengths, length);
        } else {
            int lengthCode = tokens[i].lengthCode, distanceCode = tokens[i].distanceCode;
            putSymbol(writer, codes->litLenCodes, codes->litLenLengths, FIRST_LENGTH_SYMBOL + lengthCode);
            putBits(writer, (unsigned)(length - lengthBase[lengthCode]), lengthExtraBits[lengthCode]);
            putSymbol(writer, codes->distanceCodes, codes->distanceLengths, distanceCode);
            putBits(writer, (unsigned)(distance - distanceBase[distanceCode]), distanceExtraBits[distanceCode]);
        }
    }
    putSymbol(writer, codes->litLenCodes, codes->litLenLengths, END_OF_BLOCK);
}

/* ------------------------------------------------------------------------ */
/* LZ77 with hash chains                                                    */
/* ------------------------------------------------------------------------ */

#define WINDOW_SIZE 32768   /* deflate's farthest match distance */
#define HASH_BITS 15        /* as many chain heads as window positions */
#define HASH_SIZE (1 << HASH_BITS)
/* Following every earlier position with the same hash could cost the whole
   window per byte; after this many links a longer match is rarely found. */
#define MAX_CHAIN 64
/* A match this long is kept without checking whether the next byte starts a better one. */
#define LAZY_LIMIT 8
/* Tokens per block: enough to amortise a block's header, few enough that the
   codes follow changes in the image. */
#define BLOCK_TOKENS 8192

typedef struct {
    const unsigned char *data;
    size_t size;
    size_t blockStart; /* where the data in the pending tokens begins */
    size_t covered;    /* where it ends */
    size_t tokenCount;
    BitWriter out;
    int32_t head[HASH_SIZE];       /* the latest position with each hash, or -1 */
    int32_t previous[WINDOW_SIZE]; /* by position mod window: the earlier position with its hash */
    Token tokens[BLOCK_TOKENS];
    /* Every match needs both codes, so they are looked up rather than searched for. */
    unsigned char lengthCode[MAX_MATCH + 1];
    unsigned char distanceCode[WINDOW_SIZE];
} Deflater;

/* Fills table[value] with the code whose range [base[code], base[code + 1]) holds value, up to end. */
static void buildCodeTable(const uint16_t *base, int count, int end, unsigned char *table)
{
    int code, value;

    for (code = 0; code < count; code++) {
        int next = code + 1 < count ? base[code + 1] : end;
        for (value = base[code]; value < next && value < end; value++)
            table[value] = (unsigned char)code;
    }
}

typedef struct {
    int length, distance;
} Match;

static uint32_t hashAt(const unsigned char *p)
{
    uint32_t three = (uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2];
    return (three * 2654435761u) >> (32 - HASH_BITS); /* Knuth's multiplicative hash */
}

static void insertPosition(Deflater *deflater, size_t position)
{
    uint32_t hash;

    if (position + MIN_MATCH > deflater->size)
        return;
    hash = hashAt(deflater->data + position);
    deflater->previous[position & (WINDOW_SIZE - 1)] = deflater->head[hash];
    deflater->head[hash] = (int32_t)position;
}

/* How many bytes from a and b agree, up to limit. Eight bytes are compared
   at a time (memcpy is how C reads a word from any address) since long runs
   of equal bytes are common in frames. */
static int matchLength(const unsigned char *a, const unsigned char *b, int limit)
{
    int length = 0;

    while (length + 8 <= limit) {
        uint64_t x, y;
        memcpy(&x, a + length, 8);
        memcpy(&y, b + length, 8);
        if (x != y)
            break;
        length += 8;
    }
    while (length < limit && a[length] == b[length])
        length++;
    return length;
}

/* The longest earlier copy of the bytes at position within the window, found
   by following at most MAX_CHAIN links of its hash chain; length 0 if none
   reaches MIN_MATCH. Positions before this one must already be inserted. */
static Match findLongestMatch(const Deflater *deflater, size_t position)
{
    Match best = {0, 0};
    const unsigned char *here = deflater->data + position;
    size_t remaining = deflater->size - position;
    int limit = remaining < MAX_MATCH ? (int)remaining : MAX_MATCH;
    int bestLength = MIN_MATCH - 1, chain = MAX_CHAIN;
    int32_t candidate;

    if (limit < MIN_MATCH)
        return best;
    candidate = deflater->head[hashAt(here)];
    while (candidate >= 0 && position - (size_t)candidate < WINDOW_SIZE && chain-- > 0) {
        const unsigned char *there = deflater->data + candidate;
        /* the byte that would make this match beat the best is the likeliest to differ */
        if (there[bestLength] == here[bestLength]) {
            int length = matchLength(there, here, limit);
            if (length > bestLength) {
                bestLength = best.length = length;
                best.distance = (int)(position - (size_t)candidate);
                if (length == limit)
                    break;
            }
        }
        candidate = deflater->previous[candidate & (WINDOW_SIZE - 1)];
    }
    return best;
}

/* Codes the pending tokens as one block: dynamic Huffman, or stored if that would not shrink them. */
static void flushBlock(Deflater *deflater, int final)
{
    BlockCodes codes;
    size_t length = deflater->covered - deflater->blockStart;

    buildBlockCodes(deflater->tokens, deflater->tokenCount, &codes);
    if (storedBlockBits(length) <= dynamicBlockBits(&codes)) {
        writeStoredBlocks(&deflater->out, deflater->data + deflater->blockStart, length, final);
    } else {
        putBlockHeader(&deflater->out, final, 2);
        writeCodeLengths(&deflater->out, &codes);
        writeTokens(&deflater->out, &codes, deflater->tokens, deflater->tokenCount);
    }
    deflater->blockStart = deflater->covered;
    deflater->tokenCount = 0;
}

/* length is the literal byte when distance is 0. */
static void addToken(Deflater *deflater, int length, int distance)
{
    Token *token;

    if (deflater->tokenCount == BLOCK_TOKENS)
        flushBlock(deflater, 0);
    token = &deflater->tokens[deflater->tokenCount++];
    token->length = (uint16_t)length;
    token->distance = (uint16_t)distance;
    token->lengthCode = distance ? deflater->lengthCode[length] : 0;
    token->distanceCode = distance ? deflater->distanceCode[distance] : 0;
    deflater->covered += distance ? (size_t)length : 1;
}

static void addLiteral(Deflater *deflater, size_t position)
{
    addToken(deflater, deflater->data[position], 0);
}

/* Greedy parsing with a lazy step: before taking a match, look one byte on;
   if a longer match starts there, this byte goes out as a literal instead. */
static void compressAll(Deflater *deflater)
{
    size_t position = 0;

    while (position < deflater->size) {
        Match match = findLongestMatch(deflater, position);
        size_t end;

        insertPosition(deflater, position);
        if (match.length == 0) {
            addLiteral(deflater, position++);
            continue;
        }
        while (match.length < LAZY_LIMIT) {
            Match next = findLongestMatch(deflater, position + 1);
            if (next.length <= match.length)
                break;
            addLiteral(deflater, position++);
            insertPosition(deflater, position);
            match = next;
        }
        addToken(deflater, match.length, match.distance);
        for (end = position + (size_t)match.length, position++; position < end; position++)
            insertPosition(deflater, position);
    }
    flushBlock(deflater, 1);
}

/* ------------------------------------------------------------------------ */
/* The zlib stream and the PNG file                                         */
/* ------------------------------------------------------------------------ */

static void appendZlibHeader(ByteBuffer *out)
{
    unsigned method = 0x78;      /* deflate with a 32 KiB window */
    unsigned flags = 2 << 6;     /* "default" compression level, no dictionary */
    flags += 31 - (method << 8 | flags) % 31; /* the two bytes must be a multiple of 31 */
    appendByte(out, (unsigned char)method);
    appendByte(out, (unsigned char)flags);
}

static Deflater *newDeflater(const unsigned char *data, size_t size)
{
    Deflater *deflater = malloc(sizeof *deflater);
    int i;

    if (!deflater)
        return NULL;
    deflater->data = data;
    deflater->size = size;
    deflater->blockStart = deflater->covered = deflater->tokenCount = 0;
    memset(&deflater->out, 0, sizeof deflater->out);
    for (i = 0; i < HASH_SIZE; i++)
        deflater->head[i] = -1;
    buildCodeTable(lengthBase, LENGTH_CODES, MAX_MATCH + 1, deflater->lengthCode);
    buildCodeTable(distanceBase, DISTANCE_SYMBOLS, WINDOW_SIZE, deflater->distanceCode);
    return deflater;
}

/* Compresses data into *zlib (a fresh buffer the caller frees). Returns 0, or -1 if out of memory. */
static int deflateToZlib(const unsigned char *data, size_t size, ByteBuffer *zlib)
{
    Deflater *deflater = newDeflater(data, size);
    int ok = deflater && reserveBytes(&deflater->out.bytes, size / 8 + 64);

    if (ok) {
        appendZlibHeader(&deflater->out.bytes);
        compressAll(deflater);
        alignToByte(&deflater->out);
        appendBigEndian32(&deflater->out.bytes, adler32(data, size));
        ok = !deflater->out.bytes.failed;
        *zlib = deflater->out.bytes;
        if (!ok)
            free(zlib->bytes);
    }
    free(deflater);
    return ok ? 0 : -1;
}

/* The stream is split into chunks of at most this many bytes: PNG caps a
   chunk at 2^31 - 1, and streaming readers take smaller pieces better; the
   cost is 12 bytes per chunk. */
#define IDAT_MAX (1u << 16)

static void appendChunk(ByteBuffer *png, const uint32_t crcTable[256], const char *type,
                        const unsigned char *data, size_t length)
{
    uint32_t crc = 0xFFFFFFFFu;

    crc = updateCrc(crcTable, crc, (const unsigned char *)type, 4);
    crc = updateCrc(crcTable, crc, data, length);
    appendBigEndian32(png, (uint32_t)length);
    appendBytes(png, type, 4);
    appendBytes(png, data, length);
    appendBigEndian32(png, crc ^ 0xFFFFFFFFu);
}

/* Every PNG file starts with these bytes. */
static const unsigned char pngSignature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};

static unsigned char *assemblePng(int width, int height, const ByteBuffer *zlib, size_t *size)
{
    unsigned char header[13];
    uint32_t crcTable[256];
    ByteBuffer png = {NULL, 0, 0, 0};
    size_t offset, chunkCount = zlib->length / IDAT_MAX + 1;

    buildCrcTable(crcTable);
    storeBigEndian32(header, (uint32_t)width);
    storeBigEndian32(header + 4, (uint32_t)height);
    header[8] = 8;  /* bits per sample */
    header[9] = 2;  /* colour type: RGB */
    header[10] = 0; /* compression: deflate */
    header[11] = 0; /* filtering: adaptive, five types */
    header[12] = 0; /* no interlacing */

    reserveBytes(&png, sizeof pngSignature + 25 + zlib->length + 12 * chunkCount + 12);
    appendBytes(&png, pngSignature, sizeof pngSignature);
    appendChunk(&png, crcTable, "IHDR", header, sizeof header);
    for (offset = 0; offset < zlib->length; offset += IDAT_MAX) {
        size_t left = zlib->length - offset;
        appendChunk(&png, crcTable, "IDAT", zlib->bytes + offset, left < IDAT_MAX ? left : IDAT_MAX);
    }
    appendChunk(&png, crcTable, "IEND", NULL, 0);
    if (png.failed) {
        free(png.bytes);
        return NULL;
    }
    *size = png.length;
    return png.bytes;
}

unsigned char *pngEncode(const uint32_t *abgr, int width, int height, size_t *size)
{
    size_t filteredSize = filteredSizeFor(width, height);
    unsigned char *filtered, *png = NULL;
    ByteBuffer zlib;

    if (filteredSize == 0 || !abgr || !size) {
        errno = EINVAL;
        return NULL;
    }
    filtered = malloc(filteredSize);
    if (filtered && filterScanlines(abgr, width, height, filtered) == 0
        && deflateToZlib(filtered, filteredSize, &zlib) == 0) {
        png = assemblePng(width, height, &zlib, size);
        free(zlib.bytes);
    }
    free(filtered);
    if (!png)
        errno = ENOMEM;
    return png;
}

/* ------------------------------------------------------------------------ */
/* Writing the file                                                         */
/* ------------------------------------------------------------------------ */

/* The errno a failed call left, or EIO if it left none. */
static int errnoOr(int fallback)
{
    return errno != 0 ? errno : fallback;
}

/* Writes the bytes to a new file at path and closes it. Returns 0 or an errno value. */
static int writeWholeFile(const char *path, const unsigned char *bytes, size_t size)
{
    FILE *file;
    int error = 0;

    errno = 0;
    file = fopen(path, "wb");
    if (!file)
        return errnoOr(EIO);
    if (fwrite(bytes, 1, size, file) != size)
        error = errnoOr(EIO);
    errno = 0;
    if (fflush(file) != 0 && error == 0)
        error = errnoOr(EIO);
    errno = 0;
    if (fclose(file) != 0 && error == 0)
        error = errnoOr(EIO);
    return error;
}

/* path + ".tmp-<pid>": in the same directory, so rename() can replace path in one step. */
static char *temporaryPathFor(const char *path)
{
    size_t capacity = strlen(path) + sizeof ".tmp-" + 3 * sizeof(long);
    char *temporary = malloc(capacity);

    if (temporary)
        snprintf(temporary, capacity, "%s.tmp-%ld", path, (long)getpid());
    return temporary;
}

int pngWrite(const char *path, const uint32_t *abgr, int width, int height)
{
    size_t size;
    unsigned char *png;
    char *temporary;
    int error;

    if (!path) {
        errno = EINVAL;
        return -1;
    }
    png = pngEncode(abgr, width, height, &size);
    if (!png)
        return -1; /* errno is EINVAL or ENOMEM */
    /* The rename trick suits a regular file (or none yet). A symbolic link, a
       pipe or a device is written through instead: renaming over it would
       replace the link or the node itself. */
    struct stat status;
    if (lstat(path, &status) == 0 && !S_ISREG(status.st_mode)) {
        error = writeWholeFile(path, png, size);
        free(png);
        if (error != 0) {
            errno = error;
            return -1;
        }
        return 0;
    }
    temporary = temporaryPathFor(path);
    error = temporary ? writeWholeFile(temporary, png, size) : ENOMEM;
    if (error == 0) {
        errno = 0;
        if (rename(temporary, path) != 0)
            error = errnoOr(EIO);
    }
    if (error != 0 && temporary)
        remove(temporary);
    free(temporary);
    free(png);
    if (error != 0) {
        errno = error;
        return -1;
    }
    return 0;
}

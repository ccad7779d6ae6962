/*
 * png.c - the PNG writer described in png.h.
 *
 * The pipeline, one section each below:
 *   pixels -> rows, each with the filter that predicts it best -> LZ77 with
 *   hash chains -> Huffman-coded deflate blocks -> zlib stream -> PNG chunks.
 * The formats are those of RFC 1950 (zlib), RFC 1951 (deflate) and the PNG
 * specification (ISO/IEC 15948). Nothing here depends on memory addresses,
 * time or earlier calls, so the same pixels always give the same bytes.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* getpid, lstat */
#endif

#include "png.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- A byte buffer that grows as it is appended to ---------------------- */

/* After a failed allocation, failed is set and later appends are ignored, so callers check once, at the end. */
typedef struct {
    unsigned char *bytes;
    size_t length, capacity;
    int failed;
} Buffer;

static void append(Buffer *buffer, const void *data, size_t count)
{
    size_t capacity = buffer->capacity ? buffer->capacity : 4096;
    unsigned char *grown;

    if (buffer->failed || count == 0)
        return;
    while (capacity - buffer->length < count && capacity <= SIZE_MAX / 2)
        capacity *= 2;
    if (capacity - buffer->length < count) {
        buffer->failed = 1;
        return;
    }
    if (capacity != buffer->capacity) {
        if (!(grown = realloc(buffer->bytes, capacity))) {
            buffer->failed = 1;
            return;
        }
        buffer->bytes = grown;
        buffer->capacity = capacity;
    }
    memcpy(buffer->bytes + buffer->length, data, count);
    buffer->length += count;
}

static void appendBigEndian32(Buffer *buffer, uint32_t value)
{
    unsigned char bytes[4];

    bytes[0] = (unsigned char)(value >> 24);
    bytes[1] = (unsigned char)(value >> 16);
    bytes[2] = (unsigned char)(value >> 8);
    bytes[3] = (unsigned char)value;
    append(buffer, bytes, 4);
}

/* ---- Row filters -------------------------------------------------------- */

#define CHANNELS 3                     /* RGB */
#define MAX_FILTERED_BYTES 0x7FFFFFFFu /* positions in the filtered data are int32_t in the LZ77 tables */

/* The filtered data, a type byte then 3 * width bytes per row; 0 when the dimensions are unusable. */
static size_t filteredSizeFor(int width, int height)
{
    size_t rowBytes;

    if (width <= 0 || height <= 0 || (size_t)width > (MAX_FILTERED_BYTES - 1) / CHANNELS)
        return 0;
    rowBytes = 1 + CHANNELS * (size_t)width;
    return (size_t)height > MAX_FILTERED_BYTES / rowBytes ? 0 : rowBytes * (size_t)height;
}

/* What filter type 0-4 predicts a byte to be from the same byte of the pixels left, above and upper left. */
static int predict(int type, int left, int above, int upperLeft)
{
    int estimate = left + above - upperLeft;
    int toLeft = abs(estimate - left), toAbove = abs(estimate - above), toUpperLeft = abs(estimate - upperLeft);

    switch (type) {
    case 0: return 0;                    /* None */
    case 1: return left;                 /* Sub */
    case 2: return above;                /* Up */
    case 3: return (left + above) / 2;   /* Average */
    default:                             /* Paeth: the neighbour nearest the estimate (ties in this order) */
        return toLeft <= toAbove && toLeft <= toUpperLeft ? left : toAbove <= toUpperLeft ? above : upperLeft;
    }
}

/* Filters count bytes of row (prior: the row above, zeros above the first) with filter type 0-4 into out.
   The CHANNELS bytes before row and prior must be zero: the missing pixel left of a row's first.
   Returns the sum of the filtered bytes read as signed: small values mean the prediction was close, and
   rows of small values are what deflate shrinks best, so the PNG specification suggests the filter with
   the smallest sum. Gives up, returning more than giveUpAbove, as soon as the sum is past it. */
static unsigned long filterRow(int type, const unsigned char *row, const unsigned char *prior, size_t count,
                               unsigned char *out, unsigned long giveUpAbove)
{
    const unsigned char *left = row - CHANNELS, *upperLeft = prior - CHANNELS;
    unsigned long sum = 0;
    size_t i;

    for (i = 0; i < count && sum <= giveUpAbove; i++) {
        out[i] = (unsigned char)(row[i] - predict(type, left[i], prior[i], upperLeft[i]));
        sum += out[i] < 128 ? out[i] : 256u - out[i];
    }
    return sum;
}

/* Writes every row into out (filteredSizeFor bytes), each with the filter of the smallest sum. Up is tried
   first, since it wins most rows of a frame (walls are vertical stripes; ceiling and floor are flat), so
   that the others give up early; a sum of 0 cannot be beaten. Ties go to the filter tried first.
   Returns 0, or -1 when memory runs out. */
static int filterRows(const uint32_t *abgr, int width, int height, unsigned char *out)
{
    static const int trialOrder[5] = {2, 1, 4, 3, 0}; /* Up, Sub, Paeth, Average, None */
    size_t count = CHANNELS * (size_t)width, x;
    unsigned char *work = calloc(4 * count + 2 * CHANNELS, 1), *swap;
    unsigned char *prior = work + CHANNELS, *row = prior + count + CHANNELS, *trial = row + count, *best = trial + count;
    int y, i;

    if (!work)
        return -1;
    for (y = 0; y < height; y++, out += 1 + count) {
        unsigned long bestSum = (unsigned long)-1;
        for (x = 0; x < (size_t)width; x++) {
            uint32_t p = abgr[(size_t)y * (size_t)width + x];
            row[3 * x] = (unsigned char)p;
            row[3 * x + 1] = (unsigned char)(p >> 8);
            row[3 * x + 2] = (unsigned char)(p >> 16);
        }
        for (i = 0; i < 5 && bestSum > 0; i++) {
            unsigned long sum = filterRow(trialOrder[i], row, prior, count, trial, bestSum);
            if (sum < bestSum) {
                bestSum = sum;
                out[0] = (unsigned char)trialOrder[i];
                swap = best, best = trial, trial = swap;
            }
        }
        memcpy(out + 1, best, count);
        swap = prior, prior = row, row = swap;
    }
    free(work);
    return 0;
}

/* ---- Huffman codes ------------------------------------------------------ */

#define LITLEN_SYMBOLS 286 /* 0-255 literals, 256 end of block, 257-285 lengths */
#define FIXED_SYMBOLS 288  /* the fixed code has two more, never used, which shape its codes */
#define DISTANCE_SYMBOLS 30
#define CODE_LENGTH_SYMBOLS 19
#define END_OF_BLOCK 256

typedef struct {
    unsigned char length[FIXED_SYMBOLS]; /* 0 for a symbol without a code */
    uint16_t code[FIXED_SYMBOLS];        /* bit-reversed, as deflate sends a code's first bit first */
} Code;

/* Fills lengths with a Huffman code for the frequencies, no code longer than limit: the two lightest trees
   are merged until one is left (ties: the lower index, so equal counts give equal codes); when a code
   comes out too long, the counts are halved, keeping each used symbol used, which flattens the tree.
   At least two symbols get a code, since a decoder may refuse a code of one. */
static void buildLengths(const uint32_t *frequency, int count, int limit, unsigned char *lengths)
{
    uint32_t weight[2 * LITLEN_SYMBOLS];
    int parent[2 * LITLEN_SYMBOLS], used = 0, last = 0, nodes, i, longest;

    memset(lengths, 0, (size_t)count);
    for (i = 0; i < count; i++) {
        weight[i] = frequency[i];
        if (frequency[i] > 0)
            used++, last = i;
    }
    if (used < 2) {
        lengths[last] = lengths[last == 0 ? 1 : 0] = 1;
        return;
    }
    do {
        for (i = 0; i < count; i++)
            parent[i] = weight[i] > 0 ? -1 : -2; /* -1: a tree not merged yet; -2: no tree */
        for (nodes = count;; nodes++) {
            int first = -1, second = -1;
            for (i = 0; i < nodes; i++) {
                if (parent[i] != -1)
                    continue;
                if (first < 0 || weight[i] < weight[first])
                    second = first, first = i;
                else if (second < 0 || weight[i] < weight[second])
                    second = i;
            }
            if (second < 0)
                break;
            weight[nodes] = weight[first] + weight[second];
            parent[nodes] = -1;
            parent[first] = parent[second] = nodes;
        }
        for (i = 0, longest = 0; i < count; i++) {
            int node = i, depth = 0;
            while (parent[node] >= 0)
                node = parent[node], depth++;
            lengths[i] = (unsigned char)depth;
            longest = depth > longest ? depth : longest;
        }
        for (i = 0; i < count; i++)
            weight[i] = weight[i] ? (weight[i] >> 1) | 1 : 0;
    } while (longest > limit);
}

/* Gives the first count symbols the canonical code of their lengths (RFC 1951 section 3.2.2). */
static void assignCodes(Code *code, int count)
{
    unsigned next[16] = {0}, lengthCount[16] = {0}, value = 0;
    int bits, symbol;

    for (symbol = 0; symbol < count; symbol++)
        lengthCount[code->length[symbol]]++;
    lengthCount[0] = 0;
    for (bits = 1; bits < 16; bits++)
        next[bits] = value = (value + lengthCount[bits - 1]) << 1;
    for (symbol = 0; symbol < count; symbol++) {
        unsigned length = code->length[symbol], forward = length ? next[length]++ : 0, reversed = 0;
        while (length-- > 0)
            reversed = reversed << 1 | (forward & 1), forward >>= 1;
        code->code[symbol] = (uint16_t)reversed;
    }
}

/* ---- Deflate ------------------------------------------------------------ */

/* Each length and distance is sent as a code and that many extra bits above the code's base. */
static const uint16_t lengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                        31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const unsigned char lengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t distanceBase[30] = {1,    2,    3,    4,    5,    7,     9,     13,    17,  25,
                                          33,   49,   65,   97,   129,  193,   257,   385,   513, 769,
                                          1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
static const unsigned char distanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6,
                                                6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
/* The order in which a dynamic block sends the code-length code's own lengths. */
static const unsigned char codeLengthOrder[CODE_LENGTH_SYMBOLS] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                                   11, 4,  12, 3, 13, 2, 14, 1, 15};

#define MIN_MATCH 3
#define MAX_MATCH 258
#define WINDOW 32768      /* deflate's farthest distance */
#define HASH_BITS 15
#define MAX_CHAIN 64      /* links followed per search: further back, a longer match is seldom found */
#define LAZY_BELOW 8      /* a shorter match waits a byte, in case a longer one starts there */
#define BLOCK_TOKENS 8192 /* enough to pay for a block's header; few enough for its codes to suit its part */

/* A token is a literal or a match, with all that writing it needs: bits 0-8 hold the literal/length
   symbol, 9-13 the length's extra bits, 14-18 the distance code and 19-31 its extra bits. */
typedef struct {
    const unsigned char *data;
    size_t size;
    Buffer out;
    uint32_t bits; /* bits not yet in out, first bit lowest */
    int bitCount;
    int32_t head[1 << HASH_BITS]; /* hash chains: the latest position with each hash, -1 for none, */
    int32_t previous[WINDOW];     /* and by position modulo WINDOW, the position before it with its hash */
    uint32_t tokens[BLOCK_TOKENS];
    int tokenCount;
} Deflater;

/* Deflate fills each byte from its lowest bit. */
static void putBits(Deflater *deflater, unsigned value, int count)
{
    deflater->bits |= (uint32_t)value << deflater->bitCount;
    for (deflater->bitCount += count; deflater->bitCount >= 8; deflater->bitCount -= 8, deflater->bits >>= 8) {
        unsigned char byte = (unsigned char)deflater->bits;
        append(&deflater->out, &byte, 1);
    }
}

static void putToken(Deflater *deflater, uint32_t token, const Code *litLen, const Code *distances)
{
    unsigned symbol = token & 511, distanceCode = token >> 14 & 31;

    putBits(deflater, litLen->code[symbol], litLen->length[symbol]);
    if (symbol > END_OF_BLOCK) {
        putBits(deflater, token >> 9 & 31, lengthExtra[symbol - 257]);
        putBits(deflater, distances->code[distanceCode], distances->length[distanceCode]);
        putBits(deflater, token >> 19, distanceExtra[distanceCode]);
    }
}

/* The bits the symbols cost with these code lengths. */
static uint64_t costOf(const uint32_t *frequency, const unsigned char *lengths, int count)
{
    uint64_t bits = 0;
    int i;

    for (i = 0; i < count; i++)
        bits += (uint64_t)frequency[i] * lengths[i];
    return bits;
}

/* Writes the pending tokens as one block, with the fixed codes or codes made for the block, whichever is
   smaller (the extra bits cost the same in both). A dynamic block sends its code lengths plainly, without
   the run-length codes: simpler, for a few dozen bytes a block. */
static void writeBlock(Deflater *deflater, int final)
{
    uint32_t litLenCount[FIXED_SYMBOLS] = {0}, distanceCount[DISTANCE_SYMBOLS] = {0};
    uint32_t lengthCount[CODE_LENGTH_SYMBOLS] = {0};
    Code litLen = {{0}, {0}}, distances = {{0}, {0}}, lengthCode = {{0}, {0}};
    Code fixedLitLen = {{0}, {0}}, fixedDistances = {{0}, {0}};
    unsigned char sent[LITLEN_SYMBOLS + DISTANCE_SYMBOLS];
    int i, litLenSent = LITLEN_SYMBOLS, distancesSent = DISTANCE_SYMBOLS, lengthsSent = CODE_LENGTH_SYMBOLS;
    uint64_t dynamicBits, fixedBits;

    for (i = 0; i < deflater->tokenCount; i++) {
        litLenCount[deflater->tokens[i] & 511]++;
        if ((deflater->tokens[i] & 511) > END_OF_BLOCK)
            distanceCount[deflater->tokens[i] >> 14 & 31]++;
    }
    litLenCount[END_OF_BLOCK] = 1;
    buildLengths(litLenCount, LITLEN_SYMBOLS, 15, litLen.length);
    buildLengths(distanceCount, DISTANCE_SYMBOLS, 15, distances.length);
    while (litLen.length[litLenSent - 1] == 0)
        litLenSent--;
    while (distances.length[distancesSent - 1] == 0)
        distancesSent--;
    memcpy(sent, litLen.length, (size_t)litLenSent);
    memcpy(sent + litLenSent, distances.length, (size_t)distancesSent);
    for (i = 0; i < litLenSent + distancesSent; i++)
        lengthCount[sent[i]]++;
    buildLengths(lengthCount, CODE_LENGTH_SYMBOLS, 7, lengthCode.length);
    while (lengthsSent > 4 && lengthCode.length[codeLengthOrder[lengthsSent - 1]] == 0)
        lengthsSent--;

    memset(fixedLitLen.length, 8, 144);
    memset(fixedLitLen.length + 144, 9, 256 - 144);
    memset(fixedLitLen.length + 256, 7, 280 - 256);
    memset(fixedLitLen.length + 280, 8, FIXED_SYMBOLS - 280);
    memset(fixedDistances.length, 5, DISTANCE_SYMBOLS);
    dynamicBits = 5 + 5 + 4 + 3 * (uint64_t)lengthsSent + costOf(lengthCount, lengthCode.length, CODE_LENGTH_SYMBOLS)
                  + costOf(litLenCount, litLen.length, LITLEN_SYMBOLS)
                  + costOf(distanceCount, distances.length, DISTANCE_SYMBOLS);
    fixedBits = costOf(litLenCount, fixedLitLen.length, LITLEN_SYMBOLS)
                + costOf(distanceCount, fixedDistances.length, DISTANCE_SYMBOLS);

    putBits(deflater, (unsigned)final | (dynamicBits < fixedBits ? 2u : 1u) << 1, 3);
    if (dynamicBits < fixedBits) {
        assignCodes(&lengthCode, CODE_LENGTH_SYMBOLS);
        putBits(deflater, (unsigned)(litLenSent - 257), 5);
        putBits(deflater, (unsigned)(distancesSent - 1), 5);
        putBits(deflater, (unsigned)(lengthsSent - 4), 4);
        for (i = 0; i < lengthsSent; i++)
            putBits(deflater, lengthCode.length[codeLengthOrder[i]], 3);
        for (i = 0; i < litLenSent + distancesSent; i++)
            putBits(deflater, lengthCode.code[sent[i]], lengthCode.length[sent[i]]);
    } else {
        litLen = fixedLitLen;
        distances = fixedDistances;
    }
    assignCodes(&litLen, FIXED_SYMBOLS);
    assignCodes(&distances, DISTANCE_SYMBOLS);
    for (i = 0; i < deflater->tokenCount; i++)
        putToken(deflater, deflater->tokens[i], &litLen, &distances);
    putBits(deflater, litLen.code[END_OF_BLOCK], litLen.length[END_OF_BLOCK]);
    deflater->tokenCount = 0;
}

static void addToken(Deflater *deflater, uint32_t token)
{
    if (deflater->tokenCount == BLOCK_TOKENS)
        writeBlock(deflater, 0);
    deflater->tokens[deflater->tokenCount++] = token;
}

/* The code whose range holds value: the last whose base is not above it. */
static unsigned codeOf(const uint16_t *base, unsigned count, unsigned value)
{
    while (base[count - 1] > value)
        count--;
    return count - 1;
}

static void addMatch(Deflater *deflater, unsigned length, unsigned distance)
{
    unsigned lengthCode = codeOf(lengthBase, 29, length), distanceCode = codeOf(distanceBase, 30, distance);

    addToken(deflater, (257 + lengthCode) | (length - lengthBase[lengthCode]) << 9 | distanceCode << 14
                           | (uint32_t)(distance - distanceBase[distanceCode]) << 19);
}

static uint32_t hashAt(const unsigned char *p)
{
    return ((uint32_t)p[0] << 16 | (uint32_t)p[1] << 8 | p[2]) * 2654435761u >> (32 - HASH_BITS);
}

static void insertPosition(Deflater *deflater, size_t position)
{
    uint32_t hash;

    if (position + MIN_MATCH <= deflater->size) {
        hash = hashAt(deflater->data + position);
        deflater->previous[position % WINDOW] = deflater->head[hash];
        deflater->head[hash] = (int32_t)position;
    }
}

/* The length of the longest earlier copy of the bytes at position, within the window, and its distance in
   *distance; 0 if none reaches MIN_MATCH. Positions before this one must be inserted already. */
static unsigned longestMatch(const Deflater *deflater, size_t position, unsigned *distance)
{
    const unsigned char *here = deflater->data + position;
    size_t limit = deflater->size - position < MAX_MATCH ? deflater->size - position : MAX_MATCH;
    size_t best = MIN_MATCH - 1;
    int32_t candidate = limit < MIN_MATCH ? -1 : deflater->head[hashAt(here)];
    int chain = MAX_CHAIN;

    for (; candidate >= 0 && position - (size_t)candidate < WINDOW && chain-- > 0 && best < limit;
         candidate = deflater->previous[(size_t)candidate % WINDOW]) {
        const unsigned char *there = deflater->data + candidate;
        size_t length = 0;
        uint64_t x, y;
        if (there[best] != here[best]) /* the byte that would beat the best so far is the likeliest to differ */
            continue;
        /* eight bytes at a time (memcpy is how C reads a word from any address): frames repeat a lot */
        while (length + 8 <= limit && (memcpy(&x, there + length, 8), memcpy(&y, here + length, 8), x == y))
            length += 8;
        while (length < limit && there[length] == here[length])
            length++;
        if (length > best) {
            best = length;
            *distance = (unsigned)(position - (size_t)candidate);
        }
    }
    return best >= MIN_MATCH ? (unsigned)best : 0;
}

/* The zlib stream's checksum. 5552 bytes are the most the two sums can take, starting below 65521, before
   they could overflow, so the slow modulo runs once per 5552 bytes. */
static uint32_t adler32(const unsigned char *data, size_t size)
{
    uint32_t a = 1, b = 0;
    size_t run;

    for (; size > 0; size -= run, a %= 65521, b %= 65521)
        for (run = 0; run < size && run < 5552; run++)
            a += *data++, b += a;
    return b << 16 | a;
}

/* Compresses data into a zlib stream in *zlib, a new buffer the caller frees. Returns 0, or -1 when memory
   runs out. The parse is greedy, with lazy matching: a short match gives way to a longer one a byte on. */
static int deflateToZlib(const unsigned char *data, size_t size, Buffer *zlib)
{
    Deflater *deflater = malloc(sizeof *deflater);
    size_t position = 0, i;
    unsigned length, distance = 0, aheadLength = 0, aheadDistance = 0;
    int aheadIsBetter = 0;

    if (!deflater)
        return -1;
    memset(deflater, 0, sizeof *deflater);
    memset(deflater->head, 0xFF, sizeof deflater->head); /* all -1 */
    deflater->data = data;
    deflater->size = size;
    append(&deflater->out, "\x78\x9C", 2); /* deflate, 32 KiB window, default level; a multiple of 31 */
    while (position < size) {
        if (aheadIsBetter)
            length = aheadLength, distance = aheadDistance;
        else
            length = longestMatch(deflater, position, &distance);
        insertPosition(deflater, position);
        aheadIsBetter = length > 0 && length < LAZY_BELOW
                        && (aheadLength = longestMatch(deflater, position + 1, &aheadDistance)) > length;
        if (length == 0 || aheadIsBetter) {
            addToken(deflater, data[position++]);
            continue;
        }
        addMatch(deflater, length, distance);
        for (i = 1; i < length; i++)
            insertPosition(deflater, position + i);
        position += length;
    }
    writeBlock(deflater, 1);
    if (deflater->bitCount > 0)
        putBits(deflater, 0, 8 - deflater->bitCount); /* to the byte boundary */
    appendBigEndian32(&deflater->out, adler32(data, size));
    *zlib = deflater->out;
    free(deflater);
    if (!zlib->failed)
        return 0;
    free(zlib->bytes);
    return -1;
}

/* ---- The PNG file ------------------------------------------------------- */

/* The stream is split into IDAT chunks of at most this many bytes: a chunk may hold 2^31 - 1, and
   streaming readers take smaller pieces better, at 12 bytes a chunk. */
#define IDAT_MAX (1u << 16)

/* Appends a chunk: its length, its type, its data, and the CRC-32 of type and data. */
static void appendChunk(Buffer *png, const uint32_t crcTable[256], const char *type, const unsigned char *data,
                        size_t length)
{
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;

    appendBigEndian32(png, (uint32_t)length);
    append(png, type, 4);
    append(png, data, length);
    for (i = png->length - length - 4; i < png->length && !png->failed; i++)
        crc = crcTable[(crc ^ png->bytes[i]) & 0xFF] ^ (crc >> 8);
    appendBigEndian32(png, crc ^ 0xFFFFFFFFu);
}

unsigned char *pngEncode(const uint32_t *abgr, int width, int height, size_t *size)
{
    size_t filteredSize = filteredSizeFor(width, height), offset;
    unsigned char *filtered, header[13] = {0, 0, 0, 0, 0, 0, 0, 0, 8, 2, 0, 0, 0}; /* 8-bit RGB, no interlace */
    uint32_t crcTable[256], n;
    Buffer zlib, png = {NULL, 0, 0, 0};
    int k;

    if (filteredSize == 0 || !abgr || !size) {
        errno = EINVAL;
        return NULL;
    }
    filtered = malloc(filteredSize);
    if (!filtered || filterRows(abgr, width, height, filtered) != 0
        || deflateToZlib(filtered, filteredSize, &zlib) != 0) {
        free(filtered);
        errno = ENOMEM;
        return NULL;
    }
    free(filtered);
    for (n = 0; n < 256; n++) /* built for each image, so that no state is shared between threads */
        for (crcTable[n] = n, k = 0; k < 8; k++)
            crcTable[n] = crcTable[n] & 1 ? 0xEDB88320u ^ (crcTable[n] >> 1) : crcTable[n] >> 1;
    for (k = 0; k < 4; k++) {
        header[k] = (unsigned char)((uint32_t)width >> (24 - 8 * k));
        header[4 + k] = (unsigned char)((uint32_t)height >> (24 - 8 * k));
    }
    append(&png, "\x89PNG\r\n\x1A\n", 8);
    appendChunk(&png, crcTable, "IHDR", header, sizeof header);
    for (offset = 0; offset < zlib.length; offset += IDAT_MAX)
        appendChunk(&png, crcTable, "IDAT", zlib.bytes + offset,
                    zlib.length - offset < IDAT_MAX ? zlib.length - offset : IDAT_MAX);
    appendChunk(&png, crcTable, "IEND", NULL, 0);
    free(zlib.bytes);
    if (png.failed) {
        free(png.bytes);
        errno = ENOMEM;
        return NULL;
    }
    *size = png.length;
    return png.bytes;
}

/* ---- Writing the file --------------------------------------------------- */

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
    if (!(file = fopen(path, "wb")))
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

int pngWrite(const char *path, const uint32_t *abgr, int width, int height)
{
    size_t size, capacity;
    unsigned char *png;
    char *temporary = NULL;
    struct stat status;
    int error;

    if (!path) {
        errno = EINVAL;
        return -1;
    }
    if (!(png = pngEncode(abgr, width, height, &size)))
        return -1; /* errno is EINVAL or ENOMEM */
    /* The rename trick suits a regular file (or none yet). A symbolic link, a pipe or a device is written
       through instead: renaming over it would replace the link or the node itself. */
    if (lstat(path, &status) == 0 && !S_ISREG(status.st_mode)) {
        error = writeWholeFile(path, png, size);
    } else {
        /* path + ".tmp-<pid>": in the same directory, so that rename() replaces path in one step */
        capacity = strlen(path) + sizeof ".tmp-" + 3 * sizeof(long);
        if ((temporary = malloc(capacity)))
            snprintf(temporary, capacity, "%s.tmp-%ld", path, (long)getpid());
        error = temporary ? writeWholeFile(temporary, png, size) : ENOMEM;
        errno = 0;
        if (error == 0 && rename(temporary, path) != 0)
            error = errnoOr(EIO);
        if (error != 0 && temporary)
            remove(temporary);
    }
    free(temporary);
    free(png);
    if (error == 0)
        return 0;
    errno = error;
    return -1;
}

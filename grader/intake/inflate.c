/*
 * inflate.c - a small DEFLATE decoder: canonical Huffman codes decoded a bit
 * at a time (simple rather than fast: archives of C files are small), with
 * the last 32 KiB of output kept for back-references and the output handed on
 * in pieces, so that memory stays small whatever the archive holds.
 */
#include <string.h>
#include "intake/inflate.h"

#define MAX_BITS 15
#define WINDOW_SIZE 32768u
#define LITERAL_CODES 288
#define DISTANCE_CODES 30

typedef struct {
    const unsigned char *input;
    size_t length, position;
    unsigned long bitBuffer;
    int bitCount;
    unsigned char window[WINDOW_SIZE];
    size_t produced, cap;
    unsigned char piece[16384];
    size_t pieceUsed;
    InflateSink sink;
    void *context;
    InflateStatus status;
} Inflater;

/* A canonical code: how many codes of each length, and the symbols in code order. */
typedef struct {
    short count[MAX_BITS + 1];
    short symbol[LITERAL_CODES];
} Huffman;

/* The next `need` bits, least significant first; -1 (status set) when the input ends. */
static long takeBits(Inflater *s, int need)
{
    unsigned long value = s->bitBuffer;
    while (s->bitCount < need) {
        if (s->position >= s->length) {
            s->status = INFLATE_CORRUPT;
            return -1;
        }
        value |= (unsigned long)s->input[s->position++] << s->bitCount;
        s->bitCount += 8;
    }
    s->bitBuffer = value >> need;
    s->bitCount -= need;
    return (long)(value & ((1ul << need) - 1));
}

static int flushPiece(Inflater *s)
{
    if (s->pieceUsed && s->sink(s->context, s->piece, s->pieceUsed) != 0) {
        s->status = INFLATE_SINK_STOPPED;
        return -1;
    }
    s->pieceUsed = 0;
    return 0;
}

static int emit(Inflater *s, unsigned char byte)
{
    if (s->produced >= s->cap) {
        s->status = INFLATE_TOO_BIG;
        return -1;
    }
    s->window[s->produced % WINDOW_SIZE] = byte;
    s->produced++;
    s->piece[s->pieceUsed++] = byte;
    return s->pieceUsed == sizeof s->piece ? flushPiece(s) : 0;
}

/* Builds a code from the lengths; returns 0 for a complete code, > 0 incomplete, < 0 over-subscribed. */
static int buildCode(Huffman *code, const short *lengths, int count)
{
    memset(code->count, 0, sizeof code->count);
    for (int i = 0; i < count; i++)
        code->count[lengths[i]]++;
    if (code->count[0] == count)
        return 0;
    int left = 1;
    for (int bits = 1; bits <= MAX_BITS; bits++) {
        left <<= 1;
        left -= code->count[bits];
        if (left < 0)
            return left;
    }
    short offsets[MAX_BITS + 1];
    offsets[1] = 0;
    for (int bits = 1; bits < MAX_BITS; bits++)
        offsets[bits + 1] = (short)(offsets[bits] + code->count[bits]);
    for (int i = 0; i < count; i++)
        if (lengths[i])
            code->symbol[offsets[lengths[i]]++] = (short)i;
    return left;
}

/* The next symbol of the code; -1 (status set) for input that fits no code. */
static int decodeSymbol(Inflater *s, const Huffman *code)
{
    int value = 0, first = 0, index = 0;
    for (int bits = 1; bits <= MAX_BITS; bits++) {
        long bit = takeBits(s, 1);
        if (bit < 0)
            return -1;
        value |= (int)bit;
        int count = code->count[bits];
        if (value - count < first)
            return code->symbol[index + (value - first)];
        index += count;
        first = (first + count) << 1;
        value <<= 1;
    }
    s->status = INFLATE_CORRUPT;
    return -1;
}

static int copyStored(Inflater *s)
{
    s->bitBuffer = 0;
    s->bitCount = 0; /* a stored block starts on a byte */
    if (s->length - s->position < 4) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    unsigned size = s->input[s->position] | (unsigned)s->input[s->position + 1] << 8;
    unsigned check = s->input[s->position + 2] | (unsigned)s->input[s->position + 3] << 8;
    s->position += 4;
    if (size != (~check & 0xffffu) || s->length - s->position < size) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    for (unsigned i = 0; i < size; i++)
        if (emit(s, s->input[s->position++]) != 0)
            return -1;
    return 0;
}

/* Decodes one block's symbols with the two codes, up to its end-of-block symbol. */
static int decodeBlock(Inflater *s, const Huffman *literals, const Huffman *distances)
{
    static const short lengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                         31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static const short lengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                          2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    static const short distanceBase[30] = {1,   2,   3,   4,   5,   7,    9,    13,   17,   25,
                                           33,  49,  65,  97,  129, 193,  257,  385,  513,  769,
                                           1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
    static const short distanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                            6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
    for (;;) {
        int symbol = decodeSymbol(s, literals);
        if (symbol < 0)
            return -1;
        if (symbol < 256) {
            if (emit(s, (unsigned char)symbol) != 0)
                return -1;
            continue;
        }
        if (symbol == 256)
            return 0;
        symbol -= 257;
        if (symbol >= 29) {
            s->status = INFLATE_CORRUPT;
            return -1;
        }
        long extra = takeBits(s, lengthExtra[symbol]);
        int distanceSymbol = extra < 0 ? -1 : decodeSymbol(s, distances);
        if (distanceSymbol < 0 || distanceSymbol >= DISTANCE_CODES) {
            s->status = INFLATE_CORRUPT;
            return -1;
        }
        long distanceExtraBits = takeBits(s, distanceExtra[distanceSymbol]);
        if (distanceExtraBits < 0)
            return -1;
        size_t length = (size_t)(lengthBase[symbol] + extra);
        size_t distance = (size_t)(distanceBase[distanceSymbol] + distanceExtraBits);
        if (distance > s->produced) {
            s->status = INFLATE_CORRUPT; /* reaches back before the start */
            return -1;
        }
        for (size_t i = 0; i < length; i++)
            if (emit(s, s->window[(s->produced - distance) % WINDOW_SIZE]) != 0)
                return -1;
    }
}

static int decodeFixed(Inflater *s)
{
    static Huffman literals, distances;
    static int built;
    if (!built) {
        short lengths[LITERAL_CODES];
        int i = 0;
        for (; i < 144; i++)
            lengths[i] = 8;
        for (; i < 256; i++)
            lengths[i] = 9;
        for (; i < 280; i++)
            lengths[i] = 7;
        for (; i < LITERAL_CODES; i++)
            lengths[i] = 8;
        buildCode(&literals, lengths, LITERAL_CODES);
        for (i = 0; i < DISTANCE_CODES; i++)
            lengths[i] = 5;
        buildCode(&distances, lengths, DISTANCE_CODES);
        built = 1;
    }
    return decodeBlock(s, &literals, &distances);
}

/* Reads the code lengths of a dynamic block; returns 0, or -1 with status set. */
static int readDynamicCodes(Inflater *s, Huffman *literals, Huffman *distances)
{
    static const short order[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    long literalCount = takeBits(s, 5), distanceCount = takeBits(s, 5), lengthCount = takeBits(s, 4);
    if (literalCount < 0 || distanceCount < 0 || lengthCount < 0)
        return -1;
    literalCount += 257;
    distanceCount += 1;
    lengthCount += 4;
    if (literalCount > 286 || distanceCount > DISTANCE_CODES) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    short lengths[LITERAL_CODES + DISTANCE_CODES];
    memset(lengths, 0, sizeof lengths);
    for (int i = 0; i < lengthCount; i++) {
        long bits = takeBits(s, 3);
        if (bits < 0)
            return -1;
        lengths[order[i]] = (short)bits;
    }
    Huffman lengthCode;
    if (buildCode(&lengthCode, lengths, 19) != 0) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    int total = (int)(literalCount + distanceCount);
    for (int i = 0; i < total;) {
        int symbol = decodeSymbol(s, &lengthCode);
        if (symbol < 0)
            return -1;
        if (symbol < 16) {
            lengths[i++] = (short)symbol;
            continue;
        }
        short repeated = 0;
        long times;
        if (symbol == 16) {
            if (i == 0) {
                s->status = INFLATE_CORRUPT;
                return -1;
            }
            repeated = lengths[i - 1];
            times = takeBits(s, 2) + 3;
        } else if (symbol == 17) {
            times = takeBits(s, 3) + 3;
        } else {
            times = takeBits(s, 7) + 11;
        }
        if (times < 3 || i + times > total) {
            s->status = INFLATE_CORRUPT;
            return -1;
        }
        while (times--)
            lengths[i++] = repeated;
    }
    if (lengths[256] == 0) {
        s->status = INFLATE_CORRUPT; /* no end-of-block code */
        return -1;
    }
    /* An incomplete code is allowed only when it is a single code of one bit. */
    int built = buildCode(literals, lengths, (int)literalCount);
    if (built < 0 || (built > 0 && literalCount - literals->count[0] != 1)) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    built = buildCode(distances, lengths + literalCount, (int)distanceCount);
    if (built < 0 || (built > 0 && distanceCount - distances->count[0] != 1)) {
        s->status = INFLATE_CORRUPT;
        return -1;
    }
    return 0;
}

InflateStatus inflateStream(const unsigned char *input, size_t length, size_t cap, InflateSink sink, void *context,
                            size_t *consumed, size_t *produced)
{
    static Inflater s; /* large (the window), and only ever one at a time */
    memset(&s, 0, sizeof s);
    s.input = input;
    s.length = length;
    s.cap = cap;
    s.sink = sink;
    s.context = context;
    s.status = INFLATE_OK;
    long last = 0;
    while (!last && s.status == INFLATE_OK) {
        last = takeBits(&s, 1);
        long type = last < 0 ? -1 : takeBits(&s, 2);
        if (type < 0)
            break;
        if (type == 0) {
            copyStored(&s);
        } else if (type == 1) {
            decodeFixed(&s);
        } else if (type == 2) {
            Huffman literals, distances;
            if (readDynamicCodes(&s, &literals, &distances) == 0)
                decodeBlock(&s, &literals, &distances);
        } else {
            s.status = INFLATE_CORRUPT;
        }
    }
    if (s.status == INFLATE_OK)
        flushPiece(&s);
    *consumed = s.position;
    *produced = s.produced;
    return s.status;
}

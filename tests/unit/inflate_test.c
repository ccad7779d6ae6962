/*
 * inflate_test.c - the grader's one inflater (grader/core/inflate.c) on
 * DEFLATE streams written here, bit by bit, from RFC 1951: every block type
 * (stored, fixed, dynamic, with runs in the code lengths, every length and
 * distance code, back-references 32 KiB away across the sink's window), and
 * each kind of damage (reserved block type, stored length check, truncation
 * anywhere, a distance before the start, symbols the codes do not have,
 * over-subscribed and incomplete codes, bad counts and runs, no end-of-block
 * code), the cap (a bomb of 10 MB in 65 KB stops at a 1 MiB cap) and a sink
 * that stops. Then the streams zlib wrote in FIXTUREDIR, if given (NAME.deflate
 * inflates to NAME.raw), and MUTANTS random bit flips and cuts of valid
 * streams, which must be decoded or refused, never read or written out of
 * bounds (the suite runs this under AddressSanitizer and UBSan).
 *
 * Every stream is inflated both ways, to a sink and into a buffer, and the
 * two must agree in status, sizes and bytes.
 *
 * Usage: inflate_test [-n MUTANTS] [FIXTUREDIR]
 * Each check prints "ok ..." or "FAIL ..."; the last line is "N failed" and the exit status is
 * non-zero if any failed. Built by tests/suites/inflate.sh.
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/inflate.h"

static int failures;

static void check(int passed, const char *what)
{
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    failures += !passed;
}

/* Exits on allocation failure: a test that cannot allocate cannot say anything. */
static void *grow(void *block, size_t size)
{
    void *grown = realloc(block, size ? size : 1);
    if (!grown) {
        fprintf(stderr, "inflate_test: out of memory\n");
        exit(2);
    }
    return grown;
}

/* ------------------------------------------------------------------------ */
/* Writing DEFLATE streams (RFC 1951)                                       */
/* ------------------------------------------------------------------------ */

typedef struct {
    unsigned char *bytes;
    size_t length, capacity;
    int bitCount; /* bits used in the last byte, 0 when it is full or there is none */
} BitWriter;

/* Appends count bits of value, first bit lowest, as deflate packs its header fields and extra bits. */
static void putBits(BitWriter *w, unsigned value, int count)
{
    for (int i = 0; i < count; i++) {
        if (w->bitCount == 0) {
            if (w->length == w->capacity) {
                w->capacity = w->capacity ? 2 * w->capacity : 256;
                w->bytes = grow(w->bytes, w->capacity);
            }
            w->bytes[w->length++] = 0;
        }
        w->bytes[w->length - 1] |= (unsigned char)(((value >> i) & 1) << w->bitCount);
        w->bitCount = (w->bitCount + 1) % 8;
    }
}

/* Appends a Huffman code, whose first bit is its highest. */
static void putCode(BitWriter *w, unsigned code, int length)
{
    for (int i = length - 1; i >= 0; i--)
        putBits(w, (code >> i) & 1, 1);
}

static void putByte(BitWriter *w, unsigned byte)
{
    putBits(w, byte, 8);
}

static void alignToByte(BitWriter *w)
{
    w->bitCount = 0;
}

/* A code and the canonical codes its lengths give (RFC 1951 section 3.2.2). */
typedef struct {
    unsigned char lengths[288];
    unsigned codes[288];
} Code;

static void assignCodes(Code *c, int count)
{
    int perLength[16] = {0};
    unsigned next[16], code = 0;
    for (int i = 0; i < count; i++)
        perLength[c->lengths[i]]++;
    perLength[0] = 0;
    for (int bits = 1; bits <= 15; bits++) {
        code = (code + (unsigned)perLength[bits - 1]) << 1;
        next[bits] = code;
    }
    for (int i = 0; i < count; i++)
        c->codes[i] = c->lengths[i] ? next[c->lengths[i]]++ : 0;
}

static void putSymbol(BitWriter *w, const Code *c, int symbol)
{
    putCode(w, c->codes[symbol], c->lengths[symbol]);
}

/* The fixed codes of section 3.2.6. */
static Code fixedLiterals, fixedDistances;

static void makeFixedCodes(void)
{
    for (int i = 0; i < 288; i++)
        fixedLiterals.lengths[i] = i < 144 ? 8 : i < 256 ? 9 : i < 280 ? 7 : 8;
    assignCodes(&fixedLiterals, 288);
    for (int i = 0; i < 32; i++)
        fixedDistances.lengths[i] = 5;
    assignCodes(&fixedDistances, 32);
}

/* The symbol and extra bits of a match length (3-258) or distance (1-32768), from the rules of section 3.2.5:
   past the first codes, each run of codes (4 for lengths, 2 for distances) has one more extra bit. */
static void lengthSymbolOf(int length, int *symbol, unsigned *extra, int *extraBits)
{
    int base = 3;
    *symbol = 285, *extra = 0, *extraBits = 0;
    if (length == 258)
        return;
    for (int i = 0; i < 28; i++) {
        int bits = i < 8 ? 0 : (i - 4) / 4;
        if (length < base + (1 << bits)) {
            *symbol = 257 + i, *extra = (unsigned)(length - base), *extraBits = bits;
            return;
        }
        base += 1 << bits;
    }
}

static void distanceSymbolOf(int distance, int *symbol, unsigned *extra, int *extraBits)
{
    int base = 1;
    for (int i = 0; i < 30; i++) {
        int bits = i < 4 ? 0 : (i - 2) / 2;
        if (distance < base + (1 << bits)) {
            *symbol = i, *extra = (unsigned)(distance - base), *extraBits = bits;
            return;
        }
        base += 1 << bits;
    }
    *symbol = 29, *extra = 8191, *extraBits = 13;
}

static void putMatch(BitWriter *w, const Code *literals, const Code *distances, int length, int distance)
{
    int symbol, bits;
    unsigned extra;
    lengthSymbolOf(length, &symbol, &extra, &bits);
    putSymbol(w, literals, symbol);
    putBits(w, extra, bits);
    distanceSymbolOf(distance, &symbol, &extra, &bits);
    putSymbol(w, distances, symbol);
    putBits(w, extra, bits);
}

static void putBlockHeader(BitWriter *w, int final, int type)
{
    putBits(w, (unsigned)final, 1);
    putBits(w, (unsigned)type, 2);
}

static void putStoredBlock(BitWriter *w, int final, const unsigned char *data, unsigned length)
{
    putBlockHeader(w, final, 0);
    alignToByte(w);
    putBits(w, length, 16);
    putBits(w, ~length & 0xFFFF, 16);
    for (unsigned i = 0; i < length; i++)
        putByte(w, data[i]);
}

/* The code-length code's own code lengths (3 bits each, up to 19) in the order of section 3.2.7. */
static const int codeLengthOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

static void putDynamicHeader(BitWriter *w, int final, int literalCount, int distanceCount, int sent,
                             const Code *codeLengthCode)
{
    putBlockHeader(w, final, 2);
    putBits(w, (unsigned)(literalCount - 257), 5);
    putBits(w, (unsigned)(distanceCount - 1), 5);
    putBits(w, (unsigned)(sent - 4), 4);
    for (int i = 0; i < sent; i++)
        putBits(w, codeLengthCode->lengths[codeLengthOrder[i]], 3);
}

/* Sends count code lengths with the code-length code; with runs, repeats become symbols 16, 17 and 18. */
static void putCodeLengths(BitWriter *w, const Code *codeLengthCode, const unsigned char *lengths, int count,
                           int runs)
{
    for (int i = 0; i < count;) {
        int run = 1;
        while (i + run < count && lengths[i + run] == lengths[i])
            run++;
        if (runs && lengths[i] == 0 && run >= 11) {
            run = run > 138 ? 138 : run;
            putSymbol(w, codeLengthCode, 18);
            putBits(w, (unsigned)(run - 11), 7);
        } else if (runs && lengths[i] == 0 && run >= 3) {
            run = run > 10 ? 10 : run;
            putSymbol(w, codeLengthCode, 17);
            putBits(w, (unsigned)(run - 3), 3);
        } else if (runs && i > 0 && lengths[i - 1] == lengths[i] && run >= 3) {
            run = run > 6 ? 6 : run;
            putSymbol(w, codeLengthCode, 16);
            putBits(w, (unsigned)(run - 3), 2);
        } else {
            run = 1;
            putSymbol(w, codeLengthCode, lengths[i]);
        }
        i += run;
    }
}

/* Two complete code-length codes: every length as 4 bits; or lengths 0-15 as 5 bits and 16, 17, 18 as 2, 3, 3. */
static Code plainLengthCode, runLengthCode;

static void makeCodeLengthCodes(void)
{
    for (int i = 0; i < 19; i++) {
        plainLengthCode.lengths[i] = i < 16 ? 4 : 0;
        runLengthCode.lengths[i] = i < 16 ? 5 : i == 16 ? 2 : 3;
    }
    assignCodes(&plainLengthCode, 19);
    assignCodes(&runLengthCode, 19);
}

/* A dynamic block's header for these literal/length and distance lengths, sent with runs or without. */
static void putDynamicCodes(BitWriter *w, int final, Code *literals, int literalCount, Code *distances,
                            int distanceCount, int runs)
{
    const Code *lengthCode = runs ? &runLengthCode : &plainLengthCode;
    unsigned char all[288 + 32];
    putDynamicHeader(w, final, literalCount, distanceCount, 19, lengthCode);
    memcpy(all, literals->lengths, (size_t)literalCount);
    memcpy(all + literalCount, distances->lengths, (size_t)distanceCount);
    putCodeLengths(w, lengthCode, all, literalCount + distanceCount, runs);
    assignCodes(literals, literalCount);
    assignCodes(distances, distanceCount);
}

/* ------------------------------------------------------------------------ */
/* What a stream should inflate to                                          */
/* ------------------------------------------------------------------------ */

/* An LZ77 step: a literal (length 0) or a match of length bytes from distance back. */
typedef struct {
    int length, value; /* value: the literal, or the distance */
} Step;

typedef struct {
    unsigned char *bytes;
    size_t length, capacity;
} Bytes;

static void addByte(Bytes *b, unsigned char byte)
{
    if (b->length == b->capacity) {
        b->capacity = b->capacity ? 2 * b->capacity : 4096;
        b->bytes = grow(b->bytes, b->capacity);
    }
    b->bytes[b->length++] = byte;
}

static void addBytes(Bytes *b, const unsigned char *bytes, size_t count)
{
    for (size_t i = 0; i < count; i++)
        addByte(b, bytes[i]);
}

/* Applies the steps to expected a byte at a time (the plain meaning of a match), and writes them with the codes. */
static void putSteps(BitWriter *w, const Code *literals, const Code *distances, const Step *steps, int count,
                     Bytes *expected)
{
    for (int i = 0; i < count; i++) {
        if (steps[i].length == 0) {
            putSymbol(w, literals, steps[i].value);
            addByte(expected, (unsigned char)steps[i].value);
            continue;
        }
        putMatch(w, literals, distances, steps[i].length, steps[i].value);
        for (int k = 0; k < steps[i].length; k++)
            addByte(expected, expected->bytes[expected->length - (size_t)steps[i].value]);
    }
    putSymbol(w, literals, 256);
}

static uint32_t randomState = 2463534242u;

static uint32_t nextRandom(void)
{
    randomState ^= randomState << 13;
    randomState ^= randomState >> 17;
    randomState ^= randomState << 5;
    return randomState;
}

/* ------------------------------------------------------------------------ */
/* Inflating both ways                                                      */
/* ------------------------------------------------------------------------ */

typedef struct {
    Bytes got;
    size_t calls, largestPiece, stopAtCall; /* stopAtCall: 0 never, else return -1 on that call */
} Collector;

static int collect(void *context, const unsigned char *bytes, size_t count)
{
    Collector *c = context;
    c->calls++;
    if (count > c->largestPiece)
        c->largestPiece = count;
    if (c->stopAtCall && c->calls == c->stopAtCall)
        return -1;
    addBytes(&c->got, bytes, count);
    return 0;
}

typedef struct {
    InflateStatus status;
    InflateResult result;
    Collector sink;       /* what the sink was given */
    unsigned char *whole; /* inflateToBuffer's output, NULL unless INFLATE_OK */
    InflateStatus bufferStatus;
    InflateResult bufferResult;
    int agree; /* the two ways gave the same status, sizes and (when OK) bytes */
} Outcome;

static void freeOutcome(Outcome *o)
{
    free(o->sink.got.bytes);
    free(o->whole);
}

static Outcome inflateBothWays(const unsigned char *input, size_t length, size_t cap)
{
    Outcome o;
    memset(&o, 0, sizeof o);
    o.status = inflateStream(input, length, cap, collect, &o.sink, &o.result);
    o.bufferStatus = inflateToBuffer(input, length, cap, &o.whole, &o.bufferResult);
    o.agree = o.status == o.bufferStatus && o.result.produced == o.bufferResult.produced
              && (o.bufferStatus == INFLATE_OK) == (o.whole != NULL) && o.result.produced <= cap;
    if (o.status == INFLATE_OK)
        o.agree = o.agree && o.result.consumed == o.bufferResult.consumed && o.sink.got.length == o.result.produced
                  && o.result.reason[0] == '\0' && o.bufferResult.reason[0] == '\0'
                  && (o.result.produced == 0 || memcmp(o.sink.got.bytes, o.whole, o.result.produced) == 0);
    else
        o.agree = o.agree && strcmp(o.result.reason, o.bufferResult.reason) == 0 && o.result.reason[0] != '\0'
                  && o.sink.got.length <= cap;
    return o;
}

/* Checks that the input inflates to expected, both ways, taking exactly its first streamLength bytes. */
static void expectInflatesFrom(const char *what, const unsigned char *input, size_t length, size_t streamLength,
                               const Bytes *expected)
{
    char line[300];
    Outcome o = inflateBothWays(input, length, SIZE_MAX);
    int good = o.status == INFLATE_OK && o.agree && o.result.produced == expected->length
               && o.result.consumed == streamLength
               && (expected->length == 0 || memcmp(o.whole, expected->bytes, expected->length) == 0);
    snprintf(line, sizeof line, "%s: %zu bytes in, %zu out (%s)", what, streamLength, expected->length,
             good ? "both ways" : o.result.reason[0] ? o.result.reason : "wrong bytes or sizes");
    check(good, line);
    freeOutcome(&o);
}

static void expectInflates(const char *what, const BitWriter *w, const Bytes *expected)
{
    expectInflatesFrom(what, w->bytes, w->length, w->length, expected);
}

/* Checks that the stream is refused as corrupt, both ways alike, with a reason that mentions words. */
static void expectCorrupt(const char *what, const BitWriter *w, const char *words)
{
    char line[400];
    Outcome o = inflateBothWays(w->bytes, w->length, SIZE_MAX);
    int good = o.status == INFLATE_CORRUPT && o.agree && strstr(o.result.reason, words) != NULL;
    snprintf(line, sizeof line, "%s: refused, \"%s\"%s", what, o.result.reason,
             good ? "" : o.agree ? " (wanted CORRUPT and the words)" : " (the two ways disagree)");
    check(good, line);
    freeOutcome(&o);
}

static void resetWriter(BitWriter *w)
{
    w->length = 0;
    w->bitCount = 0;
}

static void resetBytes(Bytes *b)
{
    b->length = 0;
}

/* ------------------------------------------------------------------------ */
/* Valid streams                                                            */
/* ------------------------------------------------------------------------ */

/* Literals and matches that use every kind of match: overlapping, every length code's two ends. */
static int sampleSteps(Step *steps, int most)
{
    int count = 0;
    const char *text = "a stream of deflate data, ";
    for (const char *c = text; *c; c++)
        steps[count++] = (Step){0, (unsigned char)*c};
    steps[count++] = (Step){258, 1};   /* a run of one byte */
    steps[count++] = (Step){40, 26};   /* the text again, overlapping itself */
    for (int length = 3; length <= 258 && count < most; length += 1 + length / 8)
        steps[count++] = (Step){length, 1 + length % 26};
    return count;
}

static void testStored(BitWriter *w, Bytes *expected)
{
    const unsigned char hello[] = "hello, stored block";
    resetWriter(w), resetBytes(expected);
    putStoredBlock(w, 1, hello, sizeof hello - 1);
    addBytes(expected, hello, sizeof hello - 1);
    expectInflates("one stored block", w, expected);
    size_t streamLength = w->length;
    putBits(w, 0xABCDEF, 24);
    expectInflatesFrom("a stored block with 3 bytes after it (not consumed)", w->bytes, w->length, streamLength,
                       expected);

    resetWriter(w), resetBytes(expected);
    putStoredBlock(w, 1, hello, 0);
    expectInflates("an empty stored block", w, expected);

    /* Three full stored blocks: 192 KiB, three times the sink's buffer. */
    resetWriter(w), resetBytes(expected);
    unsigned char *block = grow(NULL, 65535);
    for (int b = 0; b < 3; b++) {
        for (int i = 0; i < 65535; i++)
            block[i] = (unsigned char)nextRandom();
        putStoredBlock(w, b == 2, block, 65535);
        addBytes(expected, block, 65535);
    }
    free(block);
    expectInflates("three 65535-byte stored blocks", w, expected);
    Outcome o = inflateBothWays(w->bytes, w->length, SIZE_MAX);
    check(o.sink.calls >= 3 && o.sink.largestPiece <= 65536,
          "the sink is given the output in pieces of at most 64 KiB");
    freeOutcome(&o);
}

static void testFixed(BitWriter *w, Bytes *expected)
{
    Step steps[200];
    int count = sampleSteps(steps, 200);
    resetWriter(w), resetBytes(expected);
    putBlockHeader(w, 1, 1);
    putSteps(w, &fixedLiterals, &fixedDistances, steps, count, expected);
    expectInflates("a fixed block: literals, a run, overlapping matches, lengths 3 to 258", w, expected);
    size_t streamLength = w->length;
    for (int i = 0; i < 4; i++)
        putBits(w, 0xA5A5A5, 24);
    expectInflatesFrom("the same with 12 bytes after it: its last byte, part used, is consumed, none after",
                       w->bytes, w->length, streamLength, expected);

    resetWriter(w), resetBytes(expected);
    putBlockHeader(w, 0, 1);
    putSymbol(w, &fixedLiterals, 256);
    putBlockHeader(w, 1, 1);
    putSymbol(w, &fixedLiterals, 256);
    expectInflates("two empty fixed blocks", w, expected);

    /* 40000 random bytes, then every distance code at both its ends from the furthest back (32768) down,
       and 1000 matches 32768 back: across the sink's window many times. */
    resetWriter(w), resetBytes(expected);
    unsigned char *block = grow(NULL, 40000);
    for (int i = 0; i < 40000; i++)
        block[i] = (unsigned char)nextRandom();
    putStoredBlock(w, 0, block, 40000);
    addBytes(expected, block, 40000);
    free(block);
    Step far[1100];
    int n = 0;
    for (int distance = 32768; distance >= 1; distance = distance * 3 / 4)
        far[n++] = (Step){3 + (int)(nextRandom() % 256), distance};
    for (int base = 1, i = 0; i < 30; i++) {
        int bits = i < 4 ? 0 : (i - 2) / 2;
        far[n++] = (Step){10, base};
        far[n++] = (Step){11, base + (1 << bits) - 1};
        base += 1 << bits;
    }
    while (n < 1100)
        far[n++] = (Step){258, 32768};
    putBlockHeader(w, 1, 1);
    putSteps(w, &fixedLiterals, &fixedDistances, far, n, expected);
    expectInflates("matches up to 32768 bytes back, every distance code, after a stored block", w, expected);
}

/* A complete literal/length code of all 286 symbols: the literals 9 bits (half the code space), end of block
   and length 257 5 bits, the other 28 lengths 6 bits; and a complete distance code of all 30: 0 and 1 4 bits,
   the rest 5 bits. */
static void makeSampleCodes(Code *literals, Code *distances)
{
    memset(literals, 0, sizeof *literals);
    memset(distances, 0, sizeof *distances);
    for (int i = 0; i < 286; i++)
        literals->lengths[i] = i < 256 ? 9 : i < 258 ? 5 : 6;
    for (int i = 0; i < 30; i++)
        distances->lengths[i] = i < 2 ? 4 : 5;
}

/* A stream of every block type, its matches reaching into earlier blocks. */
static void putEveryBlockType(BitWriter *w, Bytes *expected)
{
    Code literals, distances;
    Step steps[200], back[] = {{0, '!'}, {200, 300}, {258, 1000}};
    int count = sampleSteps(steps, 200);
    makeSampleCodes(&literals, &distances);
    putStoredBlock(w, 0, (const unsigned char *)"stored, ", 8);
    addBytes(expected, (const unsigned char *)"stored, ", 8);
    putBlockHeader(w, 0, 1);
    putSteps(w, &fixedLiterals, &fixedDistances, steps, count, expected);
    putDynamicCodes(w, 1, &literals, 286, &distances, 30, 1);
    putSteps(w, &literals, &distances, back, 3, expected);
}

static void testDynamic(BitWriter *w, Bytes *expected)
{
    Code literals, distances;
    Step steps[200];
    int count = sampleSteps(steps, 200);
    makeSampleCodes(&literals, &distances);
    for (int runs = 0; runs <= 1; runs++) {
        resetWriter(w), resetBytes(expected);
        putDynamicCodes(w, 1, &literals, 286, &distances, 30, runs);
        putSteps(w, &literals, &distances, steps, count, expected);
        expectInflates(runs ? "a dynamic block, its code lengths sent with repeats (16, 17, 18)"
                            : "a dynamic block, its code lengths sent one by one",
                       w, expected);
    }

    /* Only literals and end of block, and no distance code at all (one distance length, 0). */
    Code few, none;
    memset(&few, 0, sizeof few);
    memset(&none, 0, sizeof none);
    few.lengths['a'] = few.lengths['b'] = 2;
    few.lengths['c'] = 2;
    few.lengths[256] = 2;
    resetWriter(w), resetBytes(expected);
    putDynamicCodes(w, 1, &few, 257, &none, 1, 1);
    Step abc[] = {{0, 'a'}, {0, 'b'}, {0, 'c'}, {0, 'c'}, {0, 'a'}};
    putSteps(w, &few, &none, abc, 5, expected);
    expectInflates("a dynamic block of literals only, with an empty distance code", w, expected);

    /* A distance code of a single one-bit code, which zlib accepts. */
    Code one;
    memset(&one, 0, sizeof one);
    one.lengths[3] = 1; /* distance 4 */
    memset(few.lengths, 0, sizeof few.lengths);
    few.lengths['x'] = 2, few.lengths['y'] = 2, few.lengths[256] = 2, few.lengths[257] = 2; /* length 3 */
    resetWriter(w), resetBytes(expected);
    putDynamicCodes(w, 1, &few, 258, &one, 4, 0);
    Step xy[] = {{0, 'x'}, {0, 'y'}, {0, 'y'}, {0, 'x'}, {3, 4}, {3, 4}};
    putSteps(w, &few, &one, xy, 6, expected);
    expectInflates("a dynamic block whose distance code is one code of one bit", w, expected);

    /* A literal/length code of one one-bit code: an empty block. */
    memset(&few, 0, sizeof few);
    few.lengths[256] = 1;
    resetWriter(w), resetBytes(expected);
    putDynamicCodes(w, 1, &few, 257, &none, 1, 0);
    putSymbol(w, &few, 256);
    expectInflates("a dynamic block whose only code is end of block, of one bit", w, expected);

    resetWriter(w), resetBytes(expected);
    putEveryBlockType(w, expected);
    expectInflates("stored, fixed and dynamic blocks in one stream, matches reaching into earlier blocks", w,
                   expected);
}

/* ------------------------------------------------------------------------ */
/* Damaged streams                                                          */
/* ------------------------------------------------------------------------ */

static void testCorrupt(BitWriter *w)
{
    resetWriter(w);
    expectCorrupt("no input at all", w, "truncated");

    resetWriter(w);
    putBlockHeader(w, 1, 3);
    expectCorrupt("the reserved block type 3", w, "reserved");

    resetWriter(w);
    putStoredBlock(w, 1, (const unsigned char *)"abc", 3);
    w->bytes[3] ^= 0x01; /* NLEN is no longer LEN's complement */
    expectCorrupt("a stored block whose NLEN is not LEN's complement", w, "stored block");

    resetWriter(w);
    putStoredBlock(w, 1, (const unsigned char *)"0123456789", 10);
    w->bytes[1] = 100, w->bytes[3] = (unsigned char)~100; /* 100 bytes claimed, 10 there */
    expectCorrupt("a stored block longer than the input", w, "truncated");
    w->length = 3;
    expectCorrupt("a stored block cut inside LEN and NLEN", w, "truncated");

    resetWriter(w);
    putBlockHeader(w, 1, 1);
    putSymbol(w, &fixedLiterals, 'a');
    putSymbol(w, &fixedLiterals, 'b');
    expectCorrupt("a fixed block without its end-of-block code", w, "truncated");

    resetWriter(w);
    putBlockHeader(w, 0, 1);
    putSymbol(w, &fixedLiterals, 256);
    expectCorrupt("a stream whose last block is not marked final", w, "truncated");

    resetWriter(w);
    putBlockHeader(w, 1, 1);
    putSymbol(w, &fixedLiterals, 'a');
    putMatch(w, &fixedLiterals, &fixedDistances, 3, 2);
    putSymbol(w, &fixedLiterals, 256);
    expectCorrupt("a match 2 bytes back after 1 byte", w, "reaches back");

    for (int symbol = 30; symbol <= 31; symbol++) {
        resetWriter(w);
        putBlockHeader(w, 1, 1);
        putSymbol(w, &fixedLiterals, 'a');
        putSymbol(w, &fixedLiterals, 257);
        putSymbol(w, &fixedDistances, symbol);
        putSymbol(w, &fixedLiterals, 256);
        expectCorrupt(symbol == 30 ? "fixed distance symbol 30" : "fixed distance symbol 31", w, "distance symbol");
    }
    for (int symbol = 286; symbol <= 287; symbol++) {
        resetWriter(w);
        putBlockHeader(w, 1, 1);
        putSymbol(w, &fixedLiterals, 'a');
        putSymbol(w, &fixedLiterals, symbol);
        putSymbol(w, &fixedLiterals, 256);
        expectCorrupt(symbol == 286 ? "fixed length symbol 286" : "fixed length symbol 287", w, "length symbol");
    }
}

static void testCorruptCodes(BitWriter *w)
{
    Code code, none;
    memset(&none, 0, sizeof none);

    resetWriter(w);
    putDynamicHeader(w, 1, 287, 1, 19, &plainLengthCode);
    expectCorrupt("a dynamic block declaring 287 literal/length codes", w, "declares");
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 31, 19, &plainLengthCode);
    expectCorrupt("a dynamic block declaring 31 distance codes", w, "declares");

    memset(&code, 0, sizeof code);
    for (int i = 0; i < 19; i++)
        code.lengths[i] = 1;
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 1, 19, &code);
    expectCorrupt("an over-subscribed code-length code (19 one-bit codes)", w, "over-subscribed");
    memset(&code, 0, sizeof code);
    code.lengths[0] = 1;
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 1, 19, &code);
    expectCorrupt("an incomplete code-length code (a single one-bit code)", w, "incomplete");

    /* Literal/length codes that do not fill the code space exactly. */
    memset(&code, 0, sizeof code);
    code.lengths['a'] = code.lengths['b'] = code.lengths['c'] = 1, code.lengths[256] = 1;
    resetWriter(w);
    putDynamicCodes(w, 1, &code, 257, &none, 1, 0);
    expectCorrupt("an over-subscribed literal/length code (four one-bit codes)", w, "over-subscribed");
    memset(&code, 0, sizeof code);
    code.lengths['a'] = code.lengths['b'] = code.lengths[256] = 2;
    resetWriter(w);
    putDynamicCodes(w, 1, &code, 257, &none, 1, 0);
    expectCorrupt("an incomplete literal/length code (three two-bit codes)", w, "incomplete");
    memset(&code, 0, sizeof code);
    code.lengths[256] = 2;
    resetWriter(w);
    putDynamicCodes(w, 1, &code, 257, &none, 1, 0);
    expectCorrupt("a literal/length code of one two-bit code (zlib allows one bit only)", w, "incomplete");
    memset(&code, 0, sizeof code);
    code.lengths['a'] = code.lengths['b'] = 1;
    resetWriter(w);
    putDynamicCodes(w, 1, &code, 257, &none, 1, 0);
    expectCorrupt("a dynamic block with no end-of-block code", w, "end-of-block");

    /* A distance code of one one-bit code, and the other bit read where a distance code goes. */
    Code literals, one;
    memset(&literals, 0, sizeof literals);
    memset(&one, 0, sizeof one);
    literals.lengths['a'] = literals.lengths[256] = 2, literals.lengths[257] = 1;
    one.lengths[0] = 1;
    resetWriter(w);
    putDynamicCodes(w, 1, &literals, 258, &one, 1, 0);
    putSymbol(w, &literals, 'a');
    putSymbol(w, &literals, 257);
    putBits(w, 1, 1); /* the code 1, which the one-code distance code does not have */
    putSymbol(w, &literals, 256);
    putBits(w, 0, 16); /* enough bits after it that the code cannot be taken for one cut short */
    expectCorrupt("the unused half of a one-code distance code", w, "invalid distance code");

    /* Repeats that break the rules. */
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 1, 19, &runLengthCode);
    putSymbol(w, &runLengthCode, 16);
    putBits(w, 0, 2);
    expectCorrupt("a repeat (16) before any code length", w, "before giving one");
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 1, 19, &runLengthCode);
    putSymbol(w, &runLengthCode, 18);
    putBits(w, 127, 7); /* 138 zeros */
    putSymbol(w, &runLengthCode, 18);
    putBits(w, 127, 7); /* 276 */
    putSymbol(w, &runLengthCode, 17);
    putBits(w, 7, 3); /* 286: past the 258 declared */
    expectCorrupt("zero runs past the 258 lengths the block declared", w, "run past");
    resetWriter(w);
    putDynamicHeader(w, 1, 257, 1, 19, &runLengthCode);
    putSymbol(w, &runLengthCode, 8);
    expectCorrupt("a dynamic block cut inside its code lengths", w, "truncated");
}

/* ------------------------------------------------------------------------ */
/* The cap, and a sink that stops                                           */
/* ------------------------------------------------------------------------ */

static void testCap(BitWriter *w)
{
    char line[200];
    resetWriter(w);
    putStoredBlock(w, 1, (const unsigned char *)"0123456789", 10);
    Outcome o = inflateBothWays(w->bytes, w->length, 10);
    check(o.status == INFLATE_OK && o.agree && o.result.produced == 10, "10 bytes under a cap of 10 inflate");
    freeOutcome(&o);
    o = inflateBothWays(w->bytes, w->length, 9);
    check(o.status == INFLATE_TOO_BIG && o.agree && o.sink.got.length <= 9 && strstr(o.result.reason, "more than"),
          "10 bytes under a cap of 9 stop with INFLATE_TOO_BIG, the sink given at most 9");
    freeOutcome(&o);
    resetWriter(w);
    putBlockHeader(w, 1, 1);
    for (int i = 0; i < 20; i++)
        putSymbol(w, &fixedLiterals, 'a' + i);
    putSymbol(w, &fixedLiterals, 256);
    o = inflateBothWays(w->bytes, w->length, 10);
    check(o.status == INFLATE_TOO_BIG && o.agree && o.result.produced == 10 && o.sink.got.length <= 10,
          "20 literals under a cap of 10 stop with INFLATE_TOO_BIG after 10");
    freeOutcome(&o);
    resetWriter(w);
    putStoredBlock(w, 1, NULL, 0);
    o = inflateBothWays(w->bytes, w->length, 0);
    check(o.status == INFLATE_OK && o.agree && o.result.produced == 0, "an empty stream under a cap of 0 inflates");
    freeOutcome(&o);

    /* A bomb: one literal and 40000 matches of 258 bytes 1 back, 10 MB from 65 KB, under a cap of 1 MiB. */
    resetWriter(w);
    putBlockHeader(w, 1, 1);
    putSymbol(w, &fixedLiterals, 'z');
    for (int i = 0; i < 40000; i++)
        putMatch(w, &fixedLiterals, &fixedDistances, 258, 1);
    putSymbol(w, &fixedLiterals, 256);
    size_t cap = 1u << 20;
    o = inflateBothWays(w->bytes, w->length, cap);
    snprintf(line, sizeof line,
             "a bomb of %zu bytes that would make 10320001 stops at a cap of %zu: made %zu, read %zu of its bytes",
             w->length, cap, o.result.produced, o.result.consumed);
    check(o.status == INFLATE_TOO_BIG && o.agree && o.result.produced <= cap && o.result.produced > cap - 258
              && o.sink.got.length <= cap && o.result.consumed < w->length / 5,
          line);
    freeOutcome(&o);
    o = inflateBothWays(w->bytes, w->length, SIZE_MAX);
    check(o.status == INFLATE_OK && o.agree && o.result.produced == 1 + 40000 * 258,
          "the same bomb without a cap inflates to all 10320001 bytes, both ways");
    freeOutcome(&o);

    /* A sink that stops on its second piece. */
    Collector stopping;
    InflateResult result;
    memset(&stopping, 0, sizeof stopping);
    stopping.stopAtCall = 2;
    InflateStatus status = inflateStream(w->bytes, w->length, SIZE_MAX, collect, &stopping, &result);
    check(status == INFLATE_SINK_STOPPED && stopping.calls == 2 && result.reason[0] != '\0',
          "a sink that returns -1 stops the inflater at once (INFLATE_SINK_STOPPED)");
    free(stopping.got.bytes);
}

/* ------------------------------------------------------------------------ */
/* zlib's streams, and mutants                                              */
/* ------------------------------------------------------------------------ */

static unsigned char *readFile(const char *path, size_t *size)
{
    FILE *file = fopen(path, "rb");
    unsigned char *data = NULL;
    size_t capacity = 0;
    *size = 0;
    if (!file)
        return NULL;
    for (;;) {
        capacity = capacity ? 2 * capacity : 65536;
        data = grow(data, capacity);
        *size += fread(data + *size, 1, capacity - *size, file);
        if (*size < capacity)
            break;
    }
    fclose(file);
    return data;
}

/* Every NAME.deflate in the folder must inflate to NAME.raw, both ways. */
static void testZlibStreams(const char *folder)
{
    DIR *dir = opendir(folder);
    int streams = 0, good = 0;
    char line[600];
    struct dirent *entry;
    if (!dir) {
        check(0, "the fixture folder can be read");
        return;
    }
    while ((entry = readdir(dir)) != NULL) {
        size_t nameLength = strlen(entry->d_name), deflatedSize, rawSize;
        if (nameLength < 9 || strcmp(entry->d_name + nameLength - 8, ".deflate") != 0)
            continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", folder, entry->d_name);
        unsigned char *deflated = readFile(path, &deflatedSize);
        snprintf(path, sizeof path, "%s/%.*s.raw", folder, (int)(nameLength - 8), entry->d_name);
        unsigned char *raw = readFile(path, &rawSize);
        streams++;
        Outcome o = inflateBothWays(deflated, deflated ? deflatedSize : 0, SIZE_MAX);
        int same = raw && o.status == INFLATE_OK && o.agree && o.result.produced == rawSize
                   && o.result.consumed == deflatedSize && (rawSize == 0 || memcmp(o.whole, raw, rawSize) == 0);
        good += same;
        if (!same) {
            snprintf(line, sizeof line, "zlib's %s inflates to its .raw (%s)", entry->d_name,
                     o.result.reason[0] ? o.result.reason : "wrong bytes or sizes");
            check(0, line);
        }
        freeOutcome(&o);
        free(deflated);
        free(raw);
    }
    closedir(dir);
    snprintf(line, sizeof line, "%d of %d streams zlib wrote inflate to what it was given", good, streams);
    check(streams > 0 && good == streams, line);
}

/* Random damage to valid streams: each mutant is decoded or refused, both ways alike, within the cap. */
static void testMutants(int mutants)
{
    BitWriter base[3] = {{0}};
    Bytes expected = {0};
    Step steps[200];
    int count = sampleSteps(steps, 200);
    putBlockHeader(&base[0], 1, 1);
    putSteps(&base[0], &fixedLiterals, &fixedDistances, steps, count, &expected);
    putEveryBlockType(&base[1], &expected);
    putStoredBlock(&base[2], 0, (const unsigned char *)"abcdefgh", 8);
    putBlockHeader(&base[2], 1, 1);
    putSteps(&base[2], &fixedLiterals, &fixedDistances, steps, 20, &expected);

    int decoded = 0, refused = 0, disagreed = 0;
    size_t cap = 1u << 16;
    unsigned char *mutant = NULL;
    for (int m = 0; m < mutants; m++) {
        const BitWriter *from = &base[m % 3];
        size_t length = from->length;
        mutant = grow(mutant, length);
        memcpy(mutant, from->bytes, length);
        int kind = (int)(nextRandom() % 4);
        if (kind == 3) {
            length = nextRandom() % length; /* cut short */
        } else {
            for (int flips = 0; flips <= kind; flips++)
                mutant[nextRandom() % length] ^= (unsigned char)(1u << (nextRandom() % 8));
        }
        Outcome o = inflateBothWays(mutant, length, cap);
        if (!o.agree || o.result.consumed > length)
            disagreed++;
        else if (o.status == INFLATE_OK)
            decoded++;
        else
            refused++;
        freeOutcome(&o);
    }
    free(mutant);
    for (int i = 0; i < 3; i++)
        free(base[i].bytes);
    free(expected.bytes);
    char line[200];
    snprintf(line, sizeof line, "%d mutants: %d decoded, %d refused, %d where the two ways disagree", mutants,
             decoded, refused, disagreed);
    check(disagreed == 0 && decoded + refused == mutants, line);
}

int main(int argc, char **argv)
{
    int mutants = 2000, argi = 1;
    if (argi + 1 < argc && strcmp(argv[argi], "-n") == 0) {
        mutants = atoi(argv[argi + 1]);
        argi += 2;
    }
    makeFixedCodes();
    makeCodeLengthCodes();
    BitWriter w = {0};
    Bytes expected = {0};
    testStored(&w, &expected);
    testFixed(&w, &expected);
    testDynamic(&w, &expected);
    testCorrupt(&w);
    testCorruptCodes(&w);
    testCap(&w);
    if (argi < argc)
        testZlibStreams(argv[argi]);
    testMutants(mutants);
    free(w.bytes);
    free(expected.bytes);
    printf("%d failed\n", failures);
    return failures != 0;
}

/*
 * inflate.h - decompressing DEFLATE data (RFC 1951), the compression inside
 * zip, gzip and PNG files, with a cap on how much it may produce: data that
 * expands without end (a "zip bomb") is stopped before it passes the cap.
 *
 * The grader's one inflater: intake/ unpacks class downloads with it, handing
 * each piece of output on as it is made (inflateStream), and compare/ reads
 * the PNG frames with it, into one buffer (inflateToBuffer); the zip, gzip and
 * zlib wrappers around the data, with their checksums, are theirs. It is in
 * core/ because both reach it there, and because core/ ships in the student
 * kit's self-check, whose make compare decodes PNGs too: in intake/ it would
 * make the comparison depend on reading class downloads.
 *
 * Everything is checked (block types, stored lengths, every Huffman table,
 * every back-reference, the end of the input), so damaged data is refused
 * with a one-line reason and never read or written out of bounds.
 */
#ifndef GRADER_INFLATE_H
#define GRADER_INFLATE_H

#include <stddef.h>

/* Takes each piece of output as it is made; returns 0 to go on, -1 to stop. */
typedef int (*InflateSink)(void *context, const unsigned char *bytes, size_t count);

typedef enum {
    INFLATE_OK,
    INFLATE_CORRUPT,      /* not valid DEFLATE data, or cut short */
    INFLATE_TOO_BIG,      /* it would produce more than the cap */
    INFLATE_SINK_STOPPED, /* the sink returned -1 */
    INFLATE_NO_MEMORY
} InflateStatus;

typedef struct {
    size_t consumed;  /* the input bytes the stream took, the last one counted whole */
    size_t produced;  /* the bytes it made (on a failure, those made before it) */
    char reason[160]; /* why, in one line, when the status is not INFLATE_OK; "" when it is */
} InflateResult;

/*
 * Decompresses the one DEFLATE stream at the start of input, giving the output
 * to sink (not NULL) in pieces of up to 64 KiB, and fills *result. Never makes
 * more than cap bytes: the piece that would pass it is not made, and the
 * status is INFLATE_TOO_BIG. Input after the stream's end is left alone.
 */
InflateStatus inflateStream(const unsigned char *input, size_t length, size_t cap, InflateSink sink, void *context,
                            InflateResult *result);

/*
 * The same, into one buffer of result->produced bytes (at most cap) that the
 * caller frees; *output is set to it on INFLATE_OK, to NULL otherwise. The
 * buffer grows as the output does, so data that claims much but holds
 * little costs only what it really makes.
 */
InflateStatus inflateToBuffer(const unsigned char *input, size_t length, size_t cap, unsigned char **output,
                              InflateResult *result);

#endif

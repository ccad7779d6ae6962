/*
 * inflate.h - decompressing DEFLATE data (RFC 1951), the compression inside
 * zip and gzip files, with a cap on how much it may produce: an archive that
 * expands without end (a "zip bomb") is stopped as soon as it passes the cap.
 */
#ifndef GRADER_INFLATE_H
#define GRADER_INFLATE_H

#include <stddef.h>

/* Takes each piece of output as it is made; returns 0 to go on, -1 to stop. */
typedef int (*InflateSink)(void *context, const unsigned char *bytes, size_t count);

typedef enum {
    INFLATE_OK,
    INFLATE_CORRUPT,     /* not valid DEFLATE data, or cut short */
    INFLATE_TOO_BIG,     /* it would produce more than the cap */
    INFLATE_SINK_STOPPED /* the sink returned -1 */
} InflateStatus;

/*
 * Decompresses the one DEFLATE stream at the start of input, giving the output
 * to sink. Sets *consumed to the input bytes the stream took (rounded up to a
 * whole byte) and *produced to the bytes it made. Stops with INFLATE_TOO_BIG
 * before making byte cap + 1.
 */
InflateStatus inflateStream(const unsigned char *input, size_t length, size_t cap, InflateSink sink, void *context,
                            size_t *consumed, size_t *produced);

#endif

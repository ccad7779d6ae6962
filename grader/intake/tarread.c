/*
 * tarread.c - reading a tar archive (POSIX ustar, with the GNU long-name and
 * pax extended headers that tools write for long names), plain or inside
 * gzip. The tar stream is fed a piece at a time, so that a .tar.gz is never
 * held decompressed in memory. Links, devices and other special entries are
 * refused; so is a damaged header (its checksum is checked).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "intake/crc32.h"
#include "core/inflate.h"
#include "intake/unpack.h"

#define BLOCK 512
#define META_LIMIT 65536 /* a long name or a pax header */

typedef enum { DATA_NONE, DATA_FILE, DATA_LONG_NAME, DATA_PAX, DATA_SKIP } DataKind;

typedef struct {
    Unpack *unpack;
    unsigned char header[BLOCK];
    size_t headerUsed;
    DataKind kind;
    uint64_t left, padding;   /* of the current entry's data */
    char *meta;               /* a long name's or a pax header's bytes */
    size_t metaUsed;
    char nextName[ARCHIVE_NAME_LIMIT + 1]; /* from a long name or pax header, for the next entry; one more than a
                                              name may have, so that a longer one cut to fit is still refused */
    uint64_t nextSize;        /* from a pax header; 0 if none */
    int haveNextSize;
    int zeroBlocks, ended;
} TarReader;

/* A numeric field: octal digits (spaces and NULs around them), or base-256 when the top bit is set. */
static int parseNumber(const unsigned char *field, size_t length, uint64_t *value)
{
    *value = 0;
    if (field[0] & 0x80) {
        for (size_t i = 1; i < length; i++) {
            if (*value >> 55)
                return -1;
            *value = *value << 8 | field[i];
        }
        return 0;
    }
    size_t i = 0;
    while (i < length && field[i] == ' ')
        i++;
    int digits = 0;
    for (; i < length && field[i] >= '0' && field[i] <= '7'; i++, digits++) {
        if (*value >> 60)
            return -1;
        *value = *value << 3 | (uint64_t)(field[i] - '0');
    }
    for (; i < length; i++)
        if (field[i] != ' ' && field[i] != '\0')
            return -1;
    return digits ? 0 : -1;
}

static int checksumMatches(const unsigned char *header)
{
    uint64_t stored;
    if (parseNumber(header + 148, 8, &stored) != 0)
        return 0;
    uint64_t sum = 0;
    for (int i = 0; i < BLOCK; i++)
        sum += i >= 148 && i < 156 ? ' ' : header[i];
    return sum == stored;
}

/* The entry's name: a pending long name, else the ustar prefix and name. */
static void entryName(TarReader *t, char *name, size_t size)
{
    if (t->nextName[0]) {
        snprintf(name, size, "%s", t->nextName);
        return;
    }
    char base[101], prefix[156];
    memcpy(base, t->header, 100);
    base[100] = '\0';
    memcpy(prefix, t->header + 345, 155);
    prefix[155] = '\0';
    if (memcmp(t->header + 257, "ustar", 5) == 0 && prefix[0])
        snprintf(name, size, "%s/%s", prefix, base);
    else
        snprintf(name, size, "%s", base);
}

/* Takes a pax header's "LENGTH key=value\n" records: the path and size of the next entry. */
static int readPax(TarReader *t)
{
    size_t at = 0;
    while (at < t->metaUsed) {
        char *end;
        unsigned long length = strtoul(t->meta + at, &end, 10);
        if (end == t->meta + at || *end != ' ' || length == 0 || length > t->metaUsed - at)
            return unpackRefuse(t->unpack, "it holds a damaged pax header");
        char *record = end + 1, *stop = t->meta + at + length - 1; /* the record's newline */
        char *equals = memchr(record, '=', (size_t)(stop - record));
        if (equals && equals - record == 4 && memcmp(record, "path", 4) == 0)
            snprintf(t->nextName, sizeof t->nextName, "%.*s", (int)(stop - equals - 1), equals + 1);
        if (equals && equals - record == 4 && memcmp(record, "size", 4) == 0) {
            t->nextSize = strtoull(equals + 1, NULL, 10);
            t->haveNextSize = 1;
        }
        if (equals && equals - record == 8 && memcmp(record, "linkpath", 8) == 0)
            return unpackRefuse(t->unpack, "it holds a link: links could reach files outside it");
        at += length;
    }
    return 0;
}

/* Acts on a whole header block. */
static int takeHeader(TarReader *t)
{
    int zero = 1;
    for (int i = 0; i < BLOCK && zero; i++)
        zero = t->header[i] == 0;
    if (zero) {
        t->ended = ++t->zeroBlocks >= 2;
        return 0;
    }
    t->zeroBlocks = 0;
    if (!checksumMatches(t->header))
        return unpackRefuse(t->unpack, "it is not a tar archive, or it is damaged (a header's checksum is wrong)");
    uint64_t size;
    if (parseNumber(t->header + 124, 12, &size) != 0)
        return unpackRefuse(t->unpack, "it holds a damaged tar header");
    if (t->haveNextSize)
        size = t->nextSize;
    char name[sizeof t->nextName];
    entryName(t, name, sizeof name);
    char type = (char)t->header[156];
    t->left = size;
    t->padding = (BLOCK - size % BLOCK) % BLOCK;
    t->metaUsed = 0;
    int named = 1; /* whether this entry uses up the pending long name */
    switch (type) {
    case '0': case '\0': case '7':
        t->kind = DATA_FILE;
        if (size > t->unpack->limits->fileBytes)
            return unpackRefuse(t->unpack, "%s is larger than %llu MiB", name,
                                (unsigned long long)(t->unpack->limits->fileBytes >> 20));
        if (unpackFileBegin(t->unpack, name) != 0)
            return -1;
        break;
    case '5':
        t->kind = DATA_SKIP;
        if (unpackFolder(t->unpack, name) != 0)
            return -1;
        break;
    case 'L': case 'x':
        if (size > META_LIMIT)
            return unpackRefuse(t->unpack, "it holds a name or header longer than %d bytes", META_LIMIT);
        t->kind = type == 'L' ? DATA_LONG_NAME : DATA_PAX;
        named = 0;
        break;
    case 'g':
        t->kind = DATA_SKIP;
        named = 0;
        break;
    case '1': case '2': case 'K':
        return unpackRefuse(t->unpack, "it holds a link (%s): links could reach files outside it", name);
    default:
        return unpackRefuse(t->unpack, "it holds a special entry (%s, of tar type '%c')", name, type);
    }
    if (named) {
        t->nextName[0] = '\0';
        t->haveNextSize = 0;
    }
    return 0;
}

/* Ends the current entry's data: a file is closed, a long name or pax header takes effect. */
static int endData(TarReader *t)
{
    DataKind kind = t->kind;
    t->kind = DATA_NONE;
    if (kind == DATA_FILE)
        return unpackFileEnd(t->unpack);
    if (kind == DATA_LONG_NAME) {
        snprintf(t->nextName, sizeof t->nextName, "%.*s", (int)t->metaUsed, t->meta);
        return 0;
    }
    return kind == DATA_PAX ? readPax(t) : 0;
}

/* Feeds the next bytes of the tar stream. Returns 0, or -1 with the message set. */
static int feedTar(void *context, const unsigned char *bytes, size_t count)
{
    TarReader *t = context;
    while (count && !t->ended) {
        if (t->kind != DATA_NONE && t->left) {
            size_t take = count < t->left ? count : (size_t)t->left;
            if (t->kind == DATA_FILE && unpackFileWrite(t->unpack, bytes, take) != 0)
                return -1;
            if (t->kind == DATA_LONG_NAME || t->kind == DATA_PAX) {
                memcpy(t->meta + t->metaUsed, bytes, take);
                t->metaUsed += take;
            }
            t->left -= take;
            bytes += take;
            count -= take;
            if (t->left == 0 && endData(t) != 0)
                return -1;
        } else if (t->padding) {
            size_t take = count < t->padding ? count : (size_t)t->padding;
            t->padding -= take;
            bytes += take;
            count -= take;
        } else {
            if (t->kind != DATA_NONE && endData(t) != 0) /* an entry with no data */
                return -1;
            size_t take = BLOCK - t->headerUsed < count ? BLOCK - t->headerUsed : count;
            memcpy(t->header + t->headerUsed, bytes, take);
            t->headerUsed += take;
            bytes += take;
            count -= take;
            if (t->headerUsed == BLOCK) {
                t->headerUsed = 0;
                if (takeHeader(t) != 0)
                    return -1;
            }
        }
    }
    return 0;
}

static int finishTar(TarReader *t)
{
    int cut = t->left || t->headerUsed;
    if (t->kind == DATA_FILE)
        unpackFileEnd(t->unpack);
    free(t->meta);
    /* Some tools leave out the two empty blocks at the end; an entry cut short is damage. */
    return cut ? unpackRefuse(t->unpack, "it is cut short") : 0;
}

static void startTar(TarReader *t, Unpack *unpack)
{
    memset(t, 0, sizeof *t);
    t->unpack = unpack;
    /* Not allocate(): this runs in the unpacking child, where running out fails this archive with a reason. */
    t->meta = malloc(META_LIMIT);

}

int readTarArchive(Unpack *unpack, const unsigned char *data, size_t size)
{
    TarReader t;
    startTar(&t, unpack);
    if (!t.meta)
        return unpackRefuse(unpack, "out of memory");
    if (feedTar(&t, data, size) != 0) {
        finishTar(&t);
        return -1;
    }
    return finishTar(&t);
}

/* Where the deflate data of the gzip member at data starts (RFC 1952); 0 for a bad header. */
static size_t gzipDataStart(const unsigned char *data, size_t size)
{
    if (size < 18 || data[0] != 0x1f || data[1] != 0x8b || data[2] != 8)
        return 0;
    unsigned flags = data[3];
    size_t at = 10;
    if (flags & 4) { /* extra field */
        if (at + 2 > size)
            return 0;
        at += 2 + (data[at] | (size_t)data[at + 1] << 8);
    }
    for (unsigned bit = 8; bit <= 16; bit <<= 1) /* a name, a comment: each NUL-terminated */
        if (flags & bit) {
            while (at < size && data[at])
                at++;
            at++;
        }
    if (flags & 2)
        at += 2; /* a header CRC */
    return at < size ? at : 0;
}

typedef struct {
    TarReader *tar;
    uint32_t crc;
} GzipSink;

static int feedFromGzip(void *context, const unsigned char *bytes, size_t count)
{
    GzipSink *sink = context;
    sink->crc = crc32Update(sink->crc, bytes, count);
    return feedTar(sink->tar, bytes, count);
}

int readGzipTarArchive(Unpack *unpack, const unsigned char *data, size_t size)
{
    TarReader t;
    startTar(&t, unpack);
    if (!t.meta)
        return unpackRefuse(unpack, "out of memory");
    size_t at = 0;
    int failed = 0;
    /* A .tar.gz may be several gzip members one after the other. */
    while (!failed && at < size && !t.ended) {
        size_t start = gzipDataStart(data + at, size - at);
        if (!start) {
            failed = unpackRefuse(unpack, at ? "it is damaged after its first part" : "it is not a gzip file");
            break;
        }
        GzipSink sink = {&t, 0};
        InflateResult inflated;
        /* The total limit, with room for tar's headers. */
        size_t cap = (size_t)(unpack->limits->totalBytes + unpack->limits->totalBytes / 8 + (1u << 20));
        InflateStatus status = inflateStream(data + at + start, size - at - start, cap, feedFromGzip, &sink,
                                             &inflated);
        size_t consumed = inflated.consumed;
        if (status == INFLATE_SINK_STOPPED)
            failed = -1;
        else if (status == INFLATE_TOO_BIG)
            failed = unpackRefuse(unpack, "it unpacks to more than %llu MiB (a zip bomb?)",
                                  (unsigned long long)(unpack->limits->totalBytes >> 20));
        else if (status == INFLATE_NO_MEMORY)
            failed = unpackRefuse(unpack, "out of memory");
        else if (status != INFLATE_OK)
            failed = unpackRefuse(unpack, "it is damaged (bad compressed data)");
        else if (size - at - start - consumed < 8 ||
                 (data[at + start + consumed] | (uint32_t)data[at + start + consumed + 1] << 8 |
                  (uint32_t)data[at + start + consumed + 2] << 16 | (uint32_t)data[at + start + consumed + 3] << 24) !=
                     sink.crc)
            failed = unpackRefuse(unpack, "it is damaged (its CRC does not match)");
        at += start + consumed + 8;
    }
    if (failed) {
        finishTar(&t);
        return -1;
    }
    return finishTar(&t);
}

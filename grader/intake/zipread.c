/*
 * zipread.c - reading a zip archive (PKWARE's APPNOTE): the central
 * directory at its end lists every entry; each entry's data follows its
 * local header, stored or deflated. Zip64 sizes and offsets are read;
 * encrypted entries, other compression methods, links and special files are
 * refused, and every file's size and CRC-32 are checked against the
 * directory's, so that a damaged or doctored archive says so.
 */
#include <string.h>
#include <sys/stat.h>
#include "intake/crc32.h"
#include "core/inflate.h"
#include "intake/unpack.h"

#define END_SIGNATURE 0x06054b50u
#define END64_SIGNATURE 0x06064b50u
#define LOCATOR64_SIGNATURE 0x07064b50u
#define CENTRAL_SIGNATURE 0x02014b50u
#define LOCAL_SIGNATURE 0x04034b50u
#define MADE_ON_UNIX 3

static uint32_t le16(const unsigned char *p)
{
    return p[0] | (uint32_t)p[1] << 8;
}

static uint32_t le32(const unsigned char *p)
{
    return le16(p) | le16(p + 2) << 16;
}

static uint64_t le64(const unsigned char *p)
{
    return le32(p) | (uint64_t)le32(p + 4) << 32;
}

/* TRUE when `length` bytes from `offset` lie inside an archive of `size` bytes. */
static int fits(uint64_t offset, uint64_t length, size_t size)
{
    return offset <= size && length <= size - offset;
}

typedef struct {
    char name[ARCHIVE_NAME_LIMIT];
    uint32_t flags, method, crc, madeBy, external;
    uint64_t compressedSize, size, localOffset;
} ZipEntry;

/* Where the central directory is and how many entries it lists; returns 0, or -1 (message set). */
static int findDirectory(Unpack *unpack, const unsigned char *data, size_t size, uint64_t *offset, uint64_t *count)
{
    size_t end = 0;
    int found = 0;
    for (size_t at = size >= 22 ? size - 22 : 0; size >= 22 && !found; at--) {
        if (le32(data + at) == END_SIGNATURE) {
            end = at;
            found = 1;
        }
        if (at == 0 || size - at > 22 + 65535)
            break;
    }
    if (!found)
        return unpackRefuse(unpack, "it is not a zip archive (no central directory: cut short?)");
    *count = le16(data + end + 10);
    *offset = le32(data + end + 16);
    if ((*count == 0xffff || *offset == 0xffffffffu) && end >= 20 && le32(data + end - 20) == LOCATOR64_SIGNATURE) {
        uint64_t at = le64(data + end - 20 + 8);
        if (!fits(at, 56, size) || le32(data + at) != END64_SIGNATURE)
            return unpackRefuse(unpack, "its zip64 directory is damaged");
        *count = le64(data + at + 32);
        *offset = le64(data + at + 48);
    }
    if (*offset > size)
        return unpackRefuse(unpack, "its central directory is damaged");
    return 0;
}

/* Reads the central directory entry at *at into entry and moves past it; returns 0, or -1. */
static int readCentralEntry(Unpack *unpack, const unsigned char *data, size_t size, uint64_t *at, ZipEntry *entry)
{
    if (!fits(*at, 46, size) || le32(data + *at) != CENTRAL_SIGNATURE)
        return unpackRefuse(unpack, "its central directory is damaged");
    const unsigned char *p = data + *at;
    uint32_t nameLength = le16(p + 28), extraLength = le16(p + 30), commentLength = le16(p + 32);
    if (!fits(*at, 46 + (uint64_t)nameLength + extraLength + commentLength, size))
        return unpackRefuse(unpack, "its central directory is damaged");
    if (nameLength == 0 || nameLength >= sizeof entry->name)
        return unpackRefuse(unpack, "it holds a name that is empty or too long");
    memcpy(entry->name, p + 46, nameLength);
    entry->name[nameLength] = '\0';
    if (memchr(entry->name, '\0', nameLength))
        return unpackRefuse(unpack, "it holds a name with a NUL byte");
    entry->madeBy = le16(p + 4) >> 8;
    entry->flags = le16(p + 8);
    entry->method = le16(p + 10);
    entry->crc = le32(p + 16);
    entry->compressedSize = le32(p + 20);
    entry->size = le32(p + 24);
    entry->external = le32(p + 38);
    entry->localOffset = le32(p + 42);
    /* The zip64 extra field holds, in this order, whichever of the three did not fit in 32 bits. */
    const unsigned char *extra = p + 46 + nameLength, *extraEnd = extra + extraLength;
    while (extra + 4 <= extraEnd) {
        uint32_t id = le16(extra), length = le16(extra + 2);
        const unsigned char *field = extra + 4, *fieldEnd = field + length;
        if (fieldEnd > extraEnd)
            break;
        if (id == 0x0001) {
            uint64_t *wide[3] = {&entry->size, &entry->compressedSize, &entry->localOffset};
            for (int i = 0; i < 3; i++)
                if (*wide[i] == 0xffffffffu && field + 8 <= fieldEnd) {
                    *wide[i] = le64(field);
                    field += 8;
                }
        }
        extra = fieldEnd;
    }
    *at += 46 + nameLength + extraLength + commentLength;
    return 0;
}

typedef struct {
    Unpack *unpack;
    uint32_t crc;
} FileSink;

static int writeToFile(void *context, const unsigned char *bytes, size_t count)
{
    FileSink *sink = context;
    sink->crc = crc32Update(sink->crc, bytes, count);
    return unpackFileWrite(sink->unpack, bytes, count);
}

/* Unpacks one file entry's data; returns 0, or -1. */
static int unpackFileData(Unpack *unpack, const unsigned char *data, size_t size, const ZipEntry *entry)
{
    if (!fits(entry->localOffset, 30, size) || le32(data + entry->localOffset) != LOCAL_SIGNATURE)
        return unpackRefuse(unpack, "the entry %s is damaged", unpack->current);
    const unsigned char *local = data + entry->localOffset;
    uint64_t start = entry->localOffset + 30 + le16(local + 26) + le16(local + 28);
    if (!fits(start, entry->compressedSize, size))
        return unpackRefuse(unpack, "the entry %s is cut short", unpack->current);
    FileSink sink = {unpack, 0};
    if (entry->method == 0) {
        if (entry->compressedSize != entry->size)
            return unpackRefuse(unpack, "the entry %s is damaged", unpack->current);
        if (writeToFile(&sink, data + start, (size_t)entry->size) != 0)
            return -1;
    } else {
        InflateResult inflated;
        /* One byte beyond the size it claims, so that a lie about the size is caught. */
        uint64_t room = entry->size + 1;
        InflateStatus status = inflateStream(data + start, (size_t)entry->compressedSize, (size_t)room, writeToFile,
                                             &sink, &inflated);
        if (status == INFLATE_SINK_STOPPED)
            return -1;
        if (status == INFLATE_TOO_BIG || (status == INFLATE_OK && inflated.produced != entry->size))
            return unpackRefuse(unpack, "%s unpacks to a size other than the one it claims (a zip bomb?)",
                                unpack->current);
        if (status == INFLATE_NO_MEMORY)
            return unpackRefuse(unpack, "out of memory");
        if (status != INFLATE_OK)
            return unpackRefuse(unpack, "the entry %s is damaged (bad compressed data)", unpack->current);
    }
    if (sink.crc != entry->crc)
        return unpackRefuse(unpack, "the entry %s is damaged (its CRC does not match)", unpack->current);
    return 0;
}

int readZipArchive(Unpack *unpack, const unsigned char *data, size_t size)
{
    uint64_t at = 0, count = 0;
    if (findDirectory(unpack, data, size, &at, &count) != 0)
        return -1;
    for (uint64_t i = 0; i < count; i++) {
        ZipEntry entry;
        if (readCentralEntry(unpack, data, size, &at, &entry) != 0)
            return -1;
        size_t length = strlen(entry.name);
        /* Unix file types, where the tool recorded one (some record the permissions alone). */
        uint32_t type = entry.madeBy == MADE_ON_UNIX ? (entry.external >> 16) & S_IFMT : 0;
        int folder = entry.name[length - 1] == '/' || (entry.external & 0x10) || type == S_IFDIR;
        if (type == S_IFLNK)
            return unpackRefuse(unpack, "it holds a link (%s): links could reach files outside it", entry.name);
        if (type && type != S_IFREG && type != S_IFDIR)
            return unpackRefuse(unpack, "it holds a special file (%s)", entry.name);
        if (entry.flags & 1)
            return unpackRefuse(unpack, "%s is encrypted: zip it again without a password", entry.name);
        if (folder) {
            if (unpackFolder(unpack, entry.name) != 0)
                return -1;
            continue;
        }
        if (entry.method != 0 && entry.method != 8)
            return unpackRefuse(unpack, "%s is compressed with method %u, which the grader does not read: zip it "
                                        "again with ordinary (deflate) compression", entry.name, entry.method);
        if (entry.size > unpack->limits->fileBytes)
            return unpackRefuse(unpack, "%s is larger than %llu MiB", entry.name,
                                (unsigned long long)(unpack->limits->fileBytes >> 20));
        if (unpackFileBegin(unpack, entry.name) != 0)
            return -1;
        int failed = unpackFileData(unpack, data, size, &entry);
        if (unpackFileEnd(unpack) != 0 || failed)
            return -1;
    }
    return 0;
}

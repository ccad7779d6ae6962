/*
 * zipfolder.c - writes a folder's files into a zip archive, as the platform
 * packages need it: with the files at the archive's root, each with its Unix
 * permissions (so that Gradescope's run_autograder stays executable), in
 * sorted order and with a fixed date (so that the same folder always gives
 * the same bytes). Entries are stored, not compressed: the packages are
 * small, and any unzip reads them. No zip program is needed on the machine.
 *
 *   zipfolder OUT.zip FOLDER
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "intake/crc32.h"
#include "core/files.h"
#include "core/memory.h"
#include "core/paths.h"

#define DOS_DATE ((0 << 9) | (1 << 5) | 1) /* 1980-01-01, the earliest a zip can say */
#define MADE_BY_UNIX ((3 << 8) | 20)
#define FILE_LIMIT (64u << 20)

typedef struct {
    char *name;          /* inside the archive: "raycaster/Makefile", "raycaster/grader/" */
    uint32_t mode, crc, size, offset;
} Member;

typedef struct {
    Member *members;
    int count, capacity;
    FILE *out;
    uint32_t written;
} Zip;

static void put16(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}

static void put32(unsigned char *p, uint32_t v)
{
    put16(p, v & 0xffff);
    put16(p + 2, v >> 16);
}

static int emit(Zip *zip, const void *bytes, size_t count)
{
    if (fwrite(bytes, 1, count, zip->out) != count)
        return -1;
    zip->written += (uint32_t)count;
    return 0;
}

static int byName(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Writes a local header and the data of one member; returns 0, or -1 with a message printed. */
static int addMember(Zip *zip, const char *name, uint32_t mode, const char *data, uint32_t size)
{
    if (zip->count == zip->capacity) {
        zip->capacity = GROW_CAPACITY(zip->capacity, 128);
        zip->members = reallocate(zip->members, (size_t)zip->capacity, sizeof *zip->members);
    }
    Member *member = &zip->members[zip->count++];
    member->name = copyText(name);
    member->mode = mode;
    member->size = size;
    member->crc = crc32Update(0, data, size);
    member->offset = zip->written;
    unsigned char header[30] = {0};
    put32(header, 0x04034b50u);
    put16(header + 4, 20);
    put16(header + 12, DOS_DATE);
    put32(header + 14, member->crc);
    put32(header + 18, size);
    put32(header + 22, size);
    put16(header + 26, (uint32_t)strlen(name));
    if (emit(zip, header, sizeof header) != 0 || emit(zip, name, strlen(name)) != 0 || emit(zip, data, size) != 0) {
        fprintf(stderr, "zipfolder: cannot write: %s\n", strerror(errno));
        return -1;
    }
    return 0;
}

/* Adds everything under folder/relative (relative is "" at the top), sorted by name. */
static int addTree(Zip *zip, const char *folder, const char *relative)
{
    char path[PATH_LIMIT];
    DIR *dir = formatPath(path, sizeof path, "%s%s%s", folder, relative[0] ? "/" : "", relative) == 0 ? opendir(path) : NULL;
    if (!dir) {
        fprintf(stderr, "zipfolder: %s: %s\n", path, strerror(errno));
        return -1;
    }
    char **names = NULL;
    int count = 0, capacity = 0;
    struct dirent *item;
    while ((item = readdir(dir)) != NULL) {
        if (strcmp(item->d_name, ".") == 0 || strcmp(item->d_name, "..") == 0)
            continue;
        if (count == capacity)
            names = reallocate(names, (size_t)(capacity = GROW_CAPACITY(capacity, 32)), sizeof *names);
        names[count++] = copyText(item->d_name);
    }
    closedir(dir);
    qsort(names, (size_t)count, sizeof *names, byName);
    int failed = 0;
    for (int i = 0; i < count && !failed; i++) {
        char inner[PATH_LIMIT], full[PATH_LIMIT], entry[PATH_LIMIT];
        if (formatPath(inner, sizeof inner, "%s%s%s", relative, relative[0] ? "/" : "", names[i]) != 0 ||
            joinPath(full, sizeof full, folder, inner) != 0 || formatPath(entry, sizeof entry, "%s/", inner) != 0) {
            fprintf(stderr, "zipfolder: %s/%s/%s: the path is longer than %d characters\n", folder, relative, names[i],
                    PATH_LIMIT - 1);
            failed = 1;
            break;
        }
        struct stat status;
        if (lstat(full, &status) != 0 || (!S_ISREG(status.st_mode) && !S_ISDIR(status.st_mode))) {
            fprintf(stderr, "zipfolder: %s: not a plain file or folder (links are not packed)\n", full);
            failed = 1;
        } else if (S_ISDIR(status.st_mode)) {
            failed = addMember(zip, entry, S_IFDIR | (status.st_mode & 0777), "", 0) != 0 ||
                     addTree(zip, folder, inner) != 0;
        } else {
            size_t length = 0;
            char *data = readWholeFile(full, FILE_LIMIT, &length);
            if (!data) {
                fprintf(stderr, "zipfolder: %s: cannot read it (or it is over %u MiB)\n", full, FILE_LIMIT >> 20);
                failed = 1;
            } else {
                failed = addMember(zip, inner, S_IFREG | (status.st_mode & 0777), data, (uint32_t)length) != 0;
            }
            free(data);
        }
    }
    for (int i = 0; i < count; i++)
        free(names[i]);
    free(names);
    return failed ? -1 : 0;
}

/* The central directory and its end record. */
static int finish(Zip *zip)
{
    uint32_t start = zip->written;
    for (int i = 0; i < zip->count; i++) {
        const Member *member = &zip->members[i];
        unsigned char header[46] = {0};
        put32(header, 0x02014b50u);
        put16(header + 4, MADE_BY_UNIX);
        put16(header + 6, 20);
        put16(header + 14, DOS_DATE);
        put32(header + 16, member->crc);
        put32(header + 20, member->size);
        put32(header + 24, member->size);
        put16(header + 28, (uint32_t)strlen(member->name));
        /* The Unix mode in the high half; MS-DOS's folder bit in the low one. */
        put32(header + 38, member->mode << 16 | (S_ISDIR(member->mode) ? 0x10 : 0));
        put32(header + 42, member->offset);
        if (emit(zip, header, sizeof header) != 0 || emit(zip, member->name, strlen(member->name)) != 0)
            return -1;
    }
    unsigned char end[22] = {0};
    put32(end, 0x06054b50u);
    put16(end + 8, (uint32_t)zip->count);
    put16(end + 10, (uint32_t)zip->count);
    put32(end + 12, zip->written - start);
    put32(end + 16, start);
    return emit(zip, end, sizeof end);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: zipfolder OUT.zip FOLDER\n");
        return 2;
    }
    char partial[PATH_LIMIT];
    Zip zip = {0};
    zip.out = formatPath(partial, sizeof partial, "%s.partial", argv[1]) == 0 ? fopen(partial, "wb") : NULL;
    if (!zip.out) {
        fprintf(stderr, "zipfolder: cannot write %s: %s\n", partial, strerror(errno));
        return 1;
    }
    int failed = addTree(&zip, argv[2], "") != 0 || zip.count > 0xffff || finish(&zip) != 0;
    failed |= fclose(zip.out) != 0;
    if (!failed && rename(partial, argv[1]) != 0)
        failed = 1;
    if (failed) {
        remove(partial);
        fprintf(stderr, "zipfolder: could not write %s\n", argv[1]);
        return 1;
    }
    for (int i = 0; i < zip.count; i++)
        free(zip.members[i].name);
    free(zip.members);
    return 0;
}

/*
 * unpack.h - where the archive readers (zip, tar) put what they read: a
 * folder they can only add to, with every rule an untrusted archive must
 * keep. A name is refused if it is absolute, climbs out with "..", or holds
 * control characters; links and special files are refused by the readers; a
 * name that comes twice, too many entries, a file too large or too much in
 * all stop the unpacking with a message that says which rule was broken.
 * Nothing is ever written outside the folder: every path is opened one
 * component at a time from the folder, never following a link.
 */
#ifndef GRADER_UNPACK_H
#define GRADER_UNPACK_H

#include <stddef.h>
#include <stdint.h>

/* The longest name inside an archive, its NUL included: a longer one is refused as too long. */
#define ARCHIVE_NAME_LIMIT 1024

typedef struct {
    uint64_t totalBytes;   /* all files together */
    uint64_t fileBytes;    /* any one file */
    long entries;          /* files and folders */
} UnpackLimits;

typedef struct {
    int rootFd;            /* the destination folder */
    const UnpackLimits *limits;
    uint64_t total, fileSize;
    long entries;
    int fileFd;            /* the file being written, or -1 */
    char current[ARCHIVE_NAME_LIMIT]; /* its name, for messages */
    char message[600];     /* why unpacking stopped */
} Unpack;

/* Each returns 0, or -1 with unpack->message set (the unpacking must stop). */
int unpackFolder(Unpack *unpack, const char *name);
int unpackFileBegin(Unpack *unpack, const char *name);
int unpackFileWrite(Unpack *unpack, const void *bytes, size_t count);
int unpackFileEnd(Unpack *unpack);

/* Stops with a message (the first one given: a later one, from the cleanup, is dropped); returns -1. */
int unpackRefuse(Unpack *unpack, const char *format, ...) __attribute__((format(printf, 2, 3)));

/* The readers: each reads a whole archive in memory into unpack. Return 0, or -1 with the message set. */
int readZipArchive(Unpack *unpack, const unsigned char *data, size_t size);
int readTarArchive(Unpack *unpack, const unsigned char *data, size_t size);
int readGzipTarArchive(Unpack *unpack, const unsigned char *data, size_t size);

#endif

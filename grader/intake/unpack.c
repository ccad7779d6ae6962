/*
 * unpack.c - the rules of unpack.h: safe names, limits, writing from a
 * folder descriptor with openat and O_NOFOLLOW.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "core/text_buffer.h"
#include "intake/unpack.h"

#define MAX_DEPTH 32

int unpackRefuse(Unpack *unpack, const char *format, ...)
{
    /* The first reason is the real one: the cleanup after it (a file cut off, say) must not hide it. */
    if (unpack->message[0])
        return -1;
    va_list arguments;
    va_start(arguments, format);
    formatTextV(unpack->message, sizeof unpack->message, format, arguments);
    va_end(arguments);
    return -1;
}

/* The name for messages: printable, and short. */
static const char *shown(const char *name, char *buffer, size_t size)
{
    size_t at = 0;
    for (const char *c = name; *c && at + 1 < size; c++)
        buffer[at++] = (unsigned char)*c < 0x20 || *c == 0x7f ? '?' : *c;
    buffer[at] = '\0';
    return buffer;
}

/*
 * Splits name into its components (into parts, NUL-separated in copy), after
 * the checks every name must pass. A backslash counts as a separator, as
 * some Windows tools write them. Returns the number of parts, or -1.
 */
static int splitName(Unpack *unpack, const char *name, char *copy, size_t copySize, char **parts)
{
    char printable[200];
    size_t length = strlen(name);
    if (length == 0 || length >= copySize)
        return unpackRefuse(unpack, "it holds a name that is empty or too long");
    memcpy(copy, name, length + 1);
    for (char *c = copy; *c; c++) {
        if ((unsigned char)*c < 0x20 || *c == 0x7f)
            return unpackRefuse(unpack, "it holds a name with control characters (%s)",
                                shown(name, printable, sizeof printable));
        if (*c == '\\')
            *c = '/';
    }
    if (copy[0] == '/' || (((copy[0] | 0x20) >= 'a' && (copy[0] | 0x20) <= 'z') && copy[1] == ':'))
        return unpackRefuse(unpack, "it holds an absolute path (%s), which would unpack outside its folder",
                            shown(name, printable, sizeof printable));
    int count = 0;
    for (char *part = strtok(copy, "/"); part; part = strtok(NULL, "/")) {
        if (strcmp(part, ".") == 0)
            continue;
        if (strcmp(part, "..") == 0)
            return unpackRefuse(unpack, "it holds a path that climbs out of its folder with .. (%s)",
                                shown(name, printable, sizeof printable));
        if (count == MAX_DEPTH)
            return unpackRefuse(unpack, "it holds a path more than %d folders deep", MAX_DEPTH);
        parts[count++] = part;
    }
    if (count == 0)
        return unpackRefuse(unpack, "it holds an entry with no name (%s)", shown(name, printable, sizeof printable));
    return count;
}

static int countEntry(Unpack *unpack)
{
    if (++unpack->entries > unpack->limits->entries)
        return unpackRefuse(unpack, "it holds more than %ld files and folders", unpack->limits->entries);
    return 0;
}

/* Opens (making it if need be) folder part under parent, never through a link; returns its descriptor or -1. */
static int openFolder(Unpack *unpack, int parent, const char *part)
{
    if (mkdirat(parent, part, 0755) != 0 && errno != EEXIST)
        return unpackRefuse(unpack, "cannot make the folder %s: %s", part, strerror(errno));
    int fd = openat(parent, part, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return unpackRefuse(unpack, "%s is both a file and a folder in it", part);
    return fd;
}

/* Opens the folders of parts[0..count-2]; returns the descriptor of the last (the caller closes it), or -1. */
static int openParents(Unpack *unpack, char **parts, int count)
{
    int fd = dup(unpack->rootFd);
    for (int i = 0; fd >= 0 && i < count - 1; i++) {
        int next = openFolder(unpack, fd, parts[i]);
        close(fd);
        fd = next;
    }
    return fd;
}

int unpackFolder(Unpack *unpack, const char *name)
{
    char copy[ARCHIVE_NAME_LIMIT], *parts[MAX_DEPTH];
    int count = splitName(unpack, name, copy, sizeof copy, parts);
    if (count < 0 || countEntry(unpack) != 0)
        return -1;
    int parent = openParents(unpack, parts, count);
    if (parent < 0)
        return -1;
    int fd = openFolder(unpack, parent, parts[count - 1]);
    close(parent);
    if (fd < 0)
        return -1;
    close(fd);
    return 0;
}

int unpackFileBegin(Unpack *unpack, const char *name)
{
    char copy[ARCHIVE_NAME_LIMIT], *parts[MAX_DEPTH], printable[200];
    int count = splitName(unpack, name, copy, sizeof copy, parts);
    if (count < 0 || countEntry(unpack) != 0)
        return -1;
    int parent = openParents(unpack, parts, count);
    if (parent < 0)
        return -1;
    unpack->fileFd = openat(parent, parts[count - 1], O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    int failure = errno;
    close(parent);
    if (unpack->fileFd < 0)
        return unpackRefuse(unpack, failure == EEXIST ? "it holds %s twice" : "cannot write %s",
                            shown(name, printable, sizeof printable));
    unpack->fileSize = 0;
    formatText(unpack->current, sizeof unpack->current, "%s", shown(name, printable, sizeof printable));
    return 0;
}

int unpackFileWrite(Unpack *unpack, const void *bytes, size_t count)
{
    const UnpackLimits *limits = unpack->limits;
    if (unpack->fileSize + count > limits->fileBytes)
        return unpackRefuse(unpack, "%s is larger than %llu MiB", unpack->current,
                            (unsigned long long)(limits->fileBytes >> 20));
    if (unpack->total + count > limits->totalBytes)
        return unpackRefuse(unpack, "it unpacks to more than %llu MiB (a zip bomb?)",
                            (unsigned long long)(limits->totalBytes >> 20));
    unpack->fileSize += count;
    unpack->total += count;
    const char *at = bytes;
    while (count) {
        ssize_t wrote = write(unpack->fileFd, at, count);
        if (wrote < 0 && errno == EINTR)
            continue;
        if (wrote <= 0)
            return unpackRefuse(unpack, "cannot write %s: %s", unpack->current, strerror(errno));
        at += wrote;
        count -= (size_t)wrote;
    }
    return 0;
}

int unpackFileEnd(Unpack *unpack)
{
    int failed = unpack->fileFd >= 0 && close(unpack->fileFd) != 0;
    unpack->fileFd = -1;
    return failed ? unpackRefuse(unpack, "cannot write %s", unpack->current) : 0;
}

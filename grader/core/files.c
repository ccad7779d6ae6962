/*
 * files.c - atomic writes, whole-file reads, nested directories.
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "core/files.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"

int writeFileAtomically(const char *path, const char *data, size_t length)
{
    char temporary[PATH_LIMIT];
    if (formatPath(temporary, sizeof temporary, "%s.partial-%ld", path, (long)getpid()) < 0) {
        errno = ENAMETOOLONG;
        return -1;
    }
    int fd = open(temporary, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return -1;
    size_t written = 0;
    while (written < length) {
        ssize_t wrote = write(fd, data + written, length - written);
        if (wrote < 0 && errno == EINTR)
            continue;
        if (wrote <= 0)
            break;
        written += (size_t)wrote;
    }
    int saved = errno;
    if (close(fd) != 0 && written == length)
        saved = errno, written = 0;
    if (written != length || rename(temporary, path) != 0) {
        if (written == length)
            saved = errno;
        unlink(temporary);
        errno = saved;
        return -1;
    }
    return 0;
}

/* Reads what is left of file, up to limit bytes, and closes it; NULL if it holds more or a read fails. */
static char *readToEnd(FILE *file, size_t limit, size_t *length)
{
    char *data = allocate(limit + 1);
    size_t got = fread(data, 1, limit, file);
    int failed = ferror(file) || fgetc(file) != EOF;

    fclose(file);
    if (failed) {
        free(data);
        return NULL;
    }
    data[got] = '\0';
    if (length)
        *length = got;
    return data;
}

char *readWholeFile(const char *path, size_t limit, size_t *length)
{
    /* Only a regular file is read: a FIFO or a device a student named linalg.c would block or worse. */
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    struct stat status;
    if (fd >= 0 && (fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))) {
        close(fd);
        errno = EINVAL;
        return NULL;
    }
    FILE *file = fd >= 0 ? fdopen(fd, "rb") : NULL;
    if (!file) {
        if (fd >= 0)
            close(fd);
        return NULL;
    }
    return readToEnd(file, limit, length);
}

char *readInstructorInput(const char *path, size_t limit, size_t *length)
{
    FILE *file = fopen(path, "rb");
    return file ? readToEnd(file, limit, length) : NULL;
}

int makeDirectories(const char *path)
{
    char partial[PATH_LIMIT];
    if (formatPath(partial, sizeof partial, "%s", path) < 0) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (char *slash = partial + 1; *slash; slash++) {
        if (*slash != '/')
            continue;
        *slash = '\0';
        if (mkdir(partial, 0755) != 0 && errno != EEXIST)
            return -1;
        *slash = '/';
    }
    if (mkdir(partial, 0755) != 0 && errno != EEXIST)
        return -1;
    struct stat status;
    if (stat(partial, &status) != 0 || !S_ISDIR(status.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

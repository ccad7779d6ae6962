/*
 * paths.c - building paths that fit, and the running program's directory.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "core/paths.h"
#include "core/text_buffer.h"

int formatPath(char *out, size_t size, const char *format, ...)
{
    va_list arguments;
    va_start(arguments, format);
    int written = formatTextV(out, size, format, arguments);
    va_end(arguments);
    if (written >= 0)
        return 0;
    if (size)
        out[0] = '\0';
    errno = ENAMETOOLONG;
    return -1;
}

int joinPath(char *out, size_t size, const char *folder, const char *name)
{
    return formatPath(out, size, "%s/%s", folder, name);
}

int checkPathRoom(const char *path, size_t more, char *error, size_t errorSize)
{
    size_t length = strlen(path);
    if (length + more < PATH_LIMIT)
        return 0;
    /* The path's end says which it is; all of it would not be one line. */
    formatText(error, errorSize, "%s%s: the path is %zu characters, %s the grader's limit of %d",
               length > 60 ? "..." : "", length > 60 ? path + length - 60 : path, length,
               length < PATH_LIMIT ? "and with the names put below it more than" : "more than", PATH_LIMIT - 1);
    return -1;
}

int programDirectory(const char *argv0, char *dir, size_t size)
{
    char path[PATH_LIMIT];
    ssize_t length = readlink("/proc/self/exe", path, sizeof path - 1);
    if (length > 0) {
        path[length] = '\0';
    } else if (!argv0 || !realpath(argv0, path)) {
        return -1;
    }
    char *slash = strrchr(path, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    return formatPath(dir, size, "%s", path);
}

int isDirectory(const char *path)
{
    struct stat status;
    return stat(path, &status) == 0 && S_ISDIR(status.st_mode);
}

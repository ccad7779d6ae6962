/*
 * paths.c - the running program's directory.
 */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "core/paths.h"
#include "core/text_buffer.h"

int programDirectory(const char *argv0, char *dir, size_t size)
{
    char path[PATH_MAX];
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
    return formatText(dir, size, "%s", path) < 0 ? -1 : 0;
}

int isDirectory(const char *path)
{
    struct stat status;
    return stat(path, &status) == 0 && S_ISDIR(status.st_mode);
}

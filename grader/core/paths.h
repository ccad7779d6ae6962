/*
 * paths.h - the grader's one limit on paths, the one checked way to build
 * one, and finding the grader's own files from where its program is (so that
 * it runs from any working directory).
 *
 * A path that would not fit is refused with a message, never cut short: a
 * cut path names another file (a student's files silently "missing").
 */
#ifndef GRADER_PATHS_H
#define GRADER_PATHS_H

#include <stddef.h>

/* The longest path the grader handles, its NUL included: Linux's PATH_MAX, the longest the system opens. */
#define PATH_LIMIT 4096

/* Writes folder/name into out. Returns 0, or -1 with out "" and errno ENAMETOOLONG when it would not fit. */
int joinPath(char *out, size_t size, const char *folder, const char *name);

/* Writes a path from a printf format, as joinPath: 0, or -1 with out "" when it would not fit. */
int formatPath(char *out, size_t size, const char *format, ...) __attribute__((format(printf, 3, 4)));

/*
 * Takes a path and how many more characters will be put after it (a file's
 * name below a folder). Returns 0 when the longest of those fits in
 * PATH_LIMIT; else -1, with the one-line error for it written.
 */
int checkPathRoom(const char *path, size_t more, char *error, size_t errorSize);

/* Writes the directory holding the running program. Returns 0, or -1. */
int programDirectory(const char *argv0, char *dir, size_t size);

/* TRUE if path names an existing directory. */
int isDirectory(const char *path);

#endif

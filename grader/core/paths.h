/*
 * paths.h - finding the grader's own files from where its program is, so
 * that it runs from any working directory.
 */
#ifndef GRADER_PATHS_H
#define GRADER_PATHS_H

#include <stddef.h>

/* Writes the directory holding the running program. Returns 0, or -1. */
int programDirectory(const char *argv0, char *dir, size_t size);

/* TRUE if path names an existing directory. */
int isDirectory(const char *path);

#endif

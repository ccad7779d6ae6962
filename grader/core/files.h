/*
 * files.h - writing results so that a reader, or a run killed halfway, never
 * sees half a file: each file is written beside its final name and renamed
 * into place.
 */
#ifndef GRADER_FILES_H
#define GRADER_FILES_H

#include <stddef.h>

/* Writes data to path atomically. Returns 0, or -1 with errno set. */
int writeFileAtomically(const char *path, const char *data, size_t length);

/*
 * Reads a whole regular file (at most limit bytes) into a NUL-terminated
 * malloc'd buffer; NULL on failure, and for anything but a regular file
 * (a FIFO or device is never read: EINVAL).
 */
char *readWholeFile(const char *path, size_t limit, size_t *length);
/* The same for a file the instructor names on the command line (a seed file): a pipe such as
   <(echo 42) is read too, since no student chose it. */
char *readInstructorInput(const char *path, size_t limit, size_t *length);

/* Makes a directory and its parents; returns 0, or -1 with errno set. */
int makeDirectories(const char *path);

#endif

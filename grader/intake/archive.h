/*
 * archive.h - unpacking an archive that came from outside (a class download,
 * a student's upload) into a fresh folder: zip, .tar.gz (.tgz) or .tar.
 *
 * The grader reads archives itself (no unzip or tar needed), in a child
 * process with limits on time and file size that, where the kernel has
 * Landlock, can write nowhere but the destination folder; and it refuses,
 * with the reason, archives that climb out of their folder (../ or absolute
 * names), hold links or special files, or expand past the limits (a "zip
 * bomb"). See unpack.h for the rules.
 */
#ifndef GRADER_ARCHIVE_H
#define GRADER_ARCHIVE_H

#include <stddef.h>
#include "intake/unpack.h"

/* A class's download: many students, each with a few files. */
extern const UnpackLimits CLASS_ARCHIVE_LIMITS;
/* One student's upload. */
extern const UnpackLimits SUBMISSION_ARCHIVE_LIMITS;

/* TRUE when the file name ends as an archive the grader reads does: .zip, .tar.gz, .tgz or .tar. */
int isArchiveName(const char *name);

/*
 * Unpacks the archive at path into dest (made if need be; meant to be
 * empty). Returns 0, or -1 with one line in note saying why nothing should
 * be taken from it ("it holds a link (src/x)").
 */
int unpackArchive(const char *path, const char *dest, const UnpackLimits *limits, char *note, size_t noteSize);

#endif

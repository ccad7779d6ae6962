/*
 * legacy_names.h - names as valid UTF-8, whatever bytes they came in.
 *
 * Windows's zip tools write names in the machine's old code page (cp437
 * for most) and say so by leaving the zip's UTF-8 flag clear; unzipped by a
 * tool that keeps the bytes, such a name lands on disk as it is. macOS's and
 * Linux's tools write UTF-8 without setting the flag, so the flag alone
 * cannot tell: a name that is valid UTF-8 is taken as UTF-8, and any other
 * is read as cp437, in which every byte is a character. Every name a class
 * or an archive gives (a file unpacked, a submission's name and student in
 * marks.csv, on the class page and in the reports) goes through here first,
 * so that none of them holds a byte that is not UTF-8.
 */
#ifndef GRADER_LEGACY_NAMES_H
#define GRADER_LEGACY_NAMES_H

#include <stddef.h>

/*
 * Writes raw into out (size bytes, NUL included) as valid UTF-8: as it is
 * when it already is, else with each byte from 0x80 up read as cp437. A
 * name too long for out is cut at a whole character. Returns TRUE when a
 * byte was read as cp437.
 */
int nameAsUtf8(const char *raw, char *out, size_t size);

#endif

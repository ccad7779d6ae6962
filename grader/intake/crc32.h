/*
 * crc32.h - the CRC-32 that zip and gzip files keep of each file's bytes:
 * read, to tell a damaged archive; written, by the packages' zip writer.
 */
#ifndef GRADER_CRC32_H
#define GRADER_CRC32_H

#include <stddef.h>
#include <stdint.h>

/* Continues a CRC over more bytes; start with crc = 0. */
uint32_t crc32Update(uint32_t crc, const void *bytes, size_t count);

#endif

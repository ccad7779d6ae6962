/*
 * crc32.c - CRC-32 (polynomial 0xEDB88320, reflected), a table at a time.
 */
#include "intake/crc32.h"

uint32_t crc32Update(uint32_t crc, const void *bytes, size_t count)
{
    static uint32_t table[256];
    if (!table[1])
        for (uint32_t n = 0; n < 256; n++) {
            uint32_t c = n;
            for (int k = 0; k < 8; k++)
                c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            table[n] = c;
        }
    const unsigned char *p = bytes;
    crc = ~crc;
    while (count--)
        crc = table[(crc ^ *p++) & 0xff] ^ (crc >> 8);
    return ~crc;
}

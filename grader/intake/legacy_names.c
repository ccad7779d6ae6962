/*
 * legacy_names.c - the rule of legacy_names.h, with code page 437's upper
 * half as a table (its lower half is ASCII).
 */
#include <stdint.h>
#include <string.h>
#include "core/json.h"
#include "intake/legacy_names.h"

/* Code page 437's characters for the bytes 0x80 to 0xFF, as Unicode code points. */
static const uint16_t CP437_UPPER[128] = {
    0x00C7, 0x00FC, 0x00E9, 0x00E2, 0x00E4, 0x00E0, 0x00E5, 0x00E7, /* 0x80 */
    0x00EA, 0x00EB, 0x00E8, 0x00EF, 0x00EE, 0x00EC, 0x00C4, 0x00C5,
    0x00C9, 0x00E6, 0x00C6, 0x00F4, 0x00F6, 0x00F2, 0x00FB, 0x00F9, /* 0x90 */
    0x00FF, 0x00D6, 0x00DC, 0x00A2, 0x00A3, 0x00A5, 0x20A7, 0x0192,
    0x00E1, 0x00ED, 0x00F3, 0x00FA, 0x00F1, 0x00D1, 0x00AA, 0x00BA, /* 0xA0 */
    0x00BF, 0x2310, 0x00AC, 0x00BD, 0x00BC, 0x00A1, 0x00AB, 0x00BB,
    0x2591, 0x2592, 0x2593, 0x2502, 0x2524, 0x2561, 0x2562, 0x2556, /* 0xB0 */
    0x2555, 0x2563, 0x2551, 0x2557, 0x255D, 0x255C, 0x255B, 0x2510,
    0x2514, 0x2534, 0x252C, 0x251C, 0x2500, 0x253C, 0x255E, 0x255F, /* 0xC0 */
    0x255A, 0x2554, 0x2569, 0x2566, 0x2560, 0x2550, 0x256C, 0x2567,
    0x2568, 0x2564, 0x2565, 0x2559, 0x2558, 0x2552, 0x2553, 0x256B, /* 0xD0 */
    0x256A, 0x2518, 0x250C, 0x2588, 0x2584, 0x258C, 0x2590, 0x2580,
    0x03B1, 0x00DF, 0x0393, 0x03C0, 0x03A3, 0x03C3, 0x00B5, 0x03C4, /* 0xE0 */
    0x03A6, 0x0398, 0x03A9, 0x03B4, 0x221E, 0x03C6, 0x03B5, 0x2229,
    0x2261, 0x00B1, 0x2265, 0x2264, 0x2320, 0x2321, 0x00F7, 0x2248, /* 0xF0 */
    0x00B0, 0x2219, 0x00B7, 0x221A, 0x207F, 0x00B2, 0x25A0, 0x00A0,
};

/* TRUE when the whole of text is valid UTF-8. */
static int isUtf8(const unsigned char *text, size_t length)
{
    for (size_t i = 0; i < length;) {
        uint32_t codepoint;
        int size = decodeUtf8(text + i, length - i, &codepoint);
        if (size == 0)
            return 0;
        i += (size_t)size;
    }
    return 1;
}

/* Writes codepoint (below 0x10000) as UTF-8 at out; returns its length. */
static size_t encodeUtf8(uint32_t codepoint, char *out)
{
    if (codepoint < 0x80) {
        out[0] = (char)codepoint;
        return 1;
    }
    if (codepoint < 0x800) {
        out[0] = (char)(0xC0 | codepoint >> 6);
        out[1] = (char)(0x80 | (codepoint & 0x3F));
        return 2;
    }
    out[0] = (char)(0xE0 | codepoint >> 12);
    out[1] = (char)(0x80 | ((codepoint >> 6) & 0x3F));
    out[2] = (char)(0x80 | (codepoint & 0x3F));
    return 3;
}

int nameAsUtf8(const char *raw, char *out, size_t size)
{
    if (size == 0)
        return 0;
    const unsigned char *bytes = (const unsigned char *)raw;
    size_t length = strlen(raw);
    int legacy = !isUtf8(bytes, length);
    size_t at = 0;
    for (size_t i = 0; i < length;) {
        char character[4];
        size_t count;
        if (legacy) {
            count = encodeUtf8(bytes[i] < 0x80 ? bytes[i] : CP437_UPPER[bytes[i] - 0x80], character);
            i++;
        } else {
            uint32_t codepoint;
            count = (size_t)decodeUtf8(bytes + i, length - i, &codepoint);
            memcpy(character, raw + i, count);
            i += count;
        }
        if (at + count >= size)
            break;
        memcpy(out + at, character, count);
        at += count;
    }
    out[at] = '\0';
    return legacy;
}

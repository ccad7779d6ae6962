/*
 * json.c - JSON strings and numbers, and terminal-safe text.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>
#include "core/json.h"

int decodeUtf8(const unsigned char *text, size_t available, uint32_t *codepoint)
{
    unsigned char first = text[0];
    int length = first < 0x80 ? 1 : (first & 0xE0) == 0xC0 ? 2 : (first & 0xF0) == 0xE0 ? 3
               : (first & 0xF8) == 0xF0 ? 4 : 0;
    if (length == 0 || (size_t)length > available)
        return 0;
    uint32_t value = length == 1 ? first : first & (0x7F >> length);
    for (int i = 1; i < length; i++) {
        if ((text[i] & 0xC0) != 0x80)
            return 0;
        value = (value << 6) | (text[i] & 0x3F);
    }
    static const uint32_t smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (value < smallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
        return 0;
    *codepoint = value;
    return length;
}

void jsonString(Text *out, const char *value)
{
    const unsigned char *text = (const unsigned char *)(value ? value : "");
    size_t length = strlen((const char *)text);
    textAppend(out, "\"");
    for (size_t i = 0; i < length;) {
        uint32_t codepoint;
        int size = decodeUtf8(text + i, length - i, &codepoint);
        if (size == 0) {
            textAppend(out, "\\ufffd");
            i++;
            continue;
        }
        if (codepoint == '"' || codepoint == '\\')
            textPrintf(out, "\\%c", (char)codepoint);
        else if (codepoint == '\n')
            textAppend(out, "\\n");
        else if (codepoint == '\t')
            textAppend(out, "\\t");
        else if (codepoint < 0x20 || codepoint == 0x7F || codepoint == 0x2028 || codepoint == 0x2029)
            textPrintf(out, "\\u%04x", (unsigned)codepoint);
        else
            textAppendBytes(out, (const char *)text + i, (size_t)size);
        i += (size_t)size;
    }
    textAppend(out, "\"");
}

void jsonNumber(Text *out, double value)
{
    if (!isfinite(value))
        textAppend(out, "null");
    else if (value == floor(value) && fabs(value) < 1e15)
        textPrintf(out, "%.0f", value);
    else
        textPrintf(out, "%.10g", value);
}

static int isHiddenControl(uint32_t codepoint)
{
    return (codepoint >= 0x80 && codepoint < 0xA0) || (codepoint >= 0x200B && codepoint <= 0x200F) ||
           (codepoint >= 0x202A && codepoint <= 0x202E) || (codepoint >= 0x2066 && codepoint <= 0x2069) ||
           codepoint == 0xFEFF;
}

void appendSafeText(Text *out, const char *value, size_t length)
{
    const unsigned char *text = (const unsigned char *)value;
    for (size_t i = 0; i < length;) {
        uint32_t codepoint;
        int size = decodeUtf8(text + i, length - i, &codepoint);
        if (size == 0) {
            textPrintf(out, "\\x%02x", text[i]);
            i++;
        } else if ((codepoint < 0x20 && codepoint != '\n' && codepoint != '\t') || codepoint == 0x7F) {
            textPrintf(out, "\\x%02x", (unsigned)codepoint);
            i++;
        } else if (isHiddenControl(codepoint)) {
            textPrintf(out, "\\u{%04x}", (unsigned)codepoint);
            i += (size_t)size;
        } else {
            textAppendBytes(out, (const char *)text + i, (size_t)size);
            i += (size_t)size;
        }
    }
}

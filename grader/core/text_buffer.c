/*
 * text_buffer.c - the growable buffer and bounded formatting of text_buffer.h.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/memory.h"
#include "core/text_buffer.h"

static void reserve(Text *text, size_t more)
{
    if (text->length + more + 1 <= text->capacity)
        return;
    size_t capacity = text->capacity ? text->capacity : 256;
    while (capacity < text->length + more + 1)
        capacity *= 2;
    text->data = reallocate(text->data, capacity, 1);
    text->capacity = capacity;
}

void textAppendBytes(Text *text, const char *bytes, size_t count)
{
    reserve(text, count);
    memcpy(text->data + text->length, bytes, count);
    text->length += count;
    text->data[text->length] = '\0';
}

void textAppend(Text *text, const char *string)
{
    textAppendBytes(text, string, strlen(string));
}

void textPrintf(Text *text, const char *format, ...)
{
    va_list arguments;
    va_start(arguments, format);
    va_list copy;
    va_copy(copy, arguments);
    int needed = vsnprintf(NULL, 0, format, copy);
    va_end(copy);
    if (needed > 0) {
        reserve(text, (size_t)needed);
        vsnprintf(text->data + text->length, (size_t)needed + 1, format, arguments);
        text->length += (size_t)needed;
    } else {
        reserve(text, 0);
        text->data[text->length] = '\0';
    }
    va_end(arguments);
}

void textAppendCsvField(Text *text, const char *value)
{
    /* A name a student chose ("=HYPERLINK(...)") must read as text, not run (OWASP's rule for CSV injection). */
    const char *neutralised = value[0] && strchr("=+-@\t\r", value[0]) ? "'" : "";
    if (!strpbrk(value, ",\"\r\n")) {
        textAppend(text, neutralised);
        textAppend(text, value);
        return;
    }
    textAppend(text, "\"");
    textAppend(text, neutralised);
    for (const char *c = value; *c; c++)
        textAppendBytes(text, *c == '"' ? "\"\"" : c, *c == '"' ? 2 : 1);
    textAppend(text, "\"");
}

size_t bidiControlLength(const char *bytes, size_t length, unsigned *code)
{
    const unsigned char *b = (const unsigned char *)bytes;
    if (length >= 2 && b[0] == 0xD8 && b[1] == 0x9C) {
        *code = 0x061C;
        return 2;
    }
    if (length < 3 || b[0] != 0xE2 || (b[1] != 0x80 && b[1] != 0x81) || b[2] < 0x80 || b[2] > 0xBF)
        return 0;
    *code = 0x2000u | (unsigned)(b[1] & 0x3F) << 6 | (b[2] & 0x3F);
    int bidi = *code == 0x200E || *code == 0x200F || (*code >= 0x202A && *code <= 0x202E) ||
               (*code >= 0x2066 && *code <= 0x2069);
    return bidi ? 3 : 0;
}

void textAppendVisible(Text *text, const char *value)
{
    size_t length = strlen(value);
    for (size_t i = 0; i < length;) {
        unsigned char c = (unsigned char)value[i];
        unsigned code;
        size_t bidi = bidiControlLength(value + i, length - i, &code);
        if (bidi) {
            textPrintf(text, "[U+%04X]", code);
            i += bidi;
            continue;
        }
        if ((c < 0x20 && c != '\t') || c == 0x7F)
            textPrintf(text, "\\x%02x", c);
        else
            textAppendBytes(text, value + i, 1);
        i++;
    }
}

void textFree(Text *text)
{
    free(text->data);
    text->data = NULL;
    text->length = text->capacity = 0;
}

int formatTextV(char *out, size_t size, const char *format, va_list arguments)
{
    if (size == 0)
        return -1;
    int needed = vsnprintf(out, size, format, arguments);
    return needed < 0 || (size_t)needed >= size ? -1 : needed;
}

int formatText(char *out, size_t size, const char *format, ...)
{
    va_list arguments;
    va_start(arguments, format);
    int written = formatTextV(out, size, format, arguments);
    va_end(arguments);
    return written;
}

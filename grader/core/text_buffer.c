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

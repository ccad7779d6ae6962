/*
 * metadata.c - the YAML of metadata.h, read with a cursor over the whole
 * file: a line is its indentation, an optional "- " (a list item), a key and
 * its value; quoted scalars are read to their closing quote, wherever it is.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "core/memory.h"
#include "core/text_buffer.h"
#include "intake/metadata.h"

#define METADATA_LIMIT (16u << 20)

typedef struct {
    char *data;
    size_t size, at;
} Out;

static void put(Out *out, unsigned char c)
{
    if (out->at + 1 < out->size)
        out->data[out->at++] = (char)c;
}

/* A code point as UTF-8 (an invalid one as U+FFFD). */
static void putCodePoint(Out *out, uint32_t code)
{
    if (code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        code = 0xFFFD;
    if (code < 0x80) {
        put(out, (unsigned char)code);
    } else if (code < 0x800) {
        put(out, (unsigned char)(0xC0 | code >> 6));
        put(out, (unsigned char)(0x80 | (code & 0x3F)));
    } else if (code < 0x10000) {
        put(out, (unsigned char)(0xE0 | code >> 12));
        put(out, (unsigned char)(0x80 | ((code >> 6) & 0x3F)));
        put(out, (unsigned char)(0x80 | (code & 0x3F)));
    } else {
        put(out, (unsigned char)(0xF0 | code >> 18));
        put(out, (unsigned char)(0x80 | ((code >> 12) & 0x3F)));
        put(out, (unsigned char)(0x80 | ((code >> 6) & 0x3F)));
        put(out, (unsigned char)(0x80 | (code & 0x3F)));
    }
}

/* Reads digits hex digits at *c (moving past them); returns the number, or -1. */
static long hexNumber(const char **c, int digits)
{
    long value = 0;
    for (int i = 0; i < digits; i++, (*c)++) {
        char d = **c;
        int v = d >= '0' && d <= '9' ? d - '0' : d >= 'a' && d <= 'f' ? d - 'a' + 10 : d >= 'A' && d <= 'F' ? d - 'A' + 10 : -1;
        if (v < 0)
            return -1;
        value = value * 16 + v;
    }
    return value;
}

/* A line break inside a quoted scalar folds to a space (an empty line to a break); leading spaces go. */
static const char *foldBreak(const char *c, Out *out)
{
    int breaks = 0;
    while (*c == '\n' || *c == '\r' || *c == ' ' || *c == '\t') {
        breaks += *c == '\n';
        c++;
    }
    if (breaks > 1)
        for (int i = 1; i < breaks; i++)
            put(out, '\n');
    else
        put(out, ' ');
    return c;
}

/* One escape of a "double-quoted" scalar, at c (after the backslash); returns what follows it. */
static const char *escape(const char *c, Out *out)
{
    static const char from[] = "0abtnvfre \"/\\N_LP\t", *to[] = {"\0", "\a", "\b", "\t", "\n", "\v", "\f", "\r",
        "\033", " ", "\"", "/", "\\", "\xc2\x85", "\xc2\xa0", "\xe2\x80\xa8", "\xe2\x80\xa9", "\t"};
    const char *known = *c ? strchr(from, *c) : NULL;
    if (known) {
        const char *bytes = to[known - from];
        for (; *bytes; bytes++)
            put(out, (unsigned char)*bytes);
        return c + 1;
    }
    int digits = *c == 'x' ? 2 : *c == 'u' ? 4 : *c == 'U' ? 8 : 0;
    if (digits) {
        const char *at = c + 1;
        long code = hexNumber(&at, digits);
        if (code >= 0) {
            putCodePoint(out, (uint32_t)code);
            return at;
        }
    }
    if (*c == '\n' || *c == '\r') { /* an escaped line break: the lines join with nothing between */
        while (*c == '\n' || *c == '\r' || *c == ' ' || *c == '\t')
            c++;
        return c;
    }
    put(out, '\\'); /* not YAML: kept as it is */
    return c;
}

/*
 * A scalar at c: quoted (to its closing quote, over lines if need be), or
 * plain (to the end of the line; as a key, to ": "). Writes it into out;
 * returns what follows it.
 */
static const char *scalar(const char *c, int isKey, char *text, size_t size)
{
    Out out = {text, size, 0};
    if (*c == '\'' || *c == '"') {
        char quote = *c++;
        while (*c && !(*c == quote && !(quote == '\'' && c[1] == '\''))) {
            if (quote == '\'' && *c == '\'')
                put(&out, '\''), c += 2;
            else if (quote == '"' && *c == '\\')
                c = escape(c + 1, &out);
            else if (*c == '\n' || *c == '\r')
                c = foldBreak(c, &out);
            else
                put(&out, (unsigned char)*c++);
        }
        c += *c ? 1 : 0;
    } else {
        const char *start = c, *end = c;
        while (*end && *end != '\n' && *end != '\r' && !(isKey && *end == ':' && end > start &&
                                                         (end[1] == ' ' || end[1] == '\n' || end[1] == '\0')) &&
               !(*end == '#' && end > start && end[-1] == ' '))
            end++;
        const char *last = end;
        while (last > start && (last[-1] == ' ' || last[-1] == '\t'))
            last--;
        for (const char *b = start; b < last; b++)
            put(&out, (unsigned char)*b);
        c = end;
    }
    text[out.at] = '\0';
    return c;
}

typedef struct {
    int indent, item, hasKey;
    char key[256], value[600];
} Line;

/* Reads the line at c into line; returns the start of the next. */
static const char *readLine(const char *c, Line *line)
{
    memset(line, 0, sizeof *line);
    const char *start = c;
    while (*c == ' ')
        c++;
    if (*c == '-' && (c[1] == ' ' || c[1] == '\n' || c[1] == '\0')) {
        line->item = 1;
        c++;
        while (*c == ' ')
            c++;
    }
    line->indent = (int)(c - start);
    if (*c && *c != '#' && *c != '\n' && *c != '\r') {
        const char *after = scalar(c, 1, line->key, sizeof line->key);
        if (*after == ':' && (after[1] == ' ' || after[1] == '\n' || after[1] == '\r' || after[1] == '\0')) {
            line->hasKey = 1;
            c = after + 1;
            while (*c == ' ' || *c == '\t')
                c++;
            if (*c && *c != '\n' && *c != '\r' && *c != '#')
                c = scalar(c, 0, line->value, sizeof line->value);
        } else {
            c = after;
        }
    }
    while (*c && *c != '\n')
        c++;
    return *c ? c + 1 : c;
}

static void appendListed(char *list, size_t size, const char *value)
{
    if (!value[0])
        return;
    size_t used = strlen(list);
    formatText(list + used, size - used, "%s%s", used ? "; " : "", value);
}

void readGradescopeMetadata(const char *path, Metadata *metadata)
{
    memset(metadata, 0, sizeof *metadata);
    char *text = readWholeFile(path, METADATA_LIMIT, NULL);
    int capacity = 0, level = -1, inSubmitters = 0;
    Submitters *current = NULL;
    Line line;
    for (const char *c = text; c && *c;) {
        c = readLine(c, &line);
        if (!line.hasKey)
            continue;
        if (line.indent == 0 && !line.item) { /* a folder */
            if (metadata->count == capacity) {
                capacity = GROW_CAPACITY(capacity, 64);
                metadata->items = reallocate(metadata->items, (size_t)capacity, sizeof *metadata->items);
            }
            current = &metadata->items[metadata->count++];
            memset(current, 0, sizeof *current);
            formatText(current->folder, sizeof current->folder, "%s", line.key);
            level = -1;
            inSubmitters = 0;
            continue;
        }
        if (!current)
            continue;
        if (!line.item && (level < 0 || line.indent <= level)) { /* a key of the folder's own */
            level = line.indent;
            inSubmitters = strcmp(line.key, ":submitters") == 0;
            continue;
        }
        if (inSubmitters && strcmp(line.key, ":sid") == 0)
            appendListed(current->ids, sizeof current->ids, line.value);
        else if (inSubmitters && strcmp(line.key, ":name") == 0)
            appendListed(current->names, sizeof current->names, line.value);
    }
    free(text);
}

const Submitters *findSubmitters(const Metadata *metadata, const char *folder)
{
    for (int i = 0; i < metadata->count; i++)
        if (strcmp(metadata->items[i].folder, folder) == 0)
            return &metadata->items[i];
    return NULL;
}

void freeMetadata(Metadata *metadata)
{
    free(metadata->items);
    memset(metadata, 0, sizeof *metadata);
}

/*
 * unstatic.c - the kit's build step that lets files written against the 2015
 * kit build as they are (see linkage.h for why).
 *
 *   unstatic SOURCE OUTPUT
 *
 * Writes SOURCE to OUTPUT with the `static` in front of the kit's functions
 * blanked, after a #line directive, so that the compiler's messages still
 * name SOURCE and its lines. Exit status 0, 2 for bad arguments, 1 when a
 * file cannot be read or written.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "linkage.h"

#define SOURCE_LIMIT (4L << 20)

/* Takes a path; returns its whole contents, NUL-terminated, with its length in *length, or NULL. */
static char *readWholeFile(const char *path, size_t *length)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return NULL;
    char *text = malloc(SOURCE_LIMIT + 1);
    size_t got = text ? fread(text, 1, SOURCE_LIMIT + 1, file) : 0;
    int failed = !text || ferror(file) || got > SOURCE_LIMIT;
    fclose(file);
    if (failed) {
        free(text);
        errno = got > SOURCE_LIMIT ? EFBIG : errno;
        return NULL;
    }
    text[got] = '\0';
    *length = got;
    return text;
}

/* Writes name as a C string literal's contents: backslashes and quotes escaped. */
static void writeEscaped(FILE *out, const char *name)
{
    for (const char *c = name; *c; c++) {
        if (*c == '\\' || *c == '"')
            fputc('\\', out);
        fputc(*c, out);
    }
}

int main(int argc, char **argv)
{
    if (argc != 3 || strcmp(argv[1], "--help") == 0) {
        fprintf(argc == 2 ? stdout : stderr, "usage: unstatic SOURCE OUTPUT\n");
        return argc == 2 ? 0 : 2;
    }
    size_t length = 0;
    char *text = readWholeFile(argv[1], &length);
    if (!text) {
        fprintf(stderr, "unstatic: cannot read %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    giveKitNamesExternalLinkage(text, length);
    FILE *out = fopen(argv[2], "wb");
    if (!out) {
        fprintf(stderr, "unstatic: cannot write %s: %s\n", argv[2], strerror(errno));
        free(text);
        return 1;
    }
    fputs("#line 1 \"", out);
    writeEscaped(out, argv[1]);
    fputs("\"\n", out);
    fwrite(text, 1, length, out);
    free(text);
    if (fclose(out) != 0) {
        fprintf(stderr, "unstatic: cannot write %s: %s\n", argv[2], strerror(errno));
        remove(argv[2]);
        return 1;
    }
    return 0;
}

/*
 * stubs.c - comparing a student's file with the skeleton's, code only.
 */
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "compile/stubs.h"

#define SOURCE_LIMIT (4 << 20)

/* Rewrites text in place without comments and white space (string and character literals kept whole). */
static size_t codeOnly(char *text, size_t length)
{
    size_t out = 0;
    for (size_t i = 0; i < length; i++) {
        char c = text[i];
        if (c == '/' && i + 1 < length && text[i + 1] == '*') {
            char *end = strstr(text + i + 2, "*/");
            i = end ? (size_t)(end - text) + 1 : length;
        } else if (c == '/' && i + 1 < length && text[i + 1] == '/') {
            while (i < length && text[i] != '\n')
                i++;
        } else if (c == '"' || c == '\'') {
            text[out++] = c;
            for (i++; i < length && text[i] != c; i++) {
                if (text[i] == '\\' && i + 1 < length)
                    text[out++] = text[i++];
                text[out++] = text[i];
            }
            if (i < length)
                text[out++] = c;
        } else if (c != ' ' && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') {
            text[out++] = c;
        }
    }
    return out;
}

int fileDiffersFromSkeleton(const char *path, const char *skeletonPath)
{
    size_t mineLength = 0, theirsLength = 0;
    char *mine = readWholeFile(path, SOURCE_LIMIT, &mineLength);
    char *theirs = readWholeFile(skeletonPath, SOURCE_LIMIT, &theirsLength);
    int differs = 0;
    if (mine && theirs) {
        mineLength = codeOnly(mine, mineLength);
        theirsLength = codeOnly(theirs, theirsLength);
        differs = mineLength != theirsLength || memcmp(mine, theirs, mineLength) != 0;
    }
    free(mine);
    free(theirs);
    return differs;
}

/*
 * includes.c - the include check: a file may include only the kit's headers
 * and the system's.
 *
 * The compiler writes every file it read into a dependency file (-MD); a
 * student file that included anything else (the reference solution, another
 * student's work, /etc/passwd) is refused, and its messages dropped, since
 * they could quote what it read. With Landlock the sandbox refuses such reads
 * too; this check holds on kernels without it.
 */
#define _GNU_SOURCE
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "compile/builder.h"
#include "core/paths.h"

/*
 * Reads the dependency file the compiler wrote and finds the first file it
 * included from outside the kit and the system headers. Returns TRUE and
 * writes it to offender when there is one.
 */
int findForbiddenInclude(const Builder *builder, const char *dependencies, char *offender,
                                size_t size)
{
    FILE *file = fopen(dependencies, "r");
    if (!file)
        return 0;
    char token[PATH_LIMIT];
    size_t length = 0;
    int seenTarget = 0, found = 0, c;
    while (!found && (c = fgetc(file)) != EOF) {
        int ends = c == ' ' || c == '\t' || c == '\n';
        if (c == '\\') {
            int next = fgetc(file);
            if (next == '\n')
                ends = 1;
            else if (next != EOF && length + 1 < sizeof token)
                token[length++] = (char)next;
            if (!ends)
                continue;
        } else if (!ends && length + 1 < sizeof token) {
            token[length++] = (char)c;
            continue;
        }
        token[length] = '\0';
        if (length && !seenTarget) {
            seenTarget = token[length - 1] == ':';
        } else if (length && strcmp(token, ":") != 0) {
            /* The compiler ran in the work folder: its relative paths are relative to that, not to us. */
            char absolute[PATH_LIMIT], resolved[PATH_LIMIT];
            if (token[0] == '/')
                formatPath(absolute, sizeof absolute, "%s", token);
            else
                joinPath(absolute, sizeof absolute, builder->build->workDir, token);
            if (realpath(absolute, resolved) && !readableByCompiler(builder, resolved)) {
                formatPath(offender, size, "%s", token);
                found = 1;
            }
        }
        length = 0;
    }
    fclose(file);
    return found;
}

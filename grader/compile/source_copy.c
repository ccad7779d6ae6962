/*
 * source_copy.c - copying a student's file into the work folder.
 *
 * Only a regular file no larger than the source limit is copied (never
 * through a symbolic link), and the copy is what is compiled: the kit's
 * functions a 2015 file declares static are made extern in it, with lines
 * and columns kept, so compiler messages still point into the student's file.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "compile/builder.h"
#include "core/memory.h"
#include "core/text_buffer.h"
#include "linkage.h"
#include "sandbox/landlock.h"

/*
 * Rewrites the copy of a student file so that the kit's functions it declares
 * static (as the 2015 headers had them) are extern, callable by the probes
 * (skeleton/tools/linkage.h). Lines and columns stay where they were, so
 * compiler messages still point into the student's file. Returns 0 or -1.
 */
static int giveCopyExternalLinkage(const char *path)
{
    FILE *file = fopen(path, "r+b");
    if (!file)
        return -1;
    char *text = NULL;
    long length = fseek(file, 0, SEEK_END) == 0 ? ftell(file) : -1;
    /* The copy is no larger than the source limit copySource checked. */
    if (length >= 0 && fseek(file, 0, SEEK_SET) == 0 && (text = allocate((size_t)length + 1)) != NULL &&
        fread(text, 1, (size_t)length, file) == (size_t)length) {

        text[length] = '\0';
        if (giveKitNamesExternalLinkage(text, (size_t)length) > 0 &&
            (fseek(file, 0, SEEK_SET) != 0 || fwrite(text, 1, (size_t)length, file) != (size_t)length))
            length = -1;
    } else {
        length = -1;
    }
    free(text);
    return fclose(file) != 0 || length < 0 ? -1 : 0;
}

/*
 * Copies the student's file into the work folder. Returns 0 when copied, 1 when
 * it is not there, -1 when it is refused (reason written).
 */
int copySource(const char *dir, StudentFileId file, const Builder *builder, char *reason,
                      size_t size)
{
    const char *name = STUDENT_FILE_NAMES[file];
    char from[PATH_LIMIT], to[PATH_LIMIT];
    if (joinPath(from, sizeof from, dir, name) != 0 || joinPath(to, sizeof to, builder->build->workDir, name) != 0) {
        checkPathRoom(from[0] ? builder->build->workDir : dir, strlen(name) + 1, reason, size);
        return -1;
    }
    struct stat status;
    if (lstat(from, &status) != 0)
        return 1;
    if (S_ISLNK(status.st_mode)) {
        formatText(reason, size, "%s is a symbolic link; submit the file itself", name);
        return -1;
    }
    if (!S_ISREG(status.st_mode)) {
        formatText(reason, size, "%s is not a regular file", name);
        return -1;
    }
    if (status.st_size > builder->options->sourceLimit) {
        formatText(reason, size, "%s is %lld bytes; the limit is %ld, so it was not compiled", name,
                 (long long)status.st_size, builder->options->sourceLimit);
        return -1;
    }
    int in = open(from, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    int out = in < 0 ? -1 : open(to, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    char buffer[65536];
    long total = 0;
    ssize_t got = 0;
    while (out >= 0 && (got = read(in, buffer, sizeof buffer)) > 0 && total <= builder->options->sourceLimit) {
        total += got;
        if (write(out, buffer, (size_t)got) != got) {
            got = -1;
            break;
        }
    }
    int failed = in < 0 || out < 0 || got < 0 || close(out) != 0;
    if (in >= 0)
        close(in);
    if (failed || total > builder->options->sourceLimit) {
        formatText(reason, size, "%s could not be read%s%s", name, failed ? ": " : " (it grew while copied)",
                 failed ? strerror(errno) : "");
        return -1;
    }
    /* Without Landlock the assembler's file directives are the one way round the include check. */
    if (!landlockAvailable()) {
        FILE *source = fopen(to, "rb");
        size_t length = source ? fread(buffer, 1, sizeof buffer - 1, source) : 0;
        if (source)
            fclose(source);
        buffer[length] = '\0';
        if (strstr(buffer, "incbin") || strstr(buffer, ".include")) {
            formatText(reason, size, "%s uses an assembler file directive, which the grader does not allow", name);
            return -1;
        }
    }
    if (giveCopyExternalLinkage(to) != 0) {
        formatText(reason, size, "%s could not be prepared for compiling: %s", name, strerror(errno));
        return -1;
    }
    return 0;
}

/*
 * outfolder.c - the names of outfolder.h, and OUT resolved (links and all)
 * against the class folder before anything is written.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "batch/outfolder.h"
#include "core/files.h"
#include "core/paths.h"
#include "core/text_buffer.h"
#include "intake/classlayout.h"
#include "similarity/similarity.h"

#define SUBMISSION_SUFFIX ".submission"

/* Every file a batch writes at the top of OUT. */
static const char *const OUTPUT_FILES[] = {MARKS_TABLE_FILE, SUMMARY_FILE, BATCH_INFO_FILE, CLASS_PAGE_FILE,
                                           SIMILARITY_PAGE_FILE, SIMILARITY_TABLE_FILE};

static int endsWith(const char *text, const char *end)
{
    size_t length = strlen(text), endLength = strlen(end);
    return length >= endLength && strcmp(text + length - endLength, end) == 0;
}

int reportFolderFor(const char *outDir, const char *name, char *folder, size_t size)
{
    /* One-to-one: a suffixed name ends in the suffix, so it is never another's unsuffixed name. */
    int suffixed = endsWith(name, SUBMISSION_SUFFIX);
    for (size_t i = 0; i < sizeof OUTPUT_FILES / sizeof OUTPUT_FILES[0]; i++)
        suffixed |= strcmp(name, OUTPUT_FILES[i]) == 0;
    return formatPath(folder, size, "%s/%s%s", outDir, name, suffixed ? SUBMISSION_SUFFIX : "") < 0 ? -1 : 0;
}

/* The path with every link resolved, for a folder that may not exist yet (its nearest existing one resolved). */
static int resolvePath(const char *path, char *resolved)
{
    char head[PATH_MAX], tail[PATH_MAX] = "";
    if (formatText(head, sizeof head, "%s", path) < 0)
        return -1;
    while (!realpath(head, resolved)) {
        char *slash = strrchr(head, '/');
        while (slash && slash > head && slash[1] == '\0') { /* a trailing slash */
            *slash = '\0';
            slash = strrchr(head, '/');
        }
        char rest[PATH_MAX];
        formatText(rest, sizeof rest, "%s%s%s", slash ? slash + 1 : head, tail[0] ? "/" : "", tail);
        formatText(tail, sizeof tail, "%s", rest);
        if (!slash)
            formatText(head, sizeof head, ".");
        else if (slash == head)
            formatText(head, sizeof head, "/");
        else
            *slash = '\0';
    }
    /* The part that does not exist yet, read as the kernel would once made: "." skipped, ".." one up. */
    for (char *part = strtok(tail, "/"); part; part = strtok(NULL, "/")) {
        if (strcmp(part, ".") == 0)
            continue;
        char *last = strrchr(resolved, '/');
        if (strcmp(part, "..") == 0)
            last == resolved ? (void)(resolved[1] = '\0') : (void)(*last = '\0');
        else if (formatText(resolved + strlen(resolved), PATH_MAX - strlen(resolved), "%s%s",
                            strcmp(resolved, "/") == 0 ? "" : "/", part) < 0)
            return -1;
    }
    return 0;
}

/* TRUE when inner is outer or inside it; *rest is then what is below outer ("" for outer itself). */
static int isWithin(const char *inner, const char *outer, const char **rest)
{
    size_t length = strlen(outer);
    if (strcmp(outer, "/") == 0)
        length = 0;
    if (strncmp(inner, outer, length) != 0 || (inner[length] != '/' && inner[length] != '\0'))
        return 0;
    *rest = inner[length] == '/' ? inner + length + 1 : inner + length;
    return 1;
}

/* TRUE for a folder OUT may be at the class's top: new, empty, or a batch's output (batch.txt with its mark). */
static int isFreeForOutput(const char *dir)
{
    DIR *folder = opendir(dir);
    if (!folder)
        return 1;
    struct dirent *item;
    int empty = 1;
    while (empty && (item = readdir(folder)) != NULL)
        empty = strcmp(item->d_name, ".") == 0 || strcmp(item->d_name, "..") == 0;
    closedir(folder);
    char marker[PATH_LIMIT];
    joinPath(marker, sizeof marker, dir, BATCH_INFO_FILE);
    char *text = empty ? NULL : readWholeFile(marker, 64u << 20, NULL);
    int output = text && strncmp(text, BATCH_INFO_MARK "\n", strlen(BATCH_INFO_MARK) + 1) == 0;
    free(text);
    return empty || output;
}

int checkOutFolder(const char *classPath, const char *outDir, char *error, size_t errorSize)
{
    char classReal[PATH_MAX], outReal[PATH_MAX];
    struct stat status;
    if (stat(classPath, &status) != 0 || !S_ISDIR(status.st_mode) || !realpath(classPath, classReal))
        return 0; /* an archive, or no class at all (which the batch then says) */
    if (resolvePath(outDir, outReal) != 0)
        return 0;
    const char *rest;
    if (isWithin(outReal, classReal, &rest) && !rest[0])
        formatText(error, errorSize, "--out %s is the class folder %s: the reports would overwrite the students' "
                   "files; give the batch a folder of its own", outDir, classPath);
    else if (isWithin(outReal, classReal, &rest) && strchr(rest, '/'))
        formatText(error, errorSize, "--out %s is inside the submission %.*s of %s: give the batch a folder of "
                   "its own", outDir, (int)strcspn(rest, "/"), rest, classPath);
    else if (isWithin(outReal, classReal, &rest) && !isFreeForOutput(outReal))
        formatText(error, errorSize, "--out %s is the submission %s of %s (it holds files, and no batch's): give "
                   "the batch a folder of its own", outDir, rest, classPath);
    else if (isWithin(classReal, outReal, &rest))
        formatText(error, errorSize, "the class folder %s is inside --out %s: the reports could land in it; give "
                   "the batch a folder of its own", classPath, outDir);
    else
        return 0;
    return 2;
}

/*
 * fingerprint.c - FNV-1a over the facts of fingerprint.h. Folders are hashed
 * file by file in name order, each file's name with its bytes, so that a
 * rebuilt probe or a changed kit header changes every fingerprint.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "batch/fingerprint.h"
#include "core/files.h"
#include "core/functions.h"
#include "core/paths.h"

#define FOLDER_DEPTH 3          /* the kit's engine/ and tools/ are one level down */
#define HASHED_FILE_LIMIT (64u << 20)

static uint64_t fnv(uint64_t hash, const void *data, size_t length)
{
    const unsigned char *bytes = data;
    for (size_t i = 0; i < length; i++)
        hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

static uint64_t fnvText(uint64_t hash, const char *text)
{
    return fnv(hash, text ? text : "", strlen(text ? text : "") + 1);
}

/* A file's kind and, for a regular file, its bytes; never opens anything else (a FIFO would block). */
static uint64_t hashFile(uint64_t hash, const char *path, int followLinks)
{
    struct stat status;
    int found = (followLinks ? stat(path, &status) : lstat(path, &status)) == 0;
    if (!found)
        return fnvText(hash, "absent");
    if (!S_ISREG(status.st_mode))
        return fnvText(hash, S_ISLNK(status.st_mode) ? "link" : S_ISDIR(status.st_mode) ? "folder" : "special");
    size_t length = 0;
    char *data = readWholeFile(path, HASHED_FILE_LIMIT, &length);
    hash = fnvText(hash, data ? "present" : "unreadable");
    if (data)
        hash = fnv(hash, data, length);
    free(data);
    return hash;
}

/* Every file in dir and below (to depth levels), by name. */
static uint64_t hashFolder(uint64_t hash, const char *dir, int depth)
{
    struct dirent **items = NULL;
    int count = dir ? scandir(dir, &items, NULL, alphasort) : -1;
    hash = fnvText(hash, count < 0 ? "no folder" : "folder");
    for (int i = 0; i < count; i++) {
        char path[PATH_LIMIT];
        struct stat status;
        const char *name = items[i]->d_name;
        if (name[0] != '.' && joinPath(path, sizeof path, dir, name) == 0 && lstat(path, &status) == 0) {
            hash = fnvText(hash, name);
            hash = S_ISDIR(status.st_mode) && depth > 0 ? hashFolder(hash, path, depth - 1) : hashFile(hash, path, 0);
        }
        free(items[i]);
    }
    free(items);
    return hash;
}

uint64_t fingerprintOfGrading(unsigned long long seed, const char *schemePath, int revealHidden, const CheckSet *set,
                              const GradeOptions *grade)
{
    char numbers[96];
    snprintf(numbers, sizeof numbers, "seed %llu stage %d parts %d", seed, grade->onlyStage,
             grade->parts ? grade->parts : PART_1);
    uint64_t hash = fnvText(1469598103934665603ull, numbers);
    hash = fnvText(hash, schemePath ? "scheme" : "default scheme");
    if (schemePath)
        hash = hashFile(hash, schemePath, 1);
    hash = fnvText(hash, revealHidden ? "reveal" : "hide");
    for (int i = 0; i < set->count; i++)
        hash = fnvText(hash, set->checks[i].id);
    hash = hashFile(hash, "/proc/self/exe", 1);
    hash = hashFolder(hash, grade->probeDir, 0);
    hash = hashFolder(hash, grade->build.skeletonLibDir, 0);
    return hashFolder(hash, grade->build.kitDir, FOLDER_DEPTH);
}

void fingerprintSubmission(uint64_t grading, const char *source, const char *studentId, const char *studentName,
                           const char *note, char out[17])
{
    uint64_t hash = fnvText(grading, studentId);
    hash = fnvText(hash, studentName);
    hash = fnvText(hash, note);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        char path[PATH_LIMIT];
        joinPath(path, sizeof path, source, STUDENT_FILE_NAMES[f]);
        hash = fnvText(hash, STUDENT_FILE_NAMES[f]);
        hash = hashFile(hash, path, 0);
    }
    snprintf(out, 17, "%016llx", (unsigned long long)hash);
}

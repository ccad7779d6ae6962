/*
 * similarity.c - the driver: read, fingerprint, score, write.
 */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "core/files.h"
#include "intake/locate.h"
#include "similarity/pairs.h"
#include "similarity/similarity.h"
#include "similarity/writers.h"
#include "core/memory.h"
#include "core/paths.h"

int parseSimilarityThreshold(const char *text, double *threshold)
{
    char *end;
    errno = 0;
    double value = strtod(text, &end);
    if (!text[0] || *end || errno || !(value >= 0 && value <= 1))
        return -1;
    *threshold = value;
    return 0;
}

int findSimilarities(const SimilaritySubmission *submissions, int count, const SimilarityOptions *options,
                     char *error, size_t errorSize)
{
    Corpus corpus;
    memset(&corpus, 0, sizeof corpus);
    corpus.sourceLimit = options->sourceLimit > 0 ? options->sourceLimit : 1 << 20;
    loadBaseCode(&corpus, options->kitDir);
    for (int i = 0; i < count; i++)
        addSubmission(&corpus, submissions[i].name, submissions[i].dir);
    PairTable table;
    scorePairs(&corpus, &table);
    int status = 0;
    if (makeDirectories(options->outDir) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", options->outDir, strerror(errno));
        status = -1;
    }
    char csv[PATH_LIMIT], html[PATH_LIMIT];
    joinPath(csv, sizeof csv, options->outDir, SIMILARITY_TABLE_FILE);
    joinPath(html, sizeof html, options->outDir, SIMILARITY_PAGE_FILE);
    if (status == 0)
        status = writeSimilarityCsv(&corpus, &table, csv, error, errorSize);
    if (status == 0)
        status = writeSimilarityHtml(&corpus, &table, options->threshold, html, error, errorSize);
    if (status == 0 && !options->quiet) {
        int above = 0;
        for (int i = 0; i < table.count; i++)
            above += table.pairs[i].score >= options->threshold;
        printf("Similarity: %d submission%s, %lld pair%s compared, %d at %.2f or more; wrote %s and %s\n", count,
               count == 1 ? "" : "s", table.comparedPairs, table.comparedPairs == 1 ? "" : "s", above,
               options->threshold, csv, html);
    }
    freePairTable(&table);
    freeCorpus(&corpus);
    return status;
}

typedef struct {
    SimilaritySubmission *items;
    int count, capacity;
} SubmissionList;

static void addToList(SubmissionList *list, const char *name, const char *dir)
{
    if (list->count == list->capacity) {
        list->capacity = GROW_CAPACITY(list->capacity, 64);
        list->items = reallocate(list->items, (size_t)list->capacity, sizeof *list->items);
    }
    list->items[list->count].name = copyText(name);
    list->items[list->count].dir = copyText(dir);
    list->count++;
}

static int byName(const void *a, const void *b)
{
    const SimilaritySubmission *x = a, *y = b;
    int d = strcmp(x->name, y->name);
    return d ? d : strcmp(x->dir, y->dir);
}

/* The submissions of a class folder: every folder in it that is not hidden, as --batch takes them. */
static int addClass(SubmissionList *list, const char *dir, char *error, size_t errorSize)
{
    DIR *folder = opendir(dir);
    if (!folder) {
        formatText(error, errorSize, "%s: cannot read: %s", dir, strerror(errno));
        return -1;
    }
    struct dirent *item;
    while ((item = readdir(folder)) != NULL) {
        char path[PATH_LIMIT];
        struct stat status;
        if (item->d_name[0] == '.')
            continue;
        joinPath(path, sizeof path, dir, item->d_name);
        if (lstat(path, &status) == 0 && S_ISDIR(status.st_mode))
            addToList(list, item->d_name, path);
    }
    closedir(folder);
    return 0;
}

static const char *baseName(const char *path)
{
    size_t length = strlen(path);
    while (length > 1 && path[length - 1] == '/')
        length--;
    const char *slash = NULL;
    for (size_t i = 0; i + 1 < length; i++)
        if (path[i] == '/')
            slash = path + i;
    return slash ? slash + 1 : path;
}

int runSimilarityCommand(const char *const *dirs, int count, const SimilarityOptions *options, char *error,
                         size_t errorSize)
{
    for (int i = 0; i < count; i++) {
        struct stat status;
        if (stat(dirs[i], &status) != 0 || !S_ISDIR(status.st_mode)) {
            fprintf(stderr, "grade: %s: not a folder (%s)\n", dirs[i],
                    access(dirs[i], F_OK) == 0 ? "a file" : "no such folder");
            return 2;
        }
    }
    SubmissionList list = {NULL, 0, 0};
    int status = 0;
    for (int i = 0; i < count && status == 0; i++) {
        int before = list.count;
        if (holdsStudentFiles(dirs[i])) {
            char name[PATH_LIMIT];
            formatText(name, sizeof name, "%s", baseName(dirs[i]));
            name[strcspn(name, "/")] = '\0';
            addToList(&list, name, dirs[i]);
        } else {
            status = addClass(&list, dirs[i], error, errorSize);
        }
        if (status == 0 && list.count == before) {
            formatText(error, errorSize, "%s holds no submission: neither student files (linalg.c, player.c, "
                                         "raycaster.c, renderer.c) nor folders",
                       dirs[i]);
            status = -1;
        }
    }
    /* Two submissions of the same name (from two classes) are told apart by their paths. */
    qsort(list.items, (size_t)list.count, sizeof *list.items, byName);
    char *same = allocateZeroed((size_t)list.count + 1, 1);
    for (int i = 0; i + 1 < list.count; i++)
        if (strcmp(list.items[i].name, list.items[i + 1].name) == 0)
            same[i] = same[i + 1] = 1;
    for (int i = 0; i < list.count; i++)

        if (same[i]) {
            free((char *)list.items[i].name);
            list.items[i].name = list.items[i].dir;
        }
    free(same);
    if (status == 0)
        status = findSimilarities(list.items, list.count, options, error, errorSize);
    for (int i = 0; i < list.count; i++) {
        if (list.items[i].name != list.items[i].dir)
            free((char *)list.items[i].name);
        free((char *)list.items[i].dir);
    }
    free(list.items);
    return status;
}

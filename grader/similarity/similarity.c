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
#include "intake/archive.h"
#include "intake/classlayout.h"
#include "intake/legacy_names.h"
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

/*
 * The submissions of a class (a folder or an archive of one), read exactly
 * as --batch reads it (classlayout.h): a learning system's download as it
 * comes, archives unpacked into scratch. Returns 0, or -1 with a message.
 */
static int addClass(SubmissionList *list, const char *dir, const char *outDir, const char *scratch, char *error,
                    size_t errorSize)
{
    ClassList class;
    if (findClassSubmissions(dir, outDir, scratch, &class, error, errorSize) != 0)
        return -1;
    for (int i = 0; i < class.count; i++)
        if (!class.items[i].problem[0])
            addToList(list, class.items[i].name, class.items[i].source);
    freeClassList(&class);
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

/*
 * Checks that each DIR can be read: a folder or a class's archive, and not
 * a batch's output folder (its reports are no submissions). Returns 0, or 2
 * after saying which is not.
 */
static int checkDirs(const char *const *dirs, int count)
{
    for (int i = 0; i < count; i++) {
        struct stat status;
        int found = stat(dirs[i], &status) == 0;
        if (found && S_ISDIR(status.st_mode) && isBatchOutputFolder(dirs[i])) {
            fprintf(stderr, "grade: %s is a batch's output folder (it holds %s), not a class: give the class it "
                            "graded, or --batch CLASS --out %s --similarity\n", dirs[i], BATCH_INFO_FILE, dirs[i]);
            return 2;
        }
        if (!found || !(S_ISDIR(status.st_mode) || (S_ISREG(status.st_mode) && isArchiveName(dirs[i])))) {
            fprintf(stderr, "grade: %s: not a folder (%s)\n", dirs[i],
                    !found ? "no such folder" : "a file, not a class's archive (.zip, .tar.gz, .tgz, .tar)");
            return 2;
        }
    }
    return 0;
}

int runSimilarityCommand(const char *const *dirs, int count, const SimilarityOptions *options, char *error,
                         size_t errorSize)
{
    if (checkDirs(dirs, count) != 0)
        return 2;
    SubmissionList list = {NULL, 0, 0};
    int status = 0;
    char scratch[PATH_LIMIT] = "";
    for (int i = 0; i < count && status == 0; i++) {
        int before = list.count;
        if (holdsStudentFiles(dirs[i])) {
            char name[PATH_LIMIT];
            nameAsUtf8(baseName(dirs[i]), name, sizeof name);
            name[strcspn(name, "/")] = '\0';
            addToList(&list, name, dirs[i]);
        } else {
            /* Each class's archives are unpacked into a scratch folder of its own, removed at the end. */
            formatPath(scratch, sizeof scratch, "%s/.similarity-unpacked/%d", options->outDir, i + 1);
            status = addClass(&list, dirs[i], options->outDir, scratch, error, errorSize);
        }
        if (status == 0 && list.count == before) {
            fprintf(stderr, "grade: %s holds no submissions: neither student files (linalg.c, player.c, "
                            "raycaster.c, renderer.c) nor submissions as --batch reads them\n", dirs[i]);
            status = 2;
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
    if (scratch[0]) {
        formatPath(scratch, sizeof scratch, "%s/.similarity-unpacked", options->outDir);
        removeTree(scratch);
    }
    return status;
}

/*
 * corpus.c - reading submissions and the kit's base code into fingerprints.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "similarity/corpus.h"
#include "core/files.h"
#include "similarity/reorder.h"
#include "core/memory.h"
#include "core/paths.h"

/* One function of a file, normalised: its tokens' kinds and lines in canonical order. */
typedef struct {
    FunctionSpan span;
    int firstLine, lastLine;
    int *kinds, *lines;
    int count;
} NormalisedFunction;

static void freeNormalised(NormalisedFunction *functions, int count)
{
    for (int i = 0; i < count; i++) {
        free(functions[i].kinds);
        free(functions[i].lines);
    }
    free(functions);
}

/* Splits a file's text into normalised functions. Returns them (allocated) and sets *count; NULL if none. */
static NormalisedFunction *normaliseFile(const char *text, size_t length, int *count)
{
    int tokenCount = 0, spanCount = 0;
    Token *tokens = scanTokens(text, length, &tokenCount);
    FunctionSpan *spans = splitFunctions(text, tokens, tokenCount, &spanCount);
    NormalisedFunction *functions = spanCount ? allocateZeroed((size_t)spanCount, sizeof *functions) : NULL;
    int *order = spanCount ? allocate(sizeof *order * (size_t)(tokenCount + 1)) : NULL;
    for (int i = 0; i < spanCount; i++) {
        NormalisedFunction *f = &functions[i];
        f->span = spans[i];
        f->firstLine = tokens[spans[i].declaration].line;
        f->lastLine = tokens[spans[i].close].line;
        f->count = canonicalOrder(tokens, spans[i].open, spans[i].close, order);
        f->kinds = allocate(sizeof *f->kinds * (size_t)(f->count + 1));
        f->lines = allocate(sizeof *f->lines * (size_t)(f->count + 1));
        for (int t = 0; t < f->count; t++) {
            f->kinds[t] = tokens[order[t]].kind;
            f->lines[t] = tokens[order[t]].line;
        }
    }
    free(order);
    free(spans);
    free(tokens);
    *count = spanCount;
    return functions;
}

static void hashSetAdd(HashSet *set, uint64_t hash)
{
    if (set->count == set->capacity) {
        set->capacity = GROW_CAPACITY(set->capacity, 256);
        set->hashes = reallocate(set->hashes, (size_t)set->capacity, sizeof *set->hashes);
    }
    set->hashes[set->count++] = hash;
}

static int byHash(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

/* Sorts the set and drops repeats, so that hashSetHas can search it. */
static int sealHashes(uint64_t *hashes, int count)
{
    if (count == 0)
        return 0;
    qsort(hashes, (size_t)count, sizeof *hashes, byHash);
    int kept = 1;
    for (int i = 1; i < count; i++)
        if (hashes[i] != hashes[kept - 1])
            hashes[kept++] = hashes[i];
    return kept;
}

int hashSetHas(const HashSet *set, uint64_t hash)
{
    int low = 0, high = set->count - 1;
    while (low <= high) {
        int middle = low + (high - low) / 2;
        if (set->hashes[middle] == hash)
            return 1;
        if (set->hashes[middle] < hash)
            low = middle + 1;
        else
            high = middle - 1;
    }
    return 0;
}

/* Reads a student file of dir that is a regular file of at most limit bytes; NULL with a reason otherwise. */
static char *readStudentFile(const char *dir, const char *file, long limit, size_t *length, const char **reason)
{
    char path[PATH_LIMIT];
    struct stat status;
    *reason = NULL;
    joinPath(path, sizeof path, dir, file);
    if (lstat(path, &status) != 0)
        return NULL; /* not submitted: nothing to say */
    if (!S_ISREG(status.st_mode)) {
        *reason = S_ISLNK(status.st_mode) ? "a link, not compared" : "not a regular file, not compared";
        return NULL;
    }
    if (status.st_size > limit) {
        *reason = "larger than the grader accepts, not compared";
        return NULL;
    }
    char *text = readWholeFile(path, (size_t)limit, length);
    if (!text)
        *reason = "cannot be read, not compared";
    return text;
}

/* The kit's files: every k-gram into the base set, every whole body into bodies. */
static void addBaseFile(Corpus *corpus, const char *dir, const char *file, HashSet *bodies)
{
    size_t length = 0;
    const char *reason;
    char *text = readStudentFile(dir, file, corpus->sourceLimit, &length, &reason);
    if (!text)
        return;
    int count = 0;
    NormalisedFunction *functions = normaliseFile(text, length, &count);
    for (int i = 0; i < count; i++) {
        uint64_t *hashes = allocate(sizeof *hashes * (size_t)(functions[i].count + 1));
        int made = kgramHashes(functions[i].kinds, functions[i].count, hashes);
        hashSetAdd(bodies, sequenceHash(functions[i].kinds, functions[i].count));
        for (int h = 0; h < made; h++)
            hashSetAdd(&corpus->base, hashes[h]);
        free(hashes);
    }
    freeNormalised(functions, count);
    free(text);
}

void loadBaseCode(Corpus *corpus, const char *kitDir)
{
    char reference[PATH_LIMIT];
    formatPath(reference, sizeof reference, "%s/../reference", kitDir);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        addBaseFile(corpus, kitDir, STUDENT_FILE_NAMES[f], &corpus->skeletonBodies);
        addBaseFile(corpus, reference, STUDENT_FILE_NAMES[f], &corpus->referenceBodies);
    }
    corpus->base.count = sealHashes(corpus->base.hashes, corpus->base.count);
    corpus->skeletonBodies.count = sealHashes(corpus->skeletonBodies.hashes, corpus->skeletonBodies.count);
    corpus->referenceBodies.count = sealHashes(corpus->referenceBodies.hashes, corpus->referenceBodies.count);
}

static CorpusFunction *newFunction(Corpus *corpus)
{
    if (corpus->functionCount == corpus->functionCapacity) {
        corpus->functionCapacity = GROW_CAPACITY(corpus->functionCapacity, 1024);
        corpus->functions = reallocate(corpus->functions, (size_t)corpus->functionCapacity, sizeof *corpus->functions);
    }
    CorpusFunction *function = &corpus->functions[corpus->functionCount++];
    memset(function, 0, sizeof *function);
    return function;
}

/* Fingerprints one normalised function of a submission; the base code's fingerprints are left out. */
static void fingerprintFunction(Corpus *corpus, CorpusFunction *function, NormalisedFunction *source)
{
    function->tokenCount = source->count;
    function->lines = source->lines;
    source->lines = NULL;
    if (function->isReference)
        return;
    uint64_t *hashes = allocate(sizeof *hashes * (size_t)(source->count + 1));
    function->prints = allocate(sizeof *function->prints * (size_t)(source->count + 1));
    function->hashes = allocate(sizeof *function->hashes * (size_t)(source->count + 1));
    int made = winnowHashes(hashes, kgramHashes(source->kinds, source->count, hashes), function->prints);
    for (int i = 0; i < made; i++)
        if (!hashSetHas(&corpus->base, function->prints[i].hash))
            function->prints[function->printCount++] = function->prints[i];
    for (int i = 0; i < function->printCount; i++)
        function->hashes[i] = function->prints[i].hash;
    function->hashCount = sealHashes(function->hashes, function->printCount);
    free(hashes);
}

static void addSubmissionFile(Corpus *corpus, CorpusSubmission *submission, int submissionIndex, int file)
{
    const char *reason;
    submission->text[file] = readStudentFile(submission->dir, STUDENT_FILE_NAMES[file], corpus->sourceLimit,
                                             &submission->length[file], &reason);
    if (reason)
        textPrintf(&submission->notes, "%s%s: %s", submission->notes.length ? "; " : "", STUDENT_FILE_NAMES[file],
                   reason);
    if (!submission->text[file])
        return;
    int count = 0;
    NormalisedFunction *functions = normaliseFile(submission->text[file], submission->length[file], &count);
    for (int i = 0; i < count; i++) {
        NormalisedFunction *source = &functions[i];
        if (isProvidedName(source->span.name))
            continue;
        uint64_t body = sequenceHash(source->kinds, source->count);
        if (hashSetHas(&corpus->skeletonBodies, body))
            continue; /* left as the skeleton had it */
        CorpusFunction *function = newFunction(corpus);
        memcpy(function->name, source->span.name, sizeof function->name);
        function->submission = submissionIndex;
        function->file = file;
        function->firstLine = source->firstLine;
        function->lastLine = source->lastLine;
        function->isReference = hashSetHas(&corpus->referenceBodies, body);
        fingerprintFunction(corpus, function, source);
        submission->functionCount++;
    }
    freeNormalised(functions, count);
}

void addSubmission(Corpus *corpus, const char *name, const char *dir)
{
    if (corpus->count == corpus->capacity) {
        corpus->capacity = GROW_CAPACITY(corpus->capacity, 64);
        corpus->submissions = reallocate(corpus->submissions, (size_t)corpus->capacity, sizeof *corpus->submissions);
    }
    int index = corpus->count++;
    CorpusSubmission *submission = &corpus->submissions[index];
    memset(submission, 0, sizeof *submission);
    submission->name = name;
    submission->dir = dir;
    submission->firstFunction = corpus->functionCount;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        addSubmissionFile(corpus, &corpus->submissions[index], index, f);
}


void freeCorpus(Corpus *corpus)
{
    for (int i = 0; i < corpus->count; i++) {
        for (int f = 0; f < STUDENT_FILE_COUNT; f++)
            free(corpus->submissions[i].text[f]);
        textFree(&corpus->submissions[i].notes);
    }
    for (int i = 0; i < corpus->functionCount; i++) {
        free(corpus->functions[i].lines);
        free(corpus->functions[i].prints);
        free(corpus->functions[i].hashes);
    }
    free(corpus->submissions);
    free(corpus->functions);
    free(corpus->base.hashes);
    free(corpus->skeletonBodies.hashes);
    free(corpus->referenceBodies.hashes);
    memset(corpus, 0, sizeof *corpus);
}

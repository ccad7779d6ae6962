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

/* Splits a file's text into normalised functions. Returns them (malloc'd) and sets *count; NULL if none. */
static NormalisedFunction *normaliseFile(const char *text, size_t length, int *count, int *outOfMemory)
{
    int tokenCount = 0, spanCount = 0;
    *count = 0;
    Token *tokens = scanTokens(text, length, &tokenCount);
    if (!tokens) {
        *outOfMemory = 1;
        return NULL;
    }
    FunctionSpan *spans = splitFunctions(text, tokens, tokenCount, &spanCount);
    NormalisedFunction *functions = spanCount ? calloc((size_t)spanCount, sizeof *functions) : NULL;
    int *order = spanCount ? malloc(sizeof *order * (size_t)(tokenCount + 1)) : NULL;
    if (spanCount && (!functions || !order)) {
        *outOfMemory = 1;
        spanCount = 0;
    }
    for (int i = 0; i < spanCount; i++) {
        NormalisedFunction *f = &functions[i];
        f->span = spans[i];
        f->firstLine = tokens[spans[i].declaration].line;
        f->lastLine = tokens[spans[i].close].line;
        f->count = canonicalOrder(tokens, spans[i].open, spans[i].close, order);
        f->kinds = malloc(sizeof *f->kinds * (size_t)(f->count + 1));
        f->lines = malloc(sizeof *f->lines * (size_t)(f->count + 1));
        if (!f->kinds || !f->lines) {
            *outOfMemory = 1;
            break;
        }
        for (int t = 0; t < f->count; t++) {
            f->kinds[t] = tokens[order[t]].kind;
            f->lines[t] = tokens[order[t]].line;
        }
        *count = i + 1;
    }
    free(order);
    free(spans);
    free(tokens);
    if (*outOfMemory) {
        freeNormalised(functions, spanCount);
        *count = 0;
        return NULL;
    }
    return functions;
}

static int hashSetAdd(HashSet *set, uint64_t hash)
{
    if (set->count == set->capacity) {
        int capacity = set->capacity ? 2 * set->capacity : 256;
        uint64_t *grown = realloc(set->hashes, sizeof *grown * (size_t)capacity);
        if (!grown)
            return -1;
        set->hashes = grown;
        set->capacity = capacity;
    }
    set->hashes[set->count++] = hash;
    return 0;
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
    char path[4200];
    struct stat status;
    *reason = NULL;
    formatText(path, sizeof path, "%s/%s", dir, file);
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
static int addBaseFile(Corpus *corpus, const char *dir, const char *file, HashSet *bodies)
{
    size_t length = 0;
    const char *reason;
    char *text = readStudentFile(dir, file, corpus->sourceLimit, &length, &reason);
    if (!text)
        return 0;
    int count = 0, outOfMemory = 0, failed = 0;
    NormalisedFunction *functions = normaliseFile(text, length, &count, &outOfMemory);
    for (int i = 0; i < count && !failed; i++) {
        uint64_t *hashes = malloc(sizeof *hashes * (size_t)(functions[i].count + 1));
        int made = hashes ? kgramHashes(functions[i].kinds, functions[i].count, hashes) : 0;
        failed = !hashes || hashSetAdd(bodies, sequenceHash(functions[i].kinds, functions[i].count)) != 0;
        for (int h = 0; h < made && !failed; h++)
            failed = hashSetAdd(&corpus->base, hashes[h]) != 0;
        free(hashes);
    }
    freeNormalised(functions, count);
    free(text);
    return failed || outOfMemory ? -1 : 0;
}

int loadBaseCode(Corpus *corpus, const char *kitDir)
{
    char reference[4200];
    formatText(reference, sizeof reference, "%s/../reference", kitDir);
    int failed = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT && !failed; f++)
        failed = addBaseFile(corpus, kitDir, STUDENT_FILE_NAMES[f], &corpus->skeletonBodies) != 0 ||
                 addBaseFile(corpus, reference, STUDENT_FILE_NAMES[f], &corpus->referenceBodies) != 0;
    corpus->base.count = sealHashes(corpus->base.hashes, corpus->base.count);
    corpus->skeletonBodies.count = sealHashes(corpus->skeletonBodies.hashes, corpus->skeletonBodies.count);
    corpus->referenceBodies.count = sealHashes(corpus->referenceBodies.hashes, corpus->referenceBodies.count);
    return failed ? -1 : 0;
}

static CorpusFunction *newFunction(Corpus *corpus)
{
    if (corpus->functionCount == corpus->functionCapacity) {
        int capacity = corpus->functionCapacity ? 2 * corpus->functionCapacity : 1024;
        CorpusFunction *grown = realloc(corpus->functions, sizeof *grown * (size_t)capacity);
        if (!grown)
            return NULL;
        corpus->functions = grown;
        corpus->functionCapacity = capacity;
    }
    CorpusFunction *function = &corpus->functions[corpus->functionCount++];
    memset(function, 0, sizeof *function);
    return function;
}

/* Fingerprints one normalised function of a submission; the base code's fingerprints are left out. */
static int fingerprintFunction(Corpus *corpus, CorpusFunction *function, NormalisedFunction *source)
{
    function->tokenCount = source->count;
    function->lines = source->lines;
    source->lines = NULL;
    if (function->isReference)
        return 0;
    uint64_t *hashes = malloc(sizeof *hashes * (size_t)(source->count + 1));
    function->prints = malloc(sizeof *function->prints * (size_t)(source->count + 1));
    function->hashes = malloc(sizeof *function->hashes * (size_t)(source->count + 1));
    if (!hashes || !function->prints || !function->hashes) {
        free(hashes);
        return -1;
    }
    int made = winnowHashes(hashes, kgramHashes(source->kinds, source->count, hashes), function->prints);
    for (int i = 0; i < made; i++)
        if (!hashSetHas(&corpus->base, function->prints[i].hash))
            function->prints[function->printCount++] = function->prints[i];
    for (int i = 0; i < function->printCount; i++)
        function->hashes[i] = function->prints[i].hash;
    function->hashCount = sealHashes(function->hashes, function->printCount);
    free(hashes);
    return 0;
}

static int addSubmissionFile(Corpus *corpus, CorpusSubmission *submission, int submissionIndex, int file)
{
    const char *reason;
    submission->text[file] = readStudentFile(submission->dir, STUDENT_FILE_NAMES[file], corpus->sourceLimit,
                                             &submission->length[file], &reason);
    if (reason)
        textPrintf(&submission->notes, "%s%s: %s", submission->notes.length ? "; " : "", STUDENT_FILE_NAMES[file],
                   reason);
    if (!submission->text[file])
        return 0;
    int count = 0, outOfMemory = 0, failed = 0;
    NormalisedFunction *functions =
        normaliseFile(submission->text[file], submission->length[file], &count, &outOfMemory);
    for (int i = 0; i < count && !failed; i++) {
        NormalisedFunction *source = &functions[i];
        if (isProvidedName(source->span.name))
            continue;
        uint64_t body = sequenceHash(source->kinds, source->count);
        if (hashSetHas(&corpus->skeletonBodies, body))
            continue; /* left as the skeleton had it */
        CorpusFunction *function = newFunction(corpus);
        if (!function) {
            failed = 1;
            break;
        }
        memcpy(function->name, source->span.name, sizeof function->name);
        function->submission = submissionIndex;
        function->file = file;
        function->firstLine = source->firstLine;
        function->lastLine = source->lastLine;
        function->isReference = hashSetHas(&corpus->referenceBodies, body);
        failed = fingerprintFunction(corpus, function, source) != 0;
        submission->functionCount++;
    }
    freeNormalised(functions, count);
    return failed || outOfMemory ? -1 : 0;
}

int addSubmission(Corpus *corpus, const char *name, const char *dir)
{
    if (corpus->count == corpus->capacity) {
        int capacity = corpus->capacity ? 2 * corpus->capacity : 64;
        CorpusSubmission *grown = realloc(corpus->submissions, sizeof *grown * (size_t)capacity);
        if (!grown)
            return -1;
        corpus->submissions = grown;
        corpus->capacity = capacity;
    }
    int index = corpus->count++;
    CorpusSubmission *submission = &corpus->submissions[index];
    memset(submission, 0, sizeof *submission);
    submission->name = name;
    submission->dir = dir;
    submission->firstFunction = corpus->functionCount;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        if (addSubmissionFile(corpus, &corpus->submissions[index], index, f) != 0)
            return -1;
    return 0;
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

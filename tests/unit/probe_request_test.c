/*
 * probe_request_test.c - the bytes a probe receives hold nothing the grader
 * compares against.
 *
 * Every check of every stage is made (both parts: the grader's hidden cases
 * from two seeds, the student kit's public ones, and those again as the
 * self-check reads them back from the kit's vectors file). The cases of each
 * function are serialised exactly as the runner sends them
 * (writeProbeRequest). In that request the bytes of the inputs the call is
 * given are set aside: the globals of every case, and the argument fields
 * its call shape passes (kit_api.def's call column), each named below by
 * field. Every other byte (the header, the fields the call is not given, and
 * anything a later change might add to the request) is searched for the
 * bytes of every value any case of the function is judged against:
 *
 *   - each number of every accepted answer and known mistake, as the float
 *     the probe's results carry (and the floats either side of it);
 *   - for a drawing case, the colours of its palette (pixels.h).
 *
 * Zero is left out, being every unused byte. Controls show that the search
 * finds what it looks for: an answer written into a field the call is not
 * given, and the old layout, which sent each drawing case's palette after
 * its arguments; and that a value put in such a field before sending is not
 * sent.
 *
 * Prints "ok ..." per check kind or "FAIL ..."; then "N failed".
 */
#define _GNU_SOURCE
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "checks/generate.h"
#include "grading/pixels.h"
#include "kit/vectors.h"

static int failures;

static void check(int passed, const char *what)
{
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    failures += !passed;
}

/* The request a function's probe gets for these cases, as the runner writes it; *size its length. */
static char *serialise(FunctionId function, const ProbeCase *const *cases, int count, size_t *size)
{
    char *bytes = NULL;
    FILE *file = open_memstream(&bytes, size);
    ProbeRequestHeader header = {PROBE_MAGIC, PROBE_VERSION, (uint32_t)function, (uint32_t)count, 0};
    if (!file || writeProbeRequest(file, &header, cases, count) != 0 || fclose(file) != 0) {
        printf("FAIL cannot serialise a request\n");
        exit(2);
    }
    return bytes;
}

/* Marks, in one sent case, the bytes of the inputs the call is given: every global, and the argument fields
   the shape passes (PASSES_ flags). */
static void markGivenInputs(int passes, unsigned char *given)
{
    static const struct {
        int passes;   /* 0: a global, given to every call */
        size_t offset, size;
    } FIELDS[] = {
        {0, offsetof(ProbeCase, playerPos), sizeof(Vector3f)},
        {0, offsetof(ProbeCase, playerDir), sizeof(Vector3f)},
        {0, offsetof(ProbeCase, viewplaneDir), sizeof(Vector3f)},
        {0, offsetof(ProbeCase, distFromViewplane), sizeof(float)},
        {0, offsetof(ProbeCase, clockwiseRotation), sizeof(Matrix3f)},
        {0, offsetof(ProbeCase, counterClockwiseRotation), sizeof(Matrix3f)},
        {0, offsetof(ProbeCase, grid), sizeof(((ProbeCase *)0)->grid)},
        {PASSES_V1, offsetof(ProbeCase, v1), sizeof(Vector3f)},
        {PASSES_V2, offsetof(ProbeCase, v2), sizeof(Vector3f)},
        {PASSES_S, offsetof(ProbeCase, s), sizeof(float)},
        {PASSES_M, offsetof(ProbeCase, m), sizeof(Matrix3f)},
        {PASSES_RAY, offsetof(ProbeCase, ray), sizeof(Ray)},
        {PASSES_REPEAT, offsetof(ProbeCase, repeat), sizeof(int32_t)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.x), sizeof(int32_t)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.top), sizeof(float)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.length), sizeof(float)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.color), sizeof(uint32_t)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.illumination), sizeof(float)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.textureCol), sizeof(int32_t)},
        {PASSES_DRAW, offsetof(ProbeCase, draw.split), sizeof(int32_t)},
    };
    for (size_t f = 0; f < sizeof FIELDS / sizeof FIELDS[0]; f++)
        if (FIELDS[f].passes == 0 || (FIELDS[f].passes & passes))
            memset(given + FIELDS[f].offset, 1, FIELDS[f].size);
}

/* The request with the given inputs of each case (caseBytes apart after the header) set to zero: what is
   searched. */
static char *withoutGivenInputs(FunctionId function, const char *request, size_t size, size_t caseBytes)
{
    unsigned char given[sizeof(ProbeCase)] = {0};
    markGivenInputs(CALL_SHAPES[STUDENT_FUNCTIONS[function].call].passes, given);
    char *rest = malloc(size);
    memcpy(rest, request, size);
    for (size_t at = sizeof(ProbeRequestHeader); at + caseBytes <= size; at += caseBytes)
        for (size_t b = 0; b < sizeof(ProbeCase); b++)
            if (given[b])
                rest[at + b] = 0;
    return rest;
}

typedef struct {
    const char *what;       /* the check's id */
    const char *request;
    size_t size;
    int found;              /* values found in the request */
    int searched;
    char first[200];        /* the first one found, in words */
} Search;

static void searchBytes(Search *search, const void *pattern, size_t length, const char *kind, double value)
{
    search->searched++;
    if (!memmem(search->request, search->size, pattern, length))
        return;
    if (!search->found++)
        snprintf(search->first, sizeof search->first, "%s %.9g at byte %ld", kind, value,
                 (long)((const char *)memmem(search->request, search->size, pattern, length) - search->request));
}

/* Searches for the float nearest the interval's middle and the floats either side of it. */
static void searchNumber(Search *search, Interval interval)
{
    if (!isfinite(interval.low) || !isfinite(interval.high))
        return;
    double value = (interval.low + interval.high) / 2;
    float nearest = (float)value;
    if (nearest == 0 || !isfinite(nearest))
        return;
    float candidates[3] = {nearest, nextafterf(nearest, INFINITY), nextafterf(nearest, -INFINITY)};
    for (int c = 0; c < 3; c++)
        searchBytes(search, &candidates[c], sizeof(float), "the value", value);
}

static int isColumnAspect(Aspect aspect)
{
    return aspect == ASPECT_WALL_COLUMN || aspect == ASPECT_TEXTURED_COLUMN;
}

/* Searches the request for every value the case is judged against (see the top of the file). */
static void searchCase(Search *search, const Check *check, const TestCase *test)
{
    const Expectation *expect = &test->expect;
    if (isColumnAspect(check->aspect)) {
        for (int i = PIXEL_FIRST_WALL; i < PIXEL_FLOOR; i++)
            searchBytes(search, &expect->palette[i], sizeof(uint32_t), "the palette's colour", expect->palette[i]);
        return;
    }
    int size = aspectSize(check->aspect);
    for (int a = 0; a < expect->accepted; a++)
        for (int v = 0; v < size; v++)
            searchNumber(search, expect->answers[a][v]);
    for (int m = 0; m < expect->mistakeCount; m++)
        for (int v = 0; v < size; v++)
            searchNumber(search, expect->mistakes[m].values[v]);
}

/* The cases of one function, in the set's order, as the runner flattens them. */
static int casesOf(const CheckSet *set, FunctionId function, const ProbeCase **cases)
{
    int count = 0;
    for (int c = 0; c < set->count; c++)
        for (int i = 0; set->checks[c].function == function && i < set->checks[c].caseCount; i++)
            cases[count++] = &set->checks[c].cases[i].input;
    return count;
}

static int totalCases(const CheckSet *set)
{
    int total = 0;
    for (int c = 0; c < set->count; c++)
        total += set->checks[c].caseCount;
    return total;
}

/*
 * Searches every function's request for every value of each of its checks; one line per check kind. With
 * oldLayout, each case is followed in the request by its palette, as the layout before this test sent it.
 * Returns how many checks had a value found.
 */
static int searchSet(const CheckSet *set, const char *name, int oldLayout, int report)
{
    const ProbeCase **cases = calloc((size_t)totalCases(set) + 1, sizeof *cases);
    int leaking = 0;
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        int count = casesOf(set, (FunctionId)f, cases);
        if (!count)
            continue;
        size_t size, caseBytes = sizeof(ProbeCase);
        char *request = serialise((FunctionId)f, cases, count, &size);
        if (oldLayout) {
            /* The old ProbeCase: each case's input, then its palette. */
            caseBytes = sizeof(ProbeCase) + sizeof(uint32_t) * CANVAS_PALETTE_SIZE;
            size_t oldSize = sizeof(ProbeRequestHeader) + (size_t)count * caseBytes;
            char *old = calloc(1, oldSize);
            memcpy(old, request, sizeof(ProbeRequestHeader));
            for (int c = 0, at = 0; c < set->count; c++)
                for (int i = 0; set->checks[c].function == (FunctionId)f && i < set->checks[c].caseCount; i++, at++) {
                    char *place = old + sizeof(ProbeRequestHeader) + (size_t)at * caseBytes;
                    memcpy(place, request + sizeof(ProbeRequestHeader) + (size_t)at * sizeof(ProbeCase),
                           sizeof(ProbeCase));
                    memcpy(place + sizeof(ProbeCase), set->checks[c].cases[i].expect.palette,
                           sizeof(uint32_t) * CANVAS_PALETTE_SIZE);
                }
            free(request);
            request = old;
            size = oldSize;
        }
        char *searched = withoutGivenInputs((FunctionId)f, request, size, caseBytes);
        for (int c = 0; c < set->count; c++) {
            const Check *kind = &set->checks[c];
            if (kind->function != (FunctionId)f)
                continue;
            Search search = {kind->id, searched, size, 0, 0, ""};
            for (int i = 0; i < kind->caseCount; i++)
                searchCase(&search, kind, &kind->cases[i]);
            leaking += search.found > 0;
            if (report) {
                char what[400];
                snprintf(what, sizeof what, "%s (%s): %d values of %d cases, none in the %zu bytes its probe "
                         "receives but the inputs its call is given", kind->id, name, search.searched, kind->caseCount,
                         size);
                check(search.found == 0, what);
                if (search.found)
                    printf("    %d found; the first: %s\n", search.found, search.first);
            }
        }
        free(searched);
        free(request);
    }
    free(cases);
    return leaking;
}

/*
 * The controls on one case of homogeneousVectorDotProduct, which is given v1 and v2 only: its answer written
 * into the request's s is found; its answer put in the case's s before it is sent is not sent.
 */
static void plantedAnswers(const CheckSet *set)
{
    const Check *dot = NULL;
    for (int c = 0; c < set->count && !dot; c++)
        if (set->checks[c].function == FN_DOT)
            dot = &set->checks[c];
    TestCase planted = dot->cases[0];
    float answer = (float)((planted.expect.answers[0][0].low + planted.expect.answers[0][0].high) / 2);
    const ProbeCase *cases[1] = {&planted.input};
    size_t size;
    char *request = serialise(FN_DOT, cases, 1, &size);
    memcpy(request + sizeof(ProbeRequestHeader) + offsetof(ProbeCase, s), &answer, sizeof answer);
    char *searched = withoutGivenInputs(FN_DOT, request, size, sizeof(ProbeCase));
    Search search = {dot->id, searched, size, 0, 0, ""};
    searchCase(&search, dot, &planted);
    check(search.found > 0, "control: an answer written into a field the call is not given is found");
    free(searched);
    free(request);

    planted.input.s = answer;
    request = serialise(FN_DOT, cases, 1, &size);
    check(!memmem(request, size, &answer, sizeof answer),
          "control: a value in a field the call is not given is not sent (writeProbeRequest clears it)");
    free(request);
}

int main(void)
{
    Arena arena = {0};
    const uint64_t seeds[2] = {1, 0x9e3779b97f4a7c15ull};
    for (int s = 0; s < 2; s++) {
        CheckSet set;
        initCheckSet(&set, &arena);
        generateChecks(&set, seeds[s], 0, PARTS_ALL);
        char name[64];
        snprintf(name, sizeof name, "hidden cases, seed %llu", (unsigned long long)seeds[s]);
        searchSet(&set, name, 0, 1);
        if (s == 0) {
            plantedAnswers(&set);
            int drawingChecks = 0;
            for (int c = 0; c < set.count; c++)
                drawingChecks += isColumnAspect(set.checks[c].aspect);
            check(drawingChecks > 0 && searchSet(&set, "old layout", 1, 0) == drawingChecks,
                  "control: in the old layout (the palette after each drawing case) every drawing check leaks");
        }
    }
    CheckSet public;
    initCheckSet(&public, &arena);
    generateChecks(&public, 1, 1, PARTS_ALL);
    searchSet(&public, "the kit's public cases", 0, 1);

    /* The self-check's requests come from the vectors file the kit carries: written, then read back. */
    Text text = {0};
    formatPublicVectors(&public, &text);
    char path[] = "/tmp/probe-request-test-XXXXXX";
    int fd = mkstemp(path);
    FILE *file = fd >= 0 ? fdopen(fd, "w") : NULL;
    check(file && fputs(text.data, file) >= 0 && fclose(file) == 0, "the public vectors are written");
    CheckSet read;
    initCheckSet(&read, &arena);
    char error[300];
    int readBack = readPublicVectors(path, &read, error, sizeof error) == 0;
    check(readBack && read.count == public.count, "the public vectors are read back as the self-check reads them");
    if (readBack)
        searchSet(&read, "the kit's vectors file", 0, 1);
    unlink(path);
    textFree(&text);
    arenaFree(&arena);
    printf("%d failed\n", failures);
    return failures != 0;
}

/*
 * pairs.c - the inverted index and the scores of pairs.
 */
#include <stdlib.h>
#include <string.h>
#include "similarity/pairs.h"
#include "core/memory.h"

typedef struct {
    uint64_t hash;
    int submission, function;
} Posting;

typedef struct {
    int f, g, shared, submission; /* submission: g's */
} Record;

/* The index: postings grouped by hash, and each function's groups (the common ones left out). */
typedef struct {
    Posting *postings;
    int postingCount;
    int *groupStart, *groupEnd; /* group i is postings [groupStart[i], groupEnd[i]) */
    int groupCount;
    int *functionGroups;    /* function f's groups: [functionStart[f], functionStart[f] + table->functionPrints[f]) */
    int *functionStart;
} Index;

static int byPosting(const void *a, const void *b)
{
    const Posting *x = a, *y = b;
    if (x->hash != y->hash)
        return x->hash < y->hash ? -1 : 1;
    if (x->submission != y->submission)
        return x->submission - y->submission;
    return x->function - y->function;
}

static int byHash(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static void buildIndex(const Corpus *corpus, PairTable *table, Index *index)
{
    int functions = corpus->functionCount;
    long total = 0;
    for (int f = 0; f < functions; f++)
        total += corpus->functions[f].hashCount;
    index->postings = reallocate(NULL, (size_t)total + 1, sizeof *index->postings);
    index->groupStart = reallocate(NULL, (size_t)total + 1, sizeof *index->groupStart);
    index->groupEnd = reallocate(NULL, (size_t)total + 1, sizeof *index->groupEnd);
    index->functionGroups = reallocate(NULL, (size_t)total + 1, sizeof *index->functionGroups);
    index->functionStart = reallocate(NULL, (size_t)functions + 1, sizeof *index->functionStart);
    table->functionPrints = allocateZeroed((size_t)functions + 1, sizeof *table->functionPrints);
    table->submissionPrints = allocateZeroed((size_t)corpus->count + 1, sizeof *table->submissionPrints);
    table->commonHashes = reallocate(NULL, (size_t)total + 1, sizeof *table->commonHashes);
    int used = 0;
    for (int f = 0; f < functions; f++) {
        const CorpusFunction *function = &corpus->functions[f];
        index->functionStart[f] = used;
        for (int h = 0; h < function->hashCount; h++)
            index->postings[used++] = (Posting){function->hashes[h], function->submission, f};
    }
    index->functionStart[functions] = used;
    index->postingCount = used;
    qsort(index->postings, (size_t)used, sizeof *index->postings, byPosting);

    double limit = COMMON_FRACTION * corpus->count;
    table->commonLimit = limit > COMMON_FLOOR ? (int)limit : COMMON_FLOOR;
    for (int p = 0; p < used;) {
        int end = p, distinct = 0, run = 0, longestRun = 0;
        for (; end < used && index->postings[end].hash == index->postings[p].hash; end++) {
            int another = end == p || index->postings[end].submission != index->postings[end - 1].submission;
            distinct += another;
            run = another ? 1 : run + 1;
            longestRun = run > longestRun ? run : longestRun;
        }
        if (distinct > table->commonLimit || longestRun > REPEATS_LIMIT) {
            table->commonHashes[table->commonPrints++] = index->postings[p].hash;
        } else {
            index->groupStart[index->groupCount] = p;
            index->groupEnd[index->groupCount] = end;
            for (int i = p; i < end; i++) {
                int f = index->postings[i].function;
                index->functionGroups[index->functionStart[f] + table->functionPrints[f]++] = index->groupCount;
            }
            index->groupCount++;
        }
        p = end;
    }
    for (int f = 0; f < functions; f++)
        table->submissionPrints[corpus->functions[f].submission] += table->functionPrints[f];
    qsort(table->commonHashes, (size_t)table->commonPrints, sizeof *table->commonHashes, byHash);
}

/* The first posting of [start, end) whose submission comes after a. */
static int firstAfter(const Posting *postings, int start, int end, int a)
{
    while (start < end) {
        int middle = start + (end - start) / 2;
        if (postings[middle].submission <= a)
            start = middle + 1;
        else
            end = middle;
    }
    return start;
}

static int byPartnerThenShared(const void *x, const void *y)
{
    const Record *a = x, *b = y;
    if (a->submission != b->submission)
        return a->submission - b->submission;
    if (a->shared != b->shared)
        return b->shared - a->shared;
    return a->f != b->f ? a->f - b->f : a->g - b->g;
}

static int byScore(const void *x, const void *y)
{
    const PairScore *a = x, *b = y;
    if (a->score != b->score)
        return a->score > b->score ? -1 : 1;
    return a->a != b->a ? a->a - b->a : a->b - b->b;
}

static double functionScore(const PairTable *table, int f, int g, int shared)
{
    int smaller = table->functionPrints[f] < table->functionPrints[g] ? table->functionPrints[f]
                                                                        : table->functionPrints[g];
    return (double)shared / (smaller > MIN_FUNCTION_PRINTS ? smaller : MIN_FUNCTION_PRINTS);
}

typedef struct {
    int *stampF, *stampG;   /* per function: the pair that last matched it */
    int stamp;
    FunctionMatch *matches;
} Matcher;

/* Scores submission a against the partner whose records are run[0..count), adding the pair if it is similar. */
static void scorePartner(const Corpus *corpus, PairTable *table, Matcher *m, int a, const Record *run, int count,
                        int *capacity)
{
    int b = run[0].submission, matched = 0, matchCount = 0;
    double single = 0;
    m->stamp++;
    for (int i = 0; i < count; i++) {
        const Record *r = &run[i];
        if (m->stampF[r->f] == m->stamp || m->stampG[r->g] == m->stamp)
            continue;
        double score = functionScore(table, r->f, r->g, r->shared);
        if (score < FUNCTION_MATCH_FLOOR)
            continue;
        m->stampF[r->f] = m->stampG[r->g] = m->stamp;
        m->matches[matchCount++] = (FunctionMatch){r->f, r->g, r->shared, score > 1 ? 1 : score};
        matched += r->shared;
        if (r->shared >= MIN_FUNCTION_EVIDENCE && score > single)
            single = score;
    }
    int smaller = table->submissionPrints[a] < table->submissionPrints[b] ? table->submissionPrints[a]
                                                                            : table->submissionPrints[b];
    double whole = (double)matched / (smaller > MIN_SUBMISSION_PRINTS ? smaller : MIN_SUBMISSION_PRINTS);
    double score = whole > single ? whole : single;
    if (score > 1)
        score = 1;
    if (score < SIMILARITY_FLOOR || matchCount == 0)
        return;
    if (table->count == *capacity)
        table->pairs = reallocate(table->pairs, (size_t)(*capacity = GROW_CAPACITY(*capacity, 256)), sizeof *table->pairs);
    PairScore *pair = &table->pairs[table->count];
    pair->matches = reallocate(NULL, (size_t)matchCount, sizeof *pair->matches);
    memcpy(pair->matches, m->matches, sizeof *pair->matches * (size_t)matchCount);
    pair->a = a, pair->b = b, pair->score = score, pair->shared = matched, pair->matchCount = matchCount;
    table->count++;
    (void)corpus;
}

void scorePairs(const Corpus *corpus, PairTable *table)
{
    memset(table, 0, sizeof *table);
    Index index;
    memset(&index, 0, sizeof index);
    buildIndex(corpus, table, &index);
    int functions = corpus->functionCount, capacity = 0;
    table->comparedPairs = (long long)corpus->count * (corpus->count - 1) / 2;
    int *counts = allocateZeroed((size_t)functions + 1, sizeof *counts);
    int *touched = reallocate(NULL, (size_t)functions + 1, sizeof *touched);
    Matcher m = {allocateZeroed((size_t)functions + 1, sizeof(int)), allocateZeroed((size_t)functions + 1, sizeof(int)),
                 0, reallocate(NULL, (size_t)functions + 1, sizeof(FunctionMatch))};
    int recordCapacity = 1024, recordCount = 0;
    Record *records = reallocate(NULL, (size_t)recordCapacity, sizeof *records);
    for (int a = 0; a < corpus->count; a++) {
        const CorpusSubmission *submission = &corpus->submissions[a];
        recordCount = 0;
        for (int f = submission->firstFunction; f < submission->firstFunction + submission->functionCount; f++) {
            int touchedCount = 0;
            for (int k = 0; k < table->functionPrints[f]; k++) {
                int g = index.functionGroups[index.functionStart[f] + k];
                int end = index.groupEnd[g];
                for (int p = firstAfter(index.postings, index.groupStart[g], end, a); p < end; p++) {
                    int other = index.postings[p].function;
                    if (counts[other]++ == 0)
                        touched[touchedCount++] = other;
                }
            }
            for (int t = 0; t < touchedCount; t++) {
                int g = touched[t];
                if (recordCount == recordCapacity)
                    records = reallocate(records, (size_t)(recordCapacity = GROW_CAPACITY(recordCapacity, 1024)),
                                         sizeof *records);
                records[recordCount++] = (Record){f, g, counts[g], corpus->functions[g].submission};
            }
            for (int t = 0; t < touchedCount; t++)
                counts[touched[t]] = 0;
        }
        qsort(records, (size_t)recordCount, sizeof *records, byPartnerThenShared);
        for (int r = 0; r < recordCount;) {
            int end = r;
            while (end < recordCount && records[end].submission == records[r].submission)
                end++;
            scorePartner(corpus, table, &m, a, records + r, end - r, &capacity);
            r = end;
        }
    }
    if (table->count > 1)
        qsort(table->pairs, (size_t)table->count, sizeof *table->pairs, byScore);
    free(records);
    free(counts);
    free(touched);
    free(m.stampF);
    free(m.stampG);
    free(m.matches);
    free(index.postings);
    free(index.groupStart);
    free(index.groupEnd);
    free(index.functionGroups);
    free(index.functionStart);
}


int isCommonHash(const PairTable *table, uint64_t hash)
{
    int low = 0, high = table->commonPrints - 1;
    while (low <= high) {
        int middle = low + (high - low) / 2;
        if (table->commonHashes[middle] == hash)
            return 1;
        if (table->commonHashes[middle] < hash)
            low = middle + 1;
        else
            high = middle - 1;
    }
    return 0;
}

void freePairTable(PairTable *table)
{
    for (int i = 0; i < table->count; i++)
        free(table->pairs[i].matches);
    free(table->pairs);
    free(table->functionPrints);
    free(table->submissionPrints);
    free(table->commonHashes);
    memset(table, 0, sizeof *table);
}

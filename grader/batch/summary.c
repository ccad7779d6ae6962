/*
 * summary.c - a class's numbers, and summary.txt.
 */
#include <assert.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "batch/summary.h"
#include "core/memory.h"
#include "core/paths.h"

const char *const SUBMISSION_STATUSES[STATUS_KINDS] = {"graded", "no-files", "compile-error", "timeout", "crashed"};

static int byCountThenName(const void *a, const void *b)
{
    const FailureCount *x = a, *y = b;
    return x->count != y->count ? y->count - x->count : strcmp(x->name, y->name);
}

static int hintsByCount(const void *a, const void *b)
{
    const HintCount *x = a, *y = b;
    return x->count != y->count ? y->count - x->count : strcmp(x->hint, y->hint);
}

/* The failure of that name, added with no count if it is new. */
static FailureCount *findFailure(FailureCount **counts, int *used, int *capacity, const char *name)
{
    for (int k = 0; k < *used; k++)
        if (strcmp((*counts)[k].name, name) == 0)
            return &(*counts)[k];
    if (*used == *capacity)
        *counts = reallocate(*counts, (size_t)(*capacity = GROW_CAPACITY(*capacity, 64)), sizeof **counts);
    FailureCount *failure = &(*counts)[(*used)++];
    memset(failure, 0, sizeof *failure);
    failure->name = copyText(name);
    return failure;
}

static void countHint(FailureCount *failure, const char *hint)
{
    for (int h = 0; h < failure->hintCount; h++)
        if (strcmp(failure->hints[h].hint, hint) == 0) {
            failure->hints[h].count++;
            return;
        }
    failure->hints = reallocate(failure->hints, (size_t)failure->hintCount + 1, sizeof *failure->hints);
    failure->hints[failure->hintCount].hint = copyText(hint);
    failure->hints[failure->hintCount++].count = 1;
}

/* Counts how often each check failed, and what it hinted, over every graded submission (their marks.txt). */
static void countFailures(ClassSummary *summary)
{
    int used = 0, capacity = 64;
    FailureCount *counts = allocateZeroed((size_t)capacity, sizeof *counts);

    for (int i = 0; i < summary->count; i++) {
        char path[PATH_LIMIT];
        formatPath(path, sizeof path, "%s/marks.txt", summary->members[i].reportDir);
        char *record = readWholeFile(path, MARKS_RECORD_LIMIT, NULL);
        for (char *line = record ? strtok(record, "\n") : NULL; line; line = strtok(NULL, "\n")) {
            if (strncmp(line, "failed ", 7) == 0) {
                findFailure(&counts, &used, &capacity, line + 7)->count++;
            } else if (strncmp(line, "hint ", 5) == 0 && strchr(line, '\t')) {
                char *tab = strchr(line, '\t');
                *tab = '\0';
                countHint(findFailure(&counts, &used, &capacity, line + 5), tab + 1);
            }
        }
        free(record);
    }
    qsort(counts, (size_t)used, sizeof *counts, byCountThenName);
    for (int k = 0; k < used; k++)
        if (counts[k].hintCount > 1)
            qsort(counts[k].hints, (size_t)counts[k].hintCount, sizeof *counts[k].hints, hintsByCount);
    summary->failures = counts;
    summary->failureCount = used;
}

static void countHistogram(ClassSummary *summary)
{
    double max = summary->max;
    /* A bin per mark; below one mark in all, (int)max would be no bin at all. */
    summary->bins = max >= 1 && max <= HISTOGRAM_BINS_LIMIT ? (int)max : HISTOGRAM_BINS_DEFAULT;
    assert(summary->bins >= 1 && summary->bins <= HISTOGRAM_BINS_LIMIT);
    summary->binWidth = max > 0 ? max / summary->bins : 1;
    for (int i = 0; i < summary->count; i++) {
        if (!summary->members[i].haveMarks)
            continue;
        int bin = (int)(summary->members[i].total / summary->binWidth);
        summary->binCounts[bin > summary->bins - 1 ? summary->bins - 1 : bin < 0 ? 0 : bin]++;
    }
}

void summarizeClass(const ClassMember *members, int count, const char *dir, unsigned long long seed, int upToDate,
                    ClassSummary *summary)
{
    memset(summary, 0, sizeof *summary);
    summary->dir = dir;
    summary->seed = seed;
    summary->members = members;
    summary->count = count;
    summary->upToDate = upToDate;
    double total = 0;
    for (int i = 0; i < count; i++) {
        const ClassMember *member = &members[i];
        if (!member->haveMarks)
            continue;
        summary->graded++;
        summary->max = member->max;
        total += member->total;
        /* Counted by the status's first word: "graded without player.c" is graded. */
        size_t word = strcspn(member->status, " ");
        for (int k = 0; k < STATUS_KINDS; k++)
            summary->statusCounts[k] += strlen(SUBMISSION_STATUSES[k]) == word &&
                                        strncmp(member->status, SUBMISSION_STATUSES[k], word) == 0;
    }
    summary->graderErrors = count - summary->graded;
    summary->totalMean = summary->graded ? total / summary->graded : 0;
    for (int s = 0; s < STAGE_COUNT; s++) {
        double sum = 0;
        int full = 0;
        for (int i = 0; i < count; i++) {
            const ClassMember *member = &members[i];
            if (!member->haveMarks)
                continue;
            sum += member->scores[s];
            summary->stageMax[s] = member->maxes[s];
            full += member->scores[s] >= member->maxes[s] - 1e-9;
        }
        summary->stageMean[s] = summary->graded ? sum / summary->graded : 0;
        summary->stageFullPercent[s] = summary->graded ? 100.0 * full / summary->graded : 0;
    }
    countFailures(summary);
    countHistogram(summary);
}

int failuresOfCheck(const ClassSummary *summary, const char *stage, const char *name)
{
    size_t stageLength = strlen(stage);
    for (int k = 0; k < summary->failureCount; k++) {
        const char *failure = summary->failures[k].name;
        if (strncmp(failure, stage, stageLength) == 0 && failure[stageLength] == ' ' &&
            strcmp(failure + stageLength + 1, name) == 0)
            return summary->failures[k].count;
    }
    return 0;
}

static void writeHistogram(const ClassSummary *summary, Text *out)
{
    textAppend(out, "\nTotals\n");
    for (int b = 0; b < summary->bins; b++) {
        textPrintf(out, "  %5.1f-%-5.1f %4d  ", b * summary->binWidth, (b + 1) * summary->binWidth,
                   summary->binCounts[b]);
        int graded = summary->graded;
        int bar = graded ? (summary->binCounts[b] * 40 + graded - 1) / graded : 0;
        for (int k = 0; k < bar; k++)
            textAppend(out, "#");
        textAppend(out, "\n");
    }
}

void writeSummaryText(const ClassSummary *summary, Text *out)
{
    textPrintf(out, "Batch of %d submission%s from ", summary->count, summary->count == 1 ? "" : "s");
    textAppend(out, summary->dir);
    /* "marked": every submission with marks, whatever its status (Status below counts each status). */
    textPrintf(out, " (seed %llu): %d marked", summary->seed, summary->graded);
    if (summary->upToDate)
        textPrintf(out, ", %d of them unchanged since the last run and not regraded", summary->upToDate);
    textAppend(out, "\n\n");
    textPrintf(out, "%-10s  %9s  %6s  %15s\n", "stage", "mean mark", "out of", "with full marks");
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageInParts(s, summary->parts))
            textPrintf(out, "%-10s  %9.2f  %6.2f  %14.0f%%\n", STAGES[s].id, summary->stageMean[s],
                       summary->stageMax[s], summary->stageFullPercent[s]);
    textPrintf(out, "%-10s  %9.2f  %6.2f\n", "total", summary->totalMean, summary->max);
    textPrintf(out, "\nStatus of the %d submission%s\n", summary->count, summary->count == 1 ? "" : "s");
    for (int k = 0; k < STATUS_KINDS; k++)
        if (summary->statusCounts[k])
            textPrintf(out, "  %-14s %d\n", SUBMISSION_STATUSES[k], summary->statusCounts[k]);
    if (summary->graderErrors)
        textPrintf(out, "  %-14s %d\n", "grader-error", summary->graderErrors);

    textAppend(out, "\nMost common failing checks\n");
    int shown = 0;
    for (int k = 0; k < summary->failureCount && shown < FAILING_CHECKS_SHOWN; k++) {
        const char *name = summary->failures[k].name;
        if (summary->failures[k].count == 0)
            continue; /* hinted about, never failed: not a record this grader writes */
        int stageLength = (int)strcspn(name, " ");
        textPrintf(out, "  %4d  [%.*s] %s\n", summary->failures[k].count, stageLength, name,
                   name[stageLength] ? name + stageLength + 1 : "");
        shown++;
    }
    if (shown == 0)
        textAppend(out, "  none\n");
    writeHistogram(summary, out);
}

void freeClassSummary(ClassSummary *summary)
{
    for (int k = 0; k < summary->failureCount; k++) {
        for (int h = 0; h < summary->failures[k].hintCount; h++)
            free(summary->failures[k].hints[h].hint);
        free(summary->failures[k].hints);
        free(summary->failures[k].name);
    }
    free(summary->failures);
    summary->failures = NULL;
    summary->failureCount = 0;
}

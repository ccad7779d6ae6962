/*
 * machine.c - the reports programs read: SPEC's JSON, Gradescope's and
 * PrairieLearn's results.json.
 */
#include <string.h>
#include "json.h"
#include "reports.h"

static const char *messageOf(const CheckResult *check)
{
    return check->passed || !check->message ? "" : check->message;
}

void writeJsonReport(const GradeResult *result, Text *out)
{
    textAppend(out, "{\"submission\": ");
    jsonString(out, result->submission);
    textAppend(out, ", \"score\": ");
    jsonNumber(out, result->score);
    textAppend(out, ", \"max_score\": ");
    jsonNumber(out, result->maxScore);
    textAppend(out, ",\n \"stages\": [");
    for (int s = 0, listed = 0; s < STAGE_COUNT; s++) {
        const StageResult *stage = &result->stages[s];
        if (!stageGraded(result, s))
            continue;
        textAppend(out, listed++ ? ",\n  {\"id\": " : "\n  {\"id\": ");
        jsonString(out, STAGES[s].id);
        textAppend(out, ", \"title\": ");
        jsonString(out, STAGES[s].title);
        textAppend(out, ", \"score\": ");
        jsonNumber(out, stage->score);
        textAppend(out, ", \"max_score\": ");
        jsonNumber(out, stage->maxScore);
        textAppend(out, ",\n   \"checks\": [");
        for (int c = 0; c < stage->checkCount; c++) {
            const CheckResult *check = &stage->checks[c];
            textAppend(out, c ? ",\n    {\"name\": " : "\n    {\"name\": ");
            jsonString(out, check->check->name);
            textPrintf(out, ", \"passed\": %s, \"score\": ", check->passed ? "true" : "false");
            jsonNumber(out, check->score);
            textAppend(out, ", \"max_score\": ");
            jsonNumber(out, check->maxScore);
            textAppend(out, ", \"message\": ");
            jsonString(out, messageOf(check));
            textAppend(out, "}");
        }
        textAppend(out, "]}");
    }
    textAppend(out, "]}\n");
}

/* The files section of the text report, as a summary for the top of the platform's page. */
static void summarise(const GradeResult *result, Text *summary)
{
    TextReportOptions plain = {0, 0, 0, NULL};
    Text full = {0};
    writeTextReport(result, &plain, &full);
    /* Only the files part: from "Files" to the first stage. */
    const char *start = strstr(full.data, "Files\n");
    const char *end = start ? strstr(start, "\n\n") : NULL;
    if (start && end)
        textAppendBytes(summary, start, (size_t)(end - start + 1));
    textPrintf(summary, "Total %.2f / %.2f\n", result->score, result->maxScore);
    textFree(&full);
}

/* Writes one check as a test of a platform's results.json. */
typedef void (*TestWriter)(Text *out, const CheckResult *check, int stage, int index);

/* Writes every check of every stage as a list of tests, comma-separated. */
static void writeTests(const GradeResult *result, Text *out, TestWriter writeTest)
{
    int number = 0;
    for (int s = 0; s < STAGE_COUNT; s++)
        for (int c = 0; c < result->stages[s].checkCount; c++) {
            textAppend(out, number++ ? ",\n  " : "\n  ");
            writeTest(out, &result->stages[s].checks[c], s, c);
        }
}

static void writeGradescopeTest(Text *out, const CheckResult *check, int stage, int index)
{
    textAppend(out, "{\"name\": ");
    jsonString(out, check->check->name);
    textPrintf(out, ", \"number\": \"%d.%d\", \"score\": ", stage + 1, index + 1);
    jsonNumber(out, check->score);
    textAppend(out, ", \"max_score\": ");
    jsonNumber(out, check->maxScore);
    textPrintf(out, ", \"status\": \"%s\", \"tags\": [", check->passed ? "passed" : "failed");
    jsonString(out, STAGES[stage].id);
    textAppend(out, "], \"output\": ");
    jsonString(out, messageOf(check));
    textAppend(out, ", \"visibility\": \"visible\"}");
}

static void writePrairieLearnTest(Text *out, const CheckResult *check, int stage, int index)
{
    (void)index;
    textAppend(out, "{\"name\": ");
    jsonString(out, check->check->name);
    textAppend(out, ", \"description\": ");
    jsonString(out, STAGES[stage].title);
    textAppend(out, ", \"points\": ");
    jsonNumber(out, check->score);
    textAppend(out, ", \"max_points\": ");
    jsonNumber(out, check->maxScore);
    textAppend(out, ", \"message\": ");
    jsonString(out, messageOf(check));
    textAppend(out, "}");
}

void writeGradescopeReport(const GradeResult *result, Text *out)
{
    Text summary = {0};
    summarise(result, &summary);
    textAppend(out, "{\"score\": ");
    jsonNumber(out, result->score);
    textAppend(out, ", \"output\": ");
    jsonString(out, summary.data);
    textAppend(out, ", \"visibility\": \"visible\", \"stdout_visibility\": \"hidden\",\n \"tests\": [");
    writeTests(result, out, writeGradescopeTest);
    textAppend(out, "]}\n");
    textFree(&summary);
}

void writePrairieLearnReport(const GradeResult *result, Text *out)
{
    Text summary = {0};
    summarise(result, &summary);
    textAppend(out, "{\"gradable\": true, \"score\": ");
    jsonNumber(out, result->maxScore > 0 ? result->score / result->maxScore : 0);
    textAppend(out, ", \"message\": ");
    jsonString(out, summary.data);
    textAppend(out, ",\n \"tests\": [");
    writeTests(result, out, writePrairieLearnTest);
    textAppend(out, "]}\n");
    textFree(&summary);
}

void writeMarksRecord(const GradeResult *result, Text *out)
{
    textPrintf(out, "status %s\n", statusName(result->status));
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageGraded(result, s))
            textPrintf(out, "score %s %.2f %.2f\n", STAGES[s].id, result->stages[s].score, result->stages[s].maxScore);
    textPrintf(out, "total %.2f %.2f\n", result->score, result->maxScore);
    for (int s = 0; s < STAGE_COUNT; s++)
        for (int c = 0; c < result->stages[s].checkCount; c++)
            if (!result->stages[s].checks[c].passed)
                textPrintf(out, "failed %s %s\n", STAGES[s].id, result->stages[s].checks[c].check->name);
}

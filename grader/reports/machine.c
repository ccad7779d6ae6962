/*
 * machine.c - the reports programs read: the JSON of handout/contracts.md,
 * section 4 (the instructor's, with everything), and Gradescope's and PrairieLearn's results.json (what
 * students read: hidden cases keep their inputs and answers to themselves).
 */
#include <string.h>
#include "core/json.h"
#include "reports/reports.h"

static const char *messageOf(const CheckResult *check)
{
    return check->passed || !check->message ? "" : check->message;
}

/* TRUE when a student may read everything about the check's cases. */
static int showsCases(const CheckResult *check, int revealHidden)
{
    return revealHidden || check->check->visibility == CASES_PUBLIC;
}

/* The message a student reads: everything for public cases, no input or answer for hidden ones. */
static const char *studentMessageOf(const CheckResult *check, int revealHidden)
{
    if (check->passed || !check->message)
        return "";
    if (showsCases(check, revealHidden))
        return check->message;
    return check->studentMessage ? check->studentMessage : "failed on hidden cases";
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
    TextReportOptions plain = {0, 0, 0, NULL, 1};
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

/* Writes one check as one or more tests of a platform's results.json; returns how many. */
typedef int (*TestWriter)(Text *out, const CheckResult *check, int stage, int index, int revealHidden);

/* Writes every check of every stage as a list of tests, comma-separated. */
static void writeTests(const GradeResult *result, Text *out, TestWriter writeTest, int revealHidden)
{
    int number = 0;
    for (int s = 0; s < STAGE_COUNT; s++)
        for (int c = 0; c < result->stages[s].checkCount; c++) {
            /* A check of a stage not asked for (--stage) is neither passed nor failed: not a test here. */
            if (result->stages[s].checks[c].notAsked)
                continue;
            textAppend(out, number ? ",\n  " : "\n  ");
            number += writeTest(out, &result->stages[s].checks[c], s, c, revealHidden);
        }
}

static void writeGradescopeTestFields(Text *out, const char *name, int stage, int index, double score,
                                      double maxScore, int passed, const char *output, const char *visibility)
{
    textAppend(out, "{\"name\": ");
    jsonString(out, name);
    textPrintf(out, ", \"number\": \"%d.%d\", \"score\": ", stage + 1, index + 1);
    jsonNumber(out, score);
    textAppend(out, ", \"max_score\": ");
    jsonNumber(out, maxScore);
    textPrintf(out, ", \"status\": \"%s\", \"tags\": [", passed ? "passed" : "failed");
    jsonString(out, STAGES[stage].id);
    textAppend(out, "], \"output\": ");
    jsonString(out, output);
    textPrintf(out, ", \"visibility\": \"%s\"}", visibility);
}

/*
 * A check is a test every student sees, with the message they may read. When
 * it failed on hidden cases, a second test worth nothing, hidden from students
 * (Gradescope shows "hidden" tests to instructors only), holds the whole
 * message, so that an instructor can answer a question about it.
 */
static int writeGradescopeTest(Text *out, const CheckResult *check, int stage, int index, int revealHidden)
{
    writeGradescopeTestFields(out, check->check->name, stage, index, check->score, check->maxScore, check->passed,
                              studentMessageOf(check, revealHidden), "visible");
    if (check->passed || !check->message || showsCases(check, revealHidden) || check->skipped)
        return 1;
    char name[600];
    formatText(name, sizeof name, "%s (the hidden case, for instructors)", check->check->name);
    textAppend(out, ",\n  ");
    writeGradescopeTestFields(out, name, stage, index, 0, 0, 0, check->message, "hidden");
    return 2;
}

static int writePrairieLearnTest(Text *out, const CheckResult *check, int stage, int index, int revealHidden)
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
    jsonString(out, studentMessageOf(check, revealHidden));
    textAppend(out, "}");
    return 1;
}

void writeGradescopeReport(const GradeResult *result, int revealHidden, Text *out)
{
    Text summary = {0};
    summarise(result, &summary);
    textAppend(out, "{\"score\": ");
    jsonNumber(out, result->score);
    textAppend(out, ", \"output\": ");
    jsonString(out, summary.data);
    textAppend(out, ", \"visibility\": \"visible\", \"stdout_visibility\": \"hidden\",\n \"tests\": [");
    writeTests(result, out, writeGradescopeTest, revealHidden);
    textAppend(out, "]}\n");
    textFree(&summary);
}

void writePrairieLearnReport(const GradeResult *result, int revealHidden, Text *out)
{
    Text summary = {0};
    summarise(result, &summary);
    textAppend(out, "{\"gradable\": true, \"score\": ");
    jsonNumber(out, result->maxScore > 0 ? result->score / result->maxScore : 0);
    textAppend(out, ", \"message\": ");
    jsonString(out, summary.data);
    textAppend(out, ",\n \"tests\": [");
    writeTests(result, out, writePrairieLearnTest, revealHidden);
    textAppend(out, "]}\n");
    textFree(&summary);
}

void writeMarksRecord(const GradeResult *result, Text *out)
{
    textPrintf(out, "status %s\n", statusName(result->status));
    /* One line each, so only line breaks need keeping out. */
    const char *who[2][2] = {{"student_id", result->studentId}, {"student_name", result->studentName}};
    for (int i = 0; i < 2; i++)
        if (who[i][1] && who[i][1][0])
            textPrintf(out, "%s %.*s\n", who[i][0], (int)strcspn(who[i][1], "\r\n"), who[i][1]);
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageGraded(result, s))
            textPrintf(out, "score %s %.2f %.2f\n", STAGES[s].id, result->stages[s].score, result->stages[s].maxScore);
    textPrintf(out, "total %.2f %.2f\n", result->score, result->maxScore);
    for (int s = 0; s < STAGE_COUNT; s++)
        for (int c = 0; c < result->stages[s].checkCount; c++) {
            const CheckResult *check = &result->stages[s].checks[c];
            if (check->passed || check->notAsked)
                continue;
            textPrintf(out, "failed %s %s\n", STAGES[s].id, check->check->name);
            /* The hint it gave, on one line: the class page counts which hints a failing check gives most. */
            if (check->hint) {
                textPrintf(out, "hint %s %s\t", STAGES[s].id, check->check->name);
                for (const char *h = check->hint; *h; h++)
                    textAppendBytes(out, *h == '\n' || *h == '\t' || *h == '\r' ? " " : h, 1);
                textAppend(out, "\n");
            }
        }
}

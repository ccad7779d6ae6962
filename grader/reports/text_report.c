/*
 * text_report.c - the text report, in the spirit of check50: a line per check, and
 * under a failure the few lines that say what to fix.
 */
#include <string.h>
#include "core/json.h"
#include "reports/reports.h"

#define DIAGNOSTIC_LINES 14
#define OUTPUT_LINES 12

static const char *paint(const TextReportOptions *options, const char *code)
{
    return options->color ? code : "";
}

int functionPassed(const GradeResult *result, FunctionId function)
{
    return result->verdicts[function] == FUNCTION_PASSED;
}

/* Appends the first lines of text, each indented. */
static void appendIndentedLines(Text *out, const char *text, size_t length, const char *indent, int limit)
{
    Text safe = {0};
    appendSafeText(&safe, text, length);
    const char *line = safe.data ? safe.data : "";
    int shown = 0;
    while (*line && shown < limit) {
        size_t lineLength = strcspn(line, "\n");
        textPrintf(out, "%s%.*s\n", indent, (int)lineLength, line);
        shown++;
        line += lineLength + (line[lineLength] == '\n');
    }
    if (*line)
        textPrintf(out, "%s[...]\n", indent);
    textFree(&safe);
}

static void writeFiles(const GradeResult *result, const TextReportOptions *options, Text *out)
{
    textAppend(out, "Files\n");
    if (result->note && result->note[0]) {
        textAppend(out, "  ");
        appendSafeText(out, result->note, strlen(result->note));
        textAppend(out, "\n");
    }
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        const FileBuild *file = &result->build.files[f];
        const char *name = STUDENT_FILE_NAMES[f];
        switch (file->outcome) {
        case FILE_COMPILED:
            textPrintf(out, "  %-12s compiled", name);
            if (file->warnings)
                textPrintf(out, ", %d warning%s (shown, never marked down)", file->warnings,
                           file->warnings == 1 ? "" : "s");
            textAppend(out, "\n");
            break;
        case FILE_NOT_SUBMITTED:
            textPrintf(out, "  %-12s not submitted: graded as the unedited skeleton file\n", name);
            break;
        case FILE_SKIPPED:
            if (options->onPlatform)
                textPrintf(out, "  %-12s not graded in this assignment (it is Part 2's file)\n", name);
            else
                textPrintf(out, "  %-12s not graded here (Part 2: --part 2 or --part all grades it)\n", name);
            break;
        case FILE_FAILED:
        case FILE_REFUSED:
            textPrintf(out, "  %-12s %sNOT GRADED%s: ", name, paint(options, "\033[31m"), paint(options, "\033[0m"));
            appendSafeText(out, file->reason, strlen(file->reason));
            textAppend(out, "\n               the checks of its functions score 0; the other files are graded as usual\n");
            break;
        }
        if (file->definesMain)
            textPrintf(out, "               %s defines main(); the grader ignores it (the engine has its own)\n", name);
        if (file->providedNames[0])
            textPrintf(out, "               carries its own copies of the kit's %s (as files of the 2015 kit did): "
                            "the kit's are used instead, so they neither earn nor cost marks\n", file->providedNames);
        if (file->undefinedNames[0])
            textPrintf(out, "               uses %s, which neither the kit nor the C library defines: "
                            "a function that uses it cannot work\n", file->undefinedNames);
        if (file->staticNames[0])
            textPrintf(out, "               declares %s static, which the kit's headers do not: only code in "
                            "the same file can call it\n", file->staticNames);
        if (file->renamedNames[0])
            textPrintf(out, "               declares %s with a different signature from the kit's headers\n",
                       file->renamedNames);
        if (file->diagnostics && (file->outcome != FILE_COMPILED || file->warnings))
            appendIndentedLines(out, file->diagnostics, strlen(file->diagnostics), "      | ", DIAGNOSTIC_LINES);
    }
    textAppend(out, "\n");
}

/* In the self-check, the function this one calls that failed its own checks, if any (one not run never counts). */
static int failedPrerequisite(const GradeResult *result, FunctionId function)
{
    FunctionId prerequisites[8];
    int count = functionPrerequisites(function, prerequisites, 8);
    for (int i = 0; i < count; i++)
        if (result->verdicts[prerequisites[i]] == FUNCTION_FAILED)
            return prerequisites[i];
    return -1;
}

static void writeCheck(const GradeResult *result, const CheckResult *check, const TextReportOptions *options,
                       Text *out)
{
    const char *label = check->passed ? "PASS" : check->skipped ? "SKIP" : "FAIL";
    const char *color = check->passed ? "\033[32m" : check->skipped ? "\033[33m" : "\033[31m";
    textPrintf(out, "  %s%s%s  %s", paint(options, color), label, paint(options, "\033[0m"), check->check->name);
    int width = (int)strlen(check->check->name);
    textPrintf(out, "%*s", width < 66 ? 66 - width : 1, "");
    if (check->passed)
        textPrintf(out, "%5.2f\n", check->maxScore);
    else
        textPrintf(out, "%5.2f / %.2f\n", check->score, check->maxScore);
    if (check->passed || !check->message)
        return;
    int blocker = options->selfCheck ? failedPrerequisite(result, check->check->function) : -1;
    if (blocker >= 0 && !check->skipped) {
        textPrintf(out, "        fix %s first (%s): %s uses it, and it fails its own checks\n",
                   STUDENT_FUNCTIONS[blocker].name, STAGES[STUDENT_FUNCTIONS[blocker].stage].title,
                   STUDENT_FUNCTIONS[check->check->function].name);
        return;
    }
    appendIndentedLines(out, check->message, strlen(check->message), "        ", 12);
}

static void writeOutputs(const GradeResult *result, const TextReportOptions *options, Text *out)
{
    size_t total = 0;
    for (int f = 0; f < FUNCTION_COUNT; f++)
        total += result->output[f].total;
    if (total == 0)
        return;
    if (!options->showOutput) {
        textPrintf(out, "Your code printed %zu bytes while it was checked (not shown; %s shows the first "
                        "lines). Printing is harmless: it never changes a mark.\n\n",
                   total, options->selfCheck ? "leaving out --quiet-output" : "--show-output");
        return;
    }
    textAppend(out, "What your code printed while it was checked (escaped; printing never changes a mark)\n");
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        const Capture *output = &result->output[f];
        if (!output->total)
            continue;
        textPrintf(out, "  in %s (%zu bytes):\n", STUDENT_FUNCTIONS[f].name, output->total);
        appendIndentedLines(out, output->text, output->length, "      | ", OUTPUT_LINES);
    }
    textAppend(out, "\n");
}

void writeTextReport(const GradeResult *result, const TextReportOptions *options, Text *out)
{
    textAppend(out, options->selfCheck ? "Ray caster self-check (the public checks): " : "Ray caster grader: ");
    appendSafeText(out, result->submission, strlen(result->submission));
    if (options->selfCheck)
        textAppend(out, "\n\n");
    else
        textPrintf(out, "  (seed %llu)\n\n", (unsigned long long)result->seed);
    writeFiles(result, options, out);
    int anyFailed = 0;
    for (int s = 0; s < STAGE_COUNT; s++) {
        const StageResult *stage = &result->stages[s];
        if (!stage->checkCount || (result->onlyStage >= 0 && result->onlyStage != s))
            continue;
        int width = (int)strlen(STAGES[s].title);
        textPrintf(out, "%s%s%s%*s%5.2f / %.2f\n", paint(options, "\033[1m"), STAGES[s].title,
                   paint(options, "\033[0m"), width < 74 ? 74 - width : 1, "", stage->score, stage->maxScore);
        for (int c = 0; c < stage->checkCount; c++) {
            writeCheck(result, &stage->checks[c], options, out);
            anyFailed |= !stage->checks[c].passed;
        }
        textAppend(out, "\n");
    }
    writeOutputs(result, options, out);
    if (anyFailed && options->compareHint)
        textPrintf(out, "To see where your rays depart from the reference, in pictures: %s\n\n", options->compareHint);
    if (result->onlyStage < 0)
        textPrintf(out, "%sTotal%s%69s%5.2f / %.2f\n", paint(options, "\033[1m"), paint(options, "\033[0m"), "",
                   result->score, result->maxScore);
    textPrintf(out, "(built in %.2f s, checked in %.2f s)\n", result->buildSeconds, result->runSeconds);
}

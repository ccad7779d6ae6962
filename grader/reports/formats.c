/*
 * formats.c - the table of report formats (formats.h) and what grade and
 * ./check derive from it: finding a format by name, its usage errors, and
 * the help texts that list the formats.
 */
#include <string.h>
#include "core/options.h"
#include "reports/formats.h"

/* How long a line of --help's text may be, after its column of options. */
#define HELP_TEXT_WIDTH 70

/* The writers of the table: each report's own function, given what it needs of the settings. */

static void writeText(const GradeResult *result, const ReportSettings *settings, Text *out)
{
    writeTextReport(result, settings->text, out);
}

static void writeJson(const GradeResult *result, const ReportSettings *settings, Text *out)
{
    (void)settings;
    writeJsonReport(result, out);
}

static void writeGradescope(const GradeResult *result, const ReportSettings *settings, Text *out)
{
    writeGradescopeReport(result, settings->revealHidden, out);
}

static void writePrairieLearn(const GradeResult *result, const ReportSettings *settings, Text *out)
{
    writePrairieLearnReport(result, settings->revealHidden, out);
}

static void writeMarks(const GradeResult *result, const ReportSettings *settings, Text *out)
{
    (void)settings;
    writeMarksRecord(result, out);
}

/* The first offered where grade or ./check is given no --format is its default. */
const ReportFormat REPORT_FORMATS[] = {
    {"text", writeText, .forPeople = 1, .fileName = "report.txt", .offered = FORMAT_FOR_GRADE | FORMAT_FOR_SELF_CHECK,
     .about = "a report to act on (the default)"},
    {"json", writeJson, .fileName = "result.json", .offered = FORMAT_FOR_GRADE | FORMAT_FOR_SELF_CHECK,
     .about = "one object, as handout/contracts.md says"},
    {"gradescope", writeGradescope, .studentsRead = 1, .fileName = "results.json", .offered = FORMAT_FOR_GRADE,
     .about = "Gradescope's results.json"},
    {"prairielearn", writePrairieLearn, .studentsRead = 1, .offered = FORMAT_FOR_GRADE,
     .about = "PrairieLearn's results.json"},
    {"marks", writeMarks, .fileName = "marks.txt", .about = "the batch's record of the submission's marks"},
};
const int REPORT_FORMAT_COUNT = (int)(sizeof REPORT_FORMATS / sizeof REPORT_FORMATS[0]);

/* TRUE when the format is offered where and, unless studentsRead is -1, its studentsRead is that. */
static int formatChosen(const ReportFormat *format, unsigned where, int studentsRead)
{
    return (format->offered & where) && (studentsRead < 0 || format->studentsRead == studentsRead);
}

const ReportFormat *defaultReportFormat(unsigned where)
{
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (formatChosen(&REPORT_FORMATS[i], where, -1))
            return &REPORT_FORMATS[i];
    return NULL;
}

const ReportFormat *findReportFormat(const char *name, unsigned where)
{
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (formatChosen(&REPORT_FORMATS[i], where, -1) && strcmp(REPORT_FORMATS[i].name, name) == 0)
            return &REPORT_FORMATS[i];
    return NULL;
}

void nameReportFormats(unsigned where, int studentsRead, const char *separator, const char *last, char *text,
                       size_t size)
{
    int count = 0, written = 0;
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        count += formatChosen(&REPORT_FORMATS[i], where, studentsRead);
    text[0] = '\0';
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (formatChosen(&REPORT_FORMATS[i], where, studentsRead)) {
            size_t used = strlen(text);
            formatText(text + used, size - used, "%s%s", written == 0 ? "" : written == count - 1 ? last : separator,
                       REPORT_FORMATS[i].name);
            written++;
        }
}

/* Stores the format of that name offered where into *format, or refuses the value with the names it takes. */
static int parseFormatFor(unsigned where, const char *value, void *format, char *takes, size_t takesSize)
{
    const ReportFormat *found = findReportFormat(value, where);
    if (found) {
        *(const ReportFormat **)format = found;
        return 0;
    }
    char names[256];
    nameReportFormats(where, -1, ", ", " or ", names, sizeof names);
    return refuseValue(takes, takesSize, names);
}

int parseGradeFormat(const char *value, void *format, char *takes, size_t takesSize)
{
    return parseFormatFor(FORMAT_FOR_GRADE, value, format, takes, takesSize);
}

int parseSelfCheckFormat(const char *value, void *format, char *takes, size_t takesSize)
{
    return parseFormatFor(FORMAT_FOR_SELF_CHECK, value, format, takes, takesSize);
}

void describeReportFormats(unsigned where, char *text, size_t size)
{
    int width = 0, hidden = 0;
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (formatChosen(&REPORT_FORMATS[i], where, -1)) {
            int length = (int)strlen(REPORT_FORMATS[i].name);
            width = length > width ? length : width;
            hidden |= REPORT_FORMATS[i].studentsRead;
        }
    text[0] = '\0';
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (formatChosen(&REPORT_FORMATS[i], where, -1)) {
            size_t used = strlen(text);
            formatText(text + used, size - used, "%s%-*s  %s%s", used ? "\n" : "", width, REPORT_FORMATS[i].name,
                       REPORT_FORMATS[i].about, REPORT_FORMATS[i].studentsRead ? ", which students read" : "");
        }
    if (hidden) {
        char names[256];
        nameReportFormats(where, 1, ", ", " and ", names, sizeof names);
        size_t used = strlen(text);
        formatText(text + used, size - used, "\n(%s leave out the hidden cases' inputs and answers)", names);
    }
}

/* Breaks text's lines (in place) at the last space before each would pass width characters. */
static void wrapLines(char *text, size_t width)
{
    char *lineStart = text, *lastSpace = NULL;
    for (char *at = text; *at; at++) {
        if (*at == '\n') {
            lineStart = at + 1;
            lastSpace = NULL;
            continue;
        }
        if (*at == ' ')
            lastSpace = at;
        if ((size_t)(at - lineStart) >= width && lastSpace) {
            *lastSpace = '\n';
            lineStart = lastSpace + 1;
            lastSpace = NULL;
        }
    }
}

void describeReportFolder(char *text, size_t size)
{
    int count = 0, written = 0;
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        count += REPORT_FORMATS[i].fileName != NULL;
    formatText(text, size, "write");
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++)
        if (REPORT_FORMATS[i].fileName) {
            size_t used = strlen(text);
            formatText(text + used, size - used, "%s%s (%s)", written == 0 ? " " : written == count - 1 ? " and " : ", ",
                       REPORT_FORMATS[i].fileName, REPORT_FORMATS[i].name);
            written++;
        }
    size_t used = strlen(text);
    formatText(text + used, size - used, " into OUT instead of printing (what a batch does)");
    wrapLines(text, HELP_TEXT_WIDTH);
}

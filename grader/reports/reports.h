/*
 * reports.h - one graded submission, written for people and for programs:
 * the text report a student acts on, the JSON of handout/contracts.md
 * (section 4), the results.json files of
 * Gradescope and PrairieLearn, and a batch's record (formats.h is their table).
 *
 * Nothing the student's code printed goes into a report unescaped; in the
 * instructor's reports it is left out unless asked for.
 */
#ifndef GRADER_REPORTS_H
#define GRADER_REPORTS_H

#include "grading/grading.h"
#include "core/paths.h"
#include "core/text_buffer.h"

typedef struct {
    int color;        /* ANSI colours for PASS and FAIL */
    int showOutput;   /* include (escaped) what the code printed */
    int selfCheck;    /* the student kit: public checks, stages on the student's own earlier stages */
    const char *compareHint; /* where comparison pictures are, or how to make them; NULL for none */
    int onPlatform;   /* a platform's page for students: no grader flags, which they cannot give */
} TextReportOptions;

void writeTextReport(const GradeResult *result, const TextReportOptions *options, Text *out);
void writeJsonReport(const GradeResult *result, Text *out);
/*
 * The platforms' reports are what students read: a check on hidden cases
 * shows its name, marks, what went wrong (a crash, a hang) and its hint, but
 * not its inputs or answers, unless revealHidden. Public cases show everything.
 */
void writeGradescopeReport(const GradeResult *result, int revealHidden, Text *out);
void writePrairieLearnReport(const GradeResult *result, int revealHidden, Text *out);

/*
 * The batch's record of one submission, a line a fact:
 *   status graded | student_id ID | student_name NAME | score linalg 2 | ... | total 10 |
 *   failed linalg NAME OF CHECK
 *   | hint linalg NAME OF CHECK<tab>the hint it gave (after its failed line, when it gave one)
 */
void writeMarksRecord(const GradeResult *result, Text *out);

/*
 * Writes into dir the file of each format that has one (formats.h; those
 * students read, as above). Returns 0, or -1 with a message.
 */
int writeReportFolder(const GradeResult *result, const char *dir, int revealHidden, char *error, size_t errorSize);

/* The command that draws the submission's comparison, for the text report: the words and the submission's path. */
#define COMPARE_HINT_LIMIT (PATH_LIMIT + 256)
void writeCompareHint(const GradeResult *result, char *hint, size_t size);

/* TRUE when every check of the function passed (FALSE for one that was not run). */
int functionPassed(const GradeResult *result, FunctionId function);

#endif

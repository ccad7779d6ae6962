/*
 * classpage.c - index.html, written from the batch's numbers (summary.h).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "batch/classpage.h"
#include "batch/outfolder.h"
#include "core/files.h"
#include "batch/frames.h"
#include "html/html.h"
#include "core/paths.h"

#define HINTS_SHOWN 3       /* of one failing check: the ones given most */
#define BAR_PIXELS 300      /* the histogram's longest bar */

/* The member's report folder as a path inside OUT (the batch makes it OUT/NAME). */
static const char *insideOut(const char *outDir, const char *reportDir)
{
    size_t length = strlen(outDir);
    if (strncmp(reportDir, outDir, length) == 0 && reportDir[length] == '/')
        return reportDir + length + 1;
    const char *slash = strrchr(reportDir, '/');
    return slash ? slash + 1 : reportDir;
}

/* Appends href="FOLDER/FILE..." for a file inside a member's report folder. */
static void linkTo(Text *out, const char *folder, const char *file, const char *more)
{
    const char *components[3] = {folder, file, more};
    textAppend(out, "href=\"");
    htmlLink(out, components, more ? 3 : 2);
    textAppend(out, "\"");
}

static int fileExists(const char *dir, const char *a, const char *b)
{
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/%s/%s", dir, a, b);
    return access(path, R_OK) == 0;
}

static void writeStages(Text *out, const ClassSummary *summary)
{
    textAppend(out, "<h2>Stages</h2>\n<table id=\"stages\">\n<tr><th>stage</th><th></th><th class=\"number\">mean</th>"
                    "<th class=\"number\">of</th><th class=\"number\">full marks</th></tr>\n");
    for (int s = 0; s < STAGE_COUNT; s++) {
        if (!stageInParts(s, summary->parts))
            continue;
        textPrintf(out, "<tr><td>%s</td><td>", STAGES[s].id);
        htmlText(out, STAGES[s].title);
        textPrintf(out, "</td><td class=\"number\">%.2f</td><td class=\"number\">%.2f</td>"
                        "<td class=\"number\">%.0f%%</td></tr>\n",
                   summary->stageMean[s], summary->stageMax[s], summary->stageFullPercent[s]);
    }
    textPrintf(out, "<tr><td>total</td><td></td><td class=\"number\">%.2f</td><td class=\"number\">%.2f</td>"
                    "<td></td></tr>\n</table>\n",
               summary->totalMean, summary->max);
    textAppend(out, "<table id=\"statuses\">\n<tr><th>status</th><th class=\"number\">submissions</th></tr>\n");
    for (int k = 0; k < STATUS_KINDS; k++)
        if (summary->statusCounts[k])
            textPrintf(out, "<tr><td>%s</td><td class=\"number\">%d</td></tr>\n", SUBMISSION_STATUSES[k],
                       summary->statusCounts[k]);
    if (summary->graderErrors)
        textPrintf(out, "<tr><td>grader-error</td><td class=\"number\">%d</td></tr>\n", summary->graderErrors);
    textAppend(out, "</table>\n");
}

static void writeHistogram(Text *out, const ClassSummary *summary)
{
    textAppend(out, "<h2>Totals</h2>\n<table id=\"histogram\">\n<tr><th>marks</th><th class=\"number\">submissions</th>"
                    "<th></th></tr>\n");
    for (int b = 0; b < summary->bins; b++) {
        int count = summary->binCounts[b];
        int pixels = summary->graded ? (count * BAR_PIXELS + summary->graded - 1) / summary->graded : 0;
        textPrintf(out, "<tr><td>%.1f-%.1f</td><td class=\"number\">%d</td><td><span class=\"bar\" "
                        "style=\"width: %dpx\"></span></td></tr>\n",
                   b * summary->binWidth, (b + 1) * summary->binWidth, count, pixels);
    }
    textAppend(out, "</table>\n");
}

/* The check of that "stage name", for its own hint when no submission's report gave one. */
static const Check *findNamedCheck(const CheckSet *set, const char *name)
{
    for (int i = 0; i < set->count; i++) {
        const char *stage = STAGES[STUDENT_FUNCTIONS[set->checks[i].function].stage].id;
        size_t length = strlen(stage);
        if (strncmp(name, stage, length) == 0 && name[length] == ' ' && strcmp(name + length + 1, set->checks[i].name) == 0)
            return &set->checks[i];
    }
    return NULL;
}

static void writeFailing(Text *out, const ClassSummary *summary, const CheckSet *set)
{
    textAppend(out, "<h2>Most common failing checks</h2>\n");
    int shown = 0;
    for (int k = 0; k < summary->failureCount && shown < FAILING_CHECKS_SHOWN; k++) {
        const FailureCount *failure = &summary->failures[k];
        if (failure->count == 0)
            continue;
        if (shown++ == 0)
            textAppend(out, "<table id=\"failing\">\n<tr><th class=\"number\">submissions</th><th>stage</th>"
                            "<th>check</th><th>hints given</th></tr>\n");
        int stageLength = (int)strcspn(failure->name, " ");
        textPrintf(out, "<tr><td class=\"number\">%d</td><td>", failure->count);
        htmlEscape(out, failure->name, (size_t)stageLength);
        textAppend(out, "</td><td>");
        htmlText(out, failure->name[stageLength] ? failure->name + stageLength + 1 : "");
        textAppend(out, "</td><td>");
        for (int h = 0; h < failure->hintCount && h < HINTS_SHOWN; h++) {
            textAppend(out, h ? "<br>" : "");
            htmlText(out, failure->hints[h].hint);
            textPrintf(out, " <span class=\"note\">(%d)</span>", failure->hints[h].count);
        }
        const Check *check = failure->hintCount ? NULL : findNamedCheck(set, failure->name);
        if (check && check->hint) {
            textAppend(out, "<span class=\"note\">no mistake named; the check's general hint:</span> ");
            htmlText(out, check->hint);
        }
        textAppend(out, "</td></tr>\n");
    }
    textAppend(out, shown ? "</table>\n" : "<p>None: every graded submission passed every check.</p>\n");
}

static void writeChecks(Text *out, const ClassSummary *summary, const CheckSet *set)
{
    textAppend(out, "<h2>Checks</h2>\n<table id=\"checks\">\n<tr><th>stage</th><th>check</th><th>id</th>"
                    "<th class=\"number\">failed</th><th class=\"number\">passed</th></tr>\n");
    for (int i = 0; i < set->count; i++) {
        const Check *check = &set->checks[i];
        const char *stage = STAGES[STUDENT_FUNCTIONS[check->function].stage].id;
        int failed = failuresOfCheck(summary, stage, check->name);
        int passed = summary->graded > failed ? summary->graded - failed : 0;
        textPrintf(out, "<tr><td>%s</td><td>", stage);
        htmlText(out, check->name);
        textAppend(out, "</td><td>");
        htmlText(out, check->id);
        textPrintf(out, "</td><td class=\"number\">%d</td><td class=\"number\">%.0f%%</td></tr>\n", failed,
                   summary->graded ? 100.0 * passed / summary->graded : 0);
    }
    textAppend(out, "</table>\n");
}

/* The student's frame beside the reference's, or why there is none. */
static void writeFrames(Text *out, const char *outDir, const ClassMember *member, const char *folder)
{
    textAppend(out, "<td>");
    if (fileExists(member->reportDir, FRAMES_FOLDER, "student-scene.png") &&
        fileExists(member->reportDir, FRAMES_FOLDER, "reference-scene.png")) {
        static const char *const pictures[2][2] = {{"student-scene.png", "their frame"},
                                                   {"reference-scene.png", "the reference's frame"}};
        for (int p = 0; p < 2; p++) {
            textAppend(out, "<a ");
            linkTo(out, folder, FRAMES_FOLDER, "diff-scene.png");
            textAppend(out, "><img ");
            textAppend(out, "src=\"");
            const char *components[3] = {folder, FRAMES_FOLDER, pictures[p][0]};
            htmlLink(out, components, 3);
            textPrintf(out, "\" alt=\"%s\"></a> ", pictures[p][1]);
        }
        textAppend(out, "<br><a ");
        linkTo(out, folder, FRAMES_FOLDER, "summary.txt");
        textAppend(out, ">what differs</a>");
    } else {
        char path[PATH_LIMIT];
        formatPath(path, sizeof path, "%s/%s/%s", member->reportDir, FRAMES_FOLDER, FRAMES_ERROR_FILE);
        char *why = readWholeFile(path, 600, NULL);
        textAppend(out, "<span class=\"note\">no frame");
        if (why) {
            textAppend(out, ": ");
            htmlText(out, why);
        }
        textAppend(out, "</span>");
        free(why);
    }
    (void)outDir;
    textAppend(out, "</td>");
}

static void writeStudents(Text *out, const ClassSummary *summary, int withFrames, const char *outDir)
{
    textAppend(out, "<h2>Submissions</h2>\n<table id=\"students\">\n<tr><th>submission</th>");
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageInParts(s, summary->parts))
            textPrintf(out, "<th class=\"number\">%s</th>", STAGES[s].id);
    textAppend(out, "<th class=\"number\">total</th><th>status</th><th>student id</th><th>student name</th>"
                    "<th>reports</th>");
    textAppend(out, withFrames ? "<th>their frame and the reference's</th></tr>\n" : "</tr>\n");
    for (int i = 0; i < summary->count; i++) {
        const ClassMember *member = &summary->members[i];
        const char *folder = insideOut(outDir, member->reportDir);
        textAppend(out, "<tr><td>");
        htmlText(out, member->name);
        textAppend(out, "</td>");
        for (int s = 0; s < STAGE_COUNT; s++) {
            if (!stageInParts(s, summary->parts))
                continue;
            if (member->haveMarks)
                textPrintf(out, "<td class=\"number\">%.2f</td>", member->scores[s]);
            else
                textAppend(out, "<td></td>");
        }
        if (member->haveMarks) {
            textPrintf(out, "<td class=\"number\">%.2f</td><td>", member->total);
            htmlText(out, member->status);
            textAppend(out, "</td>");
        } else
            textAppend(out, "<td></td><td class=\"low\">grader-error</td>");
        textAppend(out, "<td>");
        htmlText(out, member->studentId);
        textAppend(out, "</td><td>");
        htmlText(out, member->studentName);
        textAppend(out, "</td><td>");
        static const char *const reports[] = {"report.txt", "result.json"};
        for (int r = 0; r < 2; r++)
            if (fileExists(outDir, folder, reports[r])) {
                textAppend(out, "<a ");
                linkTo(out, folder, reports[r], NULL);
                textPrintf(out, ">%s</a> ", reports[r]);
            }
        textAppend(out, "</td>");
        if (withFrames)
            writeFrames(out, outDir, member, folder);
        textAppend(out, "</tr>\n");
    }
    textAppend(out, "</table>\n");
}

int writeClassPage(const ClassSummary *summary, const CheckSet *set, int withFrames, int similarityNow,
                   const char *outDir, char *error, size_t errorSize)
{
    Text out = {0};
    htmlPageStart(&out, "Class results");
    textAppend(&out, "<h1>Class results</h1>\n<p>");
    textPrintf(&out, "%d submission%s from ", summary->count, summary->count == 1 ? "" : "s");
    htmlText(&out, summary->dir);
    textPrintf(&out, " (seed %llu): %d graded", summary->seed, summary->graded);
    if (summary->upToDate)
        textPrintf(&out, ", %d of them unchanged since the last run and not regraded", summary->upToDate);
    textAppend(&out, ".</p>\n<p><a href=\"marks.csv\">marks.csv</a> · <a href=\"summary.txt\">summary.txt</a>");
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/similarity.html", outDir);
    if (access(path, R_OK) == 0)
        textPrintf(&out, " · <a href=\"similarity.html\">similar submissions</a>%s",
                   similarityNow ? "" : " <span class=\"note\">(from an earlier run)</span>");
    textAppend(&out, "</p>\n");
    writeHistogram(&out, summary);
    writeStages(&out, summary);
    writeFailing(&out, summary, set);
    writeChecks(&out, summary, set);
    writeStudents(&out, summary, withFrames, outDir);
    htmlPageEnd(&out);
    joinPath(path, sizeof path, outDir, CLASS_PAGE_FILE);
    int failed = writeFileAtomically(path, out.data, out.length);
    if (failed)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&out);
    return failed ? -1 : 0;
}

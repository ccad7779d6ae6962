/*
 * folder.c - every report of one submission, written into a folder as a
 * batch keeps them: report.txt, result.json, results.json and marks.txt,
 * each file atomically.
 */
#include <errno.h>
#include <string.h>
#include "core/files.h"
#include "reports/reports.h"
#include "core/paths.h"

void writeCompareHint(const GradeResult *result, char *hint, size_t size)
{
    formatText(hint, size, "build/grade --compare %s%s --out compare-out, then open compare-out/diff-scene.png, "
                           "compare-out/diff-map.png and compare-out/rays.csv",
               result->submission, result->parts == PART_2 ? " --part 2" : result->parts == PARTS_ALL ? " --part all" : "");
}

int writeReportFolder(const GradeResult *result, const char *dir, int revealHidden, char *error, size_t errorSize)
{
    if (makeDirectories(dir) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", dir, strerror(errno));
        return -1;
    }
    char hint[COMPARE_HINT_LIMIT];
    writeCompareHint(result, hint, sizeof hint);
    TextReportOptions plain = {0, 0, 0, hint, 0};
    static const char *const names[] = {"report.txt", "result.json", "results.json", "marks.txt"};
    for (int i = 0; i < 4; i++) {
        Text out = {0};
        if (i == 0)
            writeTextReport(result, &plain, &out);
        else if (i == 1)
            writeJsonReport(result, &out);
        else if (i == 2)
            writeGradescopeReport(result, revealHidden, &out);
        else
            writeMarksRecord(result, &out);
        char path[PATH_LIMIT];
        joinPath(path, sizeof path, dir, names[i]);
        int failed = writeFileAtomically(path, out.data, out.length);
        textFree(&out);
        if (failed) {
            formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
            return -1;
        }
    }
    return 0;
}


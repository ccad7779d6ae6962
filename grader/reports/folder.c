/*
 * folder.c - every report of one submission, written into a folder as a
 * batch keeps them: the file of each format that has one (formats.h), each
 * file atomically.
 */
#include <errno.h>
#include <string.h>
#include "core/files.h"
#include "reports/formats.h"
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
    const ReportSettings settings = {&plain, revealHidden};
    for (int i = 0; i < REPORT_FORMAT_COUNT; i++) {
        const ReportFormat *format = &REPORT_FORMATS[i];
        if (!format->fileName)
            continue;
        Text out = {0};
        format->write(result, &settings, &out);
        char path[PATH_LIMIT];
        joinPath(path, sizeof path, dir, format->fileName);
        int failed = writeFileAtomically(path, out.data, out.length);
        textFree(&out);
        if (failed) {
            formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
            return -1;
        }
    }
    return 0;
}


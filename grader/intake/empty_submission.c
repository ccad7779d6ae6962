/*
 * empty_submission.c - the one-line refusal of empty_submission.h: the
 * folder is read as --batch would read it, and the submissions in it that
 * hold student files are counted.
 */
#include <string.h>
#include "core/functions.h"
#include "core/text_buffer.h"
#include "intake/classlayout.h"
#include "intake/empty_submission.h"

int isEmptySubmission(const char *dir, const LocatedSubmission *located, const char *scratch, char *message,
                      size_t size)
{
    /* A folder too deep for its files' paths is the grading's to report (it says by how much). */
    size_t longest = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        longest = strlen(STUDENT_FILE_NAMES[f]) > longest ? strlen(STUDENT_FILE_NAMES[f]) : longest;
    char tooLong[300];
    if (holdsStudentFiles(located->dir) || checkPathRoom(located->dir, 1 + longest, tooLong, sizeof tooLong) != 0)
        return 0;
    ClassList list;
    char error[PATH_LIMIT], classScratch[PATH_LIMIT];
    int withFiles = 0;
    memset(&list, 0, sizeof list);
    if (joinPath(classScratch, sizeof classScratch, scratch, "class") == 0 &&
        findClassSubmissions(dir, NULL, classScratch, &list, error, sizeof error) == 0)
        for (int i = 0; i < list.count; i++)
            withFiles += !list.items[i].problem[0] && holdsStudentFiles(list.items[i].source);
    if (withFiles)
        formatText(message, size, "%s holds no student files of its own, but a class of %d submission%s with "
                   "some (%s): grade %s with --batch %s --out OUT", dir, withFiles, withFiles == 1 ? "" : "s",
                   list.layout, withFiles == 1 ? "it" : "them", dir);
    else if (located->note[0])
        formatText(message, size, "%s holds no student file to grade: %s", dir, located->note);
    else
        formatText(message, size, "%s holds none of linalg.c, player.c, raycaster.c and renderer.c (at its top, in "
                   "a folder inside it or in an archive in it): nothing to grade", dir);
    freeClassList(&list);
    return 1;
}

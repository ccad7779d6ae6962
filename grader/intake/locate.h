/*
 * locate.h - finding a student's files in what they handed in: at the top
 * of their folder (the usual case), in a folder inside it (a zipped folder,
 * as Gradescope and learning systems unpack one), or inside an archive they
 * uploaded. Wherever they are found, the report says so; where none can be
 * taken, it says why, so that a 0 never comes without a word.
 */
#ifndef GRADER_LOCATE_H
#define GRADER_LOCATE_H

#include <stddef.h>
#include "core/paths.h"

typedef struct {
    char dir[PATH_LIMIT]; /* the folder to grade */
    char note[1200];      /* "" when the files were at the top; else where they were, or why none */
} LocatedSubmission;

/*
 * Finds the student's files in submission (a folder, or an archive file).
 * Where a student file is missing but one file is that file renamed
 * (recognizeStudentFile), the files are graded from a copy in scratch under
 * their own names, and the note says which were renamed.
 * An archive is unpacked into scratch, which is made for it (the caller
 * removes it). Never fails: what could not be done is in the note, and dir
 * is then the submission itself (so that its files count as missing).
 */
void locateSubmission(const char *submission, const char *scratch, LocatedSubmission *located);

/*
 * Which student file a file's name is, as learning systems and browsers
 * rename them: "linalg.c" itself (upload 0), a later upload "linalg-2.c"
 * (Canvas) or "linalg (2).c" (a browser's second download), in any case
 * ("Linalg.c"), with ".txt" added ("linalg.c.txt"). Sets *upload (0, or N)
 * and *renamed (TRUE for any name but "linalg.c" and "linalg-N.c"). Returns
 * the file's index in STUDENT_FILE_NAMES, or -1 for none.
 */
int recognizeStudentFile(const char *name, long *upload, int *renamed);

/* TRUE when dir holds any of the four student files at its top. */
int holdsStudentFiles(const char *dir);

/* TRUE for names a search passes over: hidden ones and macOS's __MACOSX. */
int isIgnoredName(const char *name);

/* Removes a scratch folder and everything in it, never following links. Returns 0, or -1. */
int removeTree(const char *path);

#endif

/*
 * classlayout.h - the submissions in a class's folder, or in a download of
 * one, as learning systems lay them out:
 *
 *   a folder per student   any names; Moodle's "Name_ID_assignsubmission_file_";
 *                          Gradescope's export (submission_NNN/ beside submission_metadata.yml)
 *   an archive per student "name.zip", "name.tar.gz": graded from inside
 *   flat files             Canvas's "name_userid_subid_linalg.c", where "linalg-1.c",
 *                          "linalg-2.c" are later uploads (the latest wins); Moodle's
 *                          "Name_ID_assignsubmission_file_linalg.c"
 *
 * A .zip or .tar.gz of any of these is unpacked first (archive.h), and a
 * folder that only wraps the class is looked into. The batch's own output
 * folder is never a submission, wherever it is. Each student's files are
 * then found inside their submission (locate.h), with a note when they were
 * not plainly at its top. One whose path would not fit PATH_LIMIT is still
 * listed, with the problem, so that it is reported rather than left out.
 */
#ifndef GRADER_CLASSLAYOUT_H
#define GRADER_CLASSLAYOUT_H

#include <stddef.h>
#include "intake/locate.h"

typedef struct {
    char *name;                     /* marks.csv's first column: the folder's name, or the flat files' student */
    char *archive;                  /* an archive's own file name ("alice.zip"); NULL for the others */
    char source[PATH_LIMIT]; /* the folder to grade */
    char studentId[200];            /* Moodle's participant id, Canvas's user id, Gradescope's SID; "" if none */
    char studentName[300];          /* the student's name where the platform gives one; "" if none */
    char note[1400];                /* how the files were found, when not plainly; "" otherwise */
    char problem[300];              /* why it cannot be graded at all (its path is too long); "" when it can */
} ClassSubmission;

typedef struct {
    ClassSubmission *items;         /* sorted by name (byte order), names unique (a second "alice" is named
                                       after its archive, "alice.zip", or else "alice (2)") */
    int count;
    char layout[300];               /* what was found, in words: "Canvas's flat files (25 students)" */
    int skippedOutput;              /* the output folder was inside the class's and was passed over */
} ClassList;

/*
 * Finds every submission in classPath (a folder, or an archive of one),
 * passing over outDir, and unpacking what needs it into scratch (made
 * afresh). Returns 0, or -1 with a message (a refused class archive says why).
 */
int findClassSubmissions(const char *classPath, const char *outDir, const char *scratch, ClassList *list,
                         char *error, size_t errorSize);

void freeClassList(ClassList *list);

/*
 * Every batch writes this file into its output folder (what shards are
 * merged by); a folder that holds it, starting with the mark, is an output
 * folder and never a submission.
 */
#define BATCH_INFO_FILE "batch.txt"
#define BATCH_INFO_MARK "raycaster-batch 1"

#endif

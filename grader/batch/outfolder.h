/*
 * outfolder.h - the batch's output folder: the files it writes at its top,
 * where each submission's reports go (a folder of its own, whatever the
 * submission's name), and which folders may not be OUT at all.
 */
#ifndef GRADER_BATCH_OUTFOLDER_H
#define GRADER_BATCH_OUTFOLDER_H

#include <stddef.h>

#define MARKS_TABLE_FILE "marks.csv"
#define SUMMARY_FILE "summary.txt"
#define CLASS_PAGE_FILE "index.html"

/*
 * Takes OUT and a submission's name; writes the folder of its reports:
 * OUT/NAME, or OUT/NAME.submission when NAME is one of the batch's own files
 * or itself ends in ".submission" (so that no two names share one, and none
 * is a file of ours). Returns 0, or -1 when it does not fit size.
 */
int reportFolderFor(const char *outDir, const char *name, char *folder, size_t size);

/*
 * Refuses an OUT that would write into the class: the class folder itself
 * (or a link to it), a folder inside one of its submissions, a submission's
 * own folder, or a folder the class is inside. A folder at the class's top
 * that is new, empty or a batch's output is fine (it is passed over).
 * Returns 0, or 2 with a message (a usage error).
 */
int checkOutFolder(const char *classPath, const char *outDir, char *error, size_t errorSize);

#endif

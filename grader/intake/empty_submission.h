/*
 * empty_submission.h - what to tell an instructor who gave build/grade a
 * folder with no student file in it: grading it would only be a report of
 * zeros. When the folder holds a class instead (a learning system's
 * download, a folder of submission folders), the message says to grade it
 * with --batch.
 */
#ifndef GRADER_EMPTY_SUBMISSION_H
#define GRADER_EMPTY_SUBMISSION_H

#include <stddef.h>
#include "intake/locate.h"

/*
 * Takes what was handed in (dir, a folder or an archive) and where its
 * files were looked for (located). When none of the four student files was
 * found, writes why into message (one line: what dir holds instead, and
 * what to do) and returns TRUE; returns FALSE when there are some. scratch
 * is the caller's scratch folder, in which it may make one of its own (to
 * read a class download); the caller removes it.
 */
int isEmptySubmission(const char *dir, const LocatedSubmission *located, const char *scratch, char *message,
                      size_t size);

#endif

/*
 * stubs.h - whether a student has started a file yet.
 *
 * renderer.c (Part 2) is handed out as stubs. A scene drawn by the stubs
 * differs from the reference's everywhere, which says nothing useful, so
 * the comparisons and the self-check leave Part 2 out until renderer.c has
 * been attempted: until its code, leaving out comments and white space, is
 * no longer the skeleton's.
 */
#ifndef GRADER_STUBS_H
#define GRADER_STUBS_H

/* TRUE when the file at path holds other code than the skeleton's copy at skeletonPath; FALSE when it
   holds the same code, or either cannot be read. */
int fileDiffersFromSkeleton(const char *path, const char *skeletonPath);

#endif

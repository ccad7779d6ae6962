/*
 * extract.h - one function's source out of a C file, as a question needs
 * it: the function, the file's static helpers it calls (and theirs), and
 * the comment above it. The file is scanned with the similarity scanner's
 * tokens and split into its top-level functions, so that comments, strings
 * and nested braces never confuse the matching.
 */
#ifndef GRADER_QUIZ_EXTRACT_H
#define GRADER_QUIZ_EXTRACT_H

#include "core/text_buffer.h"


/* Reads a C file; returns its text (allocated), or NULL with a message on stderr. */
char *readSource(const char *path);

/*
 * Appends to out the definition of function `name` in the C text, after the
 * static functions of the same text it calls, directly or through one
 * another, in the text's order. Each of those helpers' names is prefixed
 * with helperPrefix (when not NULL) wherever the appended code names it, so
 * that two questions' helpers never collide with a student's. Returns 0, or
 * -1 when the text defines no such function.
 */
int appendFunction(Text *out, const char *text, const char *name, const char *helperPrefix);

/* The same for several functions of one text: each helper once, however many of them call it. */
int appendFunctions(Text *out, const char *text, const char *const *names, int count, const char *helperPrefix);

/* Appends the comment directly above function `name`'s definition (its text, without the comment markers
   and the leading stars), or nothing; returns 0, or -1 when there is no such function. */
int appendCommentAbove(Text *out, const char *text, const char *name);

#endif

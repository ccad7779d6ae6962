/*
 * split.h - a C file's top-level function definitions, found in its tokens:
 * a brace at file level after a parenthesised parameter list (and no `=`) opens
 * a function; its body runs to the matching brace. Structs, enums and
 * initialisers are passed over. Unbalanced braces end the function at the
 * end of the file.
 */
#ifndef GRADER_SIMILARITY_SPLIT_H
#define GRADER_SIMILARITY_SPLIT_H

#include "similarity/tokens.h"

#define FUNCTION_NAME_LIMIT 80

typedef struct {
    char name[FUNCTION_NAME_LIMIT]; /* cut to fit if longer */
    int declaration;                /* the first token of its declaration */
    int open, close;                /* its body's braces (close = the last token if it never closes) */
} FunctionSpan;

/*
 * Takes a file's text and its tokens. Returns an allocated array of the
 * functions it defines, in file order, and sets *count; NULL with *count 0
 * when there are none.

 */
FunctionSpan *splitFunctions(const char *text, const Token *tokens, int tokenCount, int *count);

#endif

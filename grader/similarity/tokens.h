/*
 * tokens.h - a small C scanner for comparing code: turns a file's text into
 * the tokens a plagiarism detector compares. Comments, whitespace and
 * preprocessor lines are dropped; every identifier becomes one kind of token
 * (TOKEN_NAME) and every literal another (TOKEN_LITERAL), so that renaming a
 * variable or changing a constant changes nothing; keywords and operators
 * keep their own kinds. Any bytes at all are scanned without failing: garbage
 * becomes TOKEN_OTHER tokens, an unterminated comment or string ends the file.
 */
#ifndef GRADER_SIMILARITY_TOKENS_H
#define GRADER_SIMILARITY_TOKENS_H

#include <stddef.h>

enum {
    TOKEN_NAME = 1,     /* an identifier */
    TOKEN_LITERAL,      /* a number, string or character literal */
    TOKEN_OTHER,        /* a byte that starts no C token */
    TOKEN_FIRST_KEYWORD /* then the keywords, then the punctuators (tokens.c) */
};

typedef struct {
    int kind;       /* TOKEN_NAME, TOKEN_LITERAL, TOKEN_OTHER, or a keyword's or punctuator's own kind */
    int line;       /* 1 for the file's first line */
    int offset;     /* where its text starts in the file */
    int length;
} Token;

/*
 * Takes a file's text (any bytes; it need not end in a NUL). Returns a
 * allocated array of its tokens (memory.h) and sets *count.

 */
Token *scanTokens(const char *text, size_t length, int *count);

/* The kind of a keyword or punctuator spelled like this ("if", "{", "+="), or 0. */
int tokenKindOf(const char *spelling);

/* TRUE when the token's text is exactly the word. */
int tokenIs(const Token *token, const char *text, const char *word);

#endif

/*
 * tokens.c - the C scanner behind similarity detection.
 */
#include <stdlib.h>
#include <string.h>
#include "similarity/tokens.h"
#include "core/memory.h"

/* Keywords, then punctuators longest first (the scanner takes the first that matches). */
static const char *const SPELLINGS[] = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum", "extern",
    "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return", "short", "signed",
    "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void", "volatile", "while", "_Bool",
    "_Complex",
    "...", "<<=", ">>=", "->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "*=", "/=", "%=", "+=",
    "-=", "&=", "^=", "|=", "##", "[", "]", "(", ")", "{", "}", ".", "&", "*", "+", "-", "~", "!", "/", "%", "<",
    ">", "^", "|", "?", ":", ";", "=", ",", "#",
};
#define SPELLING_COUNT ((int)(sizeof SPELLINGS / sizeof SPELLINGS[0]))
#define KEYWORD_COUNT 36

int tokenKindOf(const char *spelling)
{
    for (int i = 0; i < SPELLING_COUNT; i++)
        if (strcmp(SPELLINGS[i], spelling) == 0)
            return TOKEN_FIRST_KEYWORD + i;
    return 0;
}

int tokenIs(const Token *token, const char *text, const char *word)
{
    size_t length = strlen(word);
    return (size_t)token->length == length && memcmp(text + token->offset, word, length) == 0;
}

/* Bytes of UTF-8 (and any byte above 127) count as letters: identifiers may hold them. */
static int isNameByte(unsigned char c)
{
    return c == '_' || c == '$' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c >= 128;
}

static int isDigit(unsigned char c)
{
    return c >= '0' && c <= '9';
}

typedef struct {
    const char *text;
    size_t length, at;
    int line;
} Scanner;

static int peek(const Scanner *s, size_t ahead)
{
    return s->at + ahead < s->length ? (unsigned char)s->text[s->at + ahead] : -1;
}

static void advance(Scanner *s)
{
    if (s->at < s->length && s->text[s->at] == '\n')
        s->line++;
    s->at++;
}

/* Skips a comment that starts here, if one does. Returns TRUE if it skipped one. */
static int skipComment(Scanner *s)
{
    if (peek(s, 0) != '/')
        return 0;
    if (peek(s, 1) == '/') {
        while (s->at < s->length && s->text[s->at] != '\n')
            advance(s);
        return 1;
    }
    if (peek(s, 1) != '*')
        return 0;
    advance(s);
    advance(s);
    /* An unterminated comment runs to the end of the file, as the compiler would complain it does. */
    while (s->at < s->length && !(peek(s, 0) == '*' && peek(s, 1) == '/'))
        advance(s);
    advance(s);
    advance(s);
    return 1;
}

/* Skips a preprocessor line (with its continuations and comments). */
static void skipDirective(Scanner *s)
{
    while (s->at < s->length && s->text[s->at] != '\n') {
        if (skipComment(s))
            continue;
        if (peek(s, 0) == '\\' && peek(s, 1) == '\n')
            advance(s);
        advance(s);
    }
}

/* Skips a string or character literal from its opening quote; an unterminated one ends at the line's end. */
static void skipQuoted(Scanner *s)
{
    int quote = peek(s, 0);
    advance(s);
    while (s->at < s->length && peek(s, 0) != quote && peek(s, 0) != '\n') {
        if (peek(s, 0) == '\\' && s->at + 1 < s->length)
            advance(s);
        advance(s);
    }
    if (peek(s, 0) == quote)
        advance(s);
}

/* A preprocessing number: digits, letters, dots, and a sign after an exponent's letter. */
static void skipNumber(Scanner *s)
{
    while (s->at < s->length) {
        int c = peek(s, 0);
        if ((c == '+' || c == '-') && s->at > 0 && strchr("eEpP", s->text[s->at - 1]))
            advance(s);
        else if (c == '.' || isNameByte((unsigned char)c))
            advance(s);
        else
            break;
    }
}

static int punctuatorAt(const Scanner *s, int *length)
{
    for (int i = KEYWORD_COUNT; i < SPELLING_COUNT; i++) {
        size_t n = strlen(SPELLINGS[i]);
        if (s->at + n <= s->length && memcmp(s->text + s->at, SPELLINGS[i], n) == 0) {
            *length = (int)n;
            return TOKEN_FIRST_KEYWORD + i;
        }
    }
    return 0;
}

static int keywordKind(const char *text, int length)
{
    for (int i = 0; i < KEYWORD_COUNT; i++)
        if ((int)strlen(SPELLINGS[i]) == length && memcmp(SPELLINGS[i], text, (size_t)length) == 0)
            return TOKEN_FIRST_KEYWORD + i;
    return TOKEN_NAME;
}

Token *scanTokens(const char *text, size_t length, int *count)
{
    Scanner s = {text, length, 0, 1};
    int used = 0, capacity = 256, lineStart = 1;
    Token *tokens = allocate(sizeof *tokens * (size_t)capacity);
    while (s.at < s.length) {
        int c = peek(&s, 0);
        if (c == '\n') {
            lineStart = 1;
            advance(&s);
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || (c == '\\' && peek(&s, 1) == '\n')) {
            advance(&s);
            continue;
        }
        if (skipComment(&s))
            continue;
        if (c == '#' && lineStart) {
            skipDirective(&s);
            continue;
        }
        lineStart = 0;
        Token token = {TOKEN_OTHER, s.line, (int)s.at, 1};
        int punctuatorLength = 0, punctuator;
        if (c == '"' || c == '\'') {
            skipQuoted(&s);
            token.kind = TOKEN_LITERAL;
        } else if (isDigit((unsigned char)c) || (c == '.' && isDigit((unsigned char)peek(&s, 1)))) {
            skipNumber(&s);
            token.kind = TOKEN_LITERAL;
        } else if (isNameByte((unsigned char)c)) {
            while (s.at < s.length && isNameByte((unsigned char)s.text[s.at]))
                advance(&s);
            token.kind = keywordKind(text + token.offset, (int)s.at - token.offset);
        } else if ((punctuator = punctuatorAt(&s, &punctuatorLength)) != 0) {
            token.kind = punctuator;
            for (int i = 0; i < punctuatorLength; i++)
                advance(&s);
        } else {
            advance(&s);
        }
        token.length = (int)(s.at > s.length ? s.length : s.at) - token.offset;
        if (used == capacity)
            tokens = reallocate(tokens, (size_t)(capacity = GROW_CAPACITY(capacity, 256)), sizeof *tokens);

        tokens[used++] = token;
    }
    *count = used;
    return tokens;
}

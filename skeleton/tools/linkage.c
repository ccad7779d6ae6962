/*
 * linkage.c - blanking `static` in front of the kit's names (see linkage.h).
 *
 * A small scanner of C at file scope: it skips comments, string and
 * character literals and preprocessor lines, follows braces and parentheses,
 * and treats each top-level declaration on its own: the specifiers, then the
 * declarator's name (the identifier just before the first `(`, or before
 * `=`, `[`, `,` or `;` for an object), then a `;` or a function's body.
 */
#include <string.h>
#include "linkage.h"

static const char *const KIT_API_NAMES[] = {
#define PART1_FUNCTION(id, name, file, stage, call, returns, parameters) #name,
#define PART2_FUNCTION(id, name, file, stage, call, returns, parameters) #name,
#define PROVIDED_FUNCTION(name) #name,
#define PROVIDED_GLOBAL(name) #name,
#include "kit_api.def"
};

int isKitApiName(const char *name, size_t length)
{
    for (size_t i = 0; i < sizeof KIT_API_NAMES / sizeof KIT_API_NAMES[0]; i++)
        if (strlen(KIT_API_NAMES[i]) == length && memcmp(KIT_API_NAMES[i], name, length) == 0)
            return 1;
    return 0;
}

#define MAX_MARKS 8

/* The declaration being read at file scope. */
typedef struct {
    size_t marks[MAX_MARKS];  /* where its `static` and `inline` words start */
    size_t markLengths[MAX_MARKS];
    int markCount;
    int isStatic;
    const char *name;         /* its declarator's name, once known */
    size_t nameLength;
    int isFunction;           /* the name was followed by `(` */
} Declaration;

static int isIdentifierStart(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

static int isIdentifierPart(char c)
{
    return isIdentifierStart(c) || (c >= '0' && c <= '9');
}

static int wordIs(const char *word, size_t length, const char *keyword)
{
    return strlen(keyword) == length && memcmp(word, keyword, length) == 0;
}

/* Takes the position just after an opening quote; returns the position after its closing one. */
static size_t skipQuoted(const char *text, size_t length, size_t at, char quote)
{
    while (at < length && text[at] != quote && text[at] != '\n')
        at += text[at] == '\\' && at + 1 < length ? 2 : 1;
    return at < length ? at + 1 : length;
}

/* Takes a position in a preprocessor line; returns the position of its end (continuations included). */
static size_t skipDirective(const char *text, size_t length, size_t at)
{
    while (at < length && text[at] != '\n') {
        if (text[at] == '\\' && at + 1 < length && text[at + 1] == '\n')
            at++;
        else if (text[at] == '/' && at + 1 < length && text[at + 1] == '*') {
            const char *end = strstr(text + at + 2, "*/"); /* text is NUL-terminated */
            at = end ? (size_t)(end - text) + 1 : length;
        }
        at++;
    }
    return at;
}

/* Blanks the declaration's `static` and `inline` words when its name is the kit's. Returns TRUE if it did. */
static int finishDeclaration(char *text, Declaration *declaration)
{
    int changed = 0;
    if (declaration->isStatic && declaration->name && isKitApiName(declaration->name, declaration->nameLength)) {
        for (int i = 0; i < declaration->markCount; i++)
            memset(text + declaration->marks[i], ' ', declaration->markLengths[i]);
        changed = 1;
    }
    memset(declaration, 0, sizeof *declaration);
    return changed;
}

int giveKitNamesExternalLinkage(char *text, size_t length)
{
    /* The scanner relies on a terminating NUL (strstr); work on at most the text before one. */
    length = strnlen(text, length);
    Declaration declaration;
    memset(&declaration, 0, sizeof declaration);
    int braces = 0, parentheses = 0, inFunctionBody = 0, changed = 0, lineStart = 1;
    const char *lastWord = NULL;
    size_t lastWordLength = 0, at = 0;
    while (at < length) {
        char c = text[at];
        if (c == '\n') {
            lineStart = 1;
            at++;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            at++;
            continue;
        }
        if (c == '#' && lineStart) {
            at = skipDirective(text, length, at);
            continue;
        }
        lineStart = 0;
        if (c == '/' && at + 1 < length && text[at + 1] == '/') {
            while (at < length && text[at] != '\n')
                at++;
            continue;
        }
        if (c == '/' && at + 1 < length && text[at + 1] == '*') {
            const char *end = strstr(text + at + 2, "*/");
            at = end ? (size_t)(end - text) + 2 : length;
            continue;
        }
        if (c == '"' || c == '\'') {
            at = skipQuoted(text, length, at + 1, c);
            lastWord = NULL;
            continue;
        }
        if (isIdentifierStart(c)) {
            size_t start = at;
            while (at < length && isIdentifierPart(text[at]))
                at++;
            const char *word = text + start;
            size_t wordLength = at - start;
            int specifierPlace = braces == 0 && parentheses == 0 && !declaration.name;
            int isStaticWord = wordIs(word, wordLength, "static");
            int isInlineWord = wordIs(word, wordLength, "inline") || wordIs(word, wordLength, "__inline") ||
                               wordIs(word, wordLength, "__inline__");
            if (specifierPlace && (isStaticWord || isInlineWord) && declaration.markCount < MAX_MARKS) {
                declaration.marks[declaration.markCount] = start;
                declaration.markLengths[declaration.markCount++] = wordLength;
                declaration.isStatic |= isStaticWord;
            }
            lastWord = word;
            lastWordLength = wordLength;
            continue;
        }
        at++;
        if (braces > 0) {
            /* Inside a body or an initializer: only the braces matter. */
            if (c == '{')
                braces++;
            else if (c == '}' && --braces == 0 && inFunctionBody) {
                inFunctionBody = 0;
                changed += finishDeclaration(text, &declaration);
            }
            continue;
        }
        if (c == '(') {
            if (parentheses == 0 && !declaration.name && lastWord) {
                declaration.name = lastWord;
                declaration.nameLength = lastWordLength;
                declaration.isFunction = 1;
            }
            parentheses++;
        } else if (c == ')') {
            parentheses -= parentheses > 0;
        } else if (parentheses == 0 && (c == '=' || c == '[' || c == ',' || c == ';') && !declaration.name &&
                   lastWord) {
            declaration.name = lastWord;
            declaration.nameLength = lastWordLength;
        }
        if (parentheses == 0 && c == ';') {
            changed += finishDeclaration(text, &declaration);
        } else if (parentheses == 0 && c == '{') {
            braces = 1;
            /* A function's body ends the declaration; a struct's or an initializer's does not. */
            inFunctionBody = declaration.isFunction;
        }
        lastWord = NULL;
    }
    return changed;
}

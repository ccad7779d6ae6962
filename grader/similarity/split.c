/*
 * split.c - finding the top-level functions of a C file.
 */
#include <stdlib.h>
#include <string.h>
#include "similarity/split.h"
#include "core/memory.h"

typedef struct {
    int open, close, openParen, closeParen, semicolon, assign;
} Kinds;

static Kinds punctuatorKinds(void)
{
    Kinds k = {tokenKindOf("{"), tokenKindOf("}"), tokenKindOf("("), tokenKindOf(")"), tokenKindOf(";"),
               tokenKindOf("=")};
    return k;
}

/* The index of the brace that closes the one at open, or the last token when none does. */
static int matchingBrace(const Token *tokens, int count, int open, const Kinds *k)
{
    int depth = 0;
    for (int i = open; i < count; i++) {
        depth += tokens[i].kind == k->open;
        depth -= tokens[i].kind == k->close;
        if (depth == 0)
            return i;
    }
    return count - 1;
}

/* Names that take a parenthesised argument in a declaration without being its name. */
static int isDeclarationNoise(const char *text, const Token *token)
{
    static const char *const words[] = {"__attribute__", "__attribute", "__declspec", "asm", "__asm__", "__asm",
                                        "_Alignas", "__typeof__", "typeof"};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (tokenIs(token, text, words[i]))
            return 1;
    return 0;
}

/*
 * The function's name in the declaration tokens[from..to): the last name
 * followed by a parenthesis at the declaration's own level. Returns its
 * index, or -1.
 */
static int declaredName(const char *text, const Token *tokens, int from, int to, const Kinds *k)
{
    int found = -1, depth = 0;
    for (int i = from; i < to; i++) {
        if (tokens[i].kind == k->openParen) {
            if (depth == 0 && i > from && tokens[i - 1].kind == TOKEN_NAME && !isDeclarationNoise(text, &tokens[i - 1]))
                found = i - 1;
            depth++;
        } else if (tokens[i].kind == k->closeParen && depth > 0) {
            depth--;
        }
    }
    return found;
}

FunctionSpan *splitFunctions(const char *text, const Token *tokens, int tokenCount, int *count)
{
    Kinds k = punctuatorKinds();
    int used = 0, capacity = 16;
    FunctionSpan *spans = allocate(sizeof *spans * (size_t)capacity);
    int declaration = 0, assigned = 0;
    for (int i = 0; i < tokenCount; i++) {
        int kind = tokens[i].kind;
        if (kind == k.semicolon || kind == k.close) {
            declaration = i + 1, assigned = 0;
            continue;
        }
        if (kind == k.assign)
            assigned = 1;
        if (kind != k.open)
            continue;
        int close = matchingBrace(tokens, tokenCount, i, &k);
        int name = !assigned && i > declaration && tokens[i - 1].kind == k.closeParen
                       ? declaredName(text, tokens, declaration, i, &k)
                       : -1;
        if (name >= 0) {
            if (used == capacity)
                spans = reallocate(spans, (size_t)(capacity = GROW_CAPACITY(capacity, 16)), sizeof *spans);
            FunctionSpan *span = &spans[used++];
            int length = tokens[name].length < FUNCTION_NAME_LIMIT - 1 ? tokens[name].length : FUNCTION_NAME_LIMIT - 1;
            memcpy(span->name, text + tokens[name].offset, (size_t)length);
            span->name[length] = '\0';
            span->declaration = declaration;
            span->open = i;
            span->close = close;
        }
        /* A struct's or an initialiser's braces end nothing: the declaration goes on to its semicolon. */
        if (name >= 0)
            declaration = close + 1, assigned = 0;
        i = close;
    }
    *count = used;
    if (used == 0) {

        free(spans);
        spans = NULL;
    }
    return spans;
}

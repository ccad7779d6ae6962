/*
 * extract.c - functions out of C files, with the static helpers they call.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "core/memory.h"
#include "quiz/extract.h"
#include "similarity/split.h"
#include "similarity/tokens.h"

#define SOURCE_LIMIT ((size_t)4 << 20)

char *readSource(const char *path)
{
    size_t length;
    char *text = readWholeFile(path, SOURCE_LIMIT, &length);
    if (!text)
        fprintf(stderr, "moodle: cannot read %s\n", path);
    return text;
}

typedef struct {
    const char *text;
    Token *tokens;
    int tokenCount;
    FunctionSpan *spans;
    int spanCount;
} Scanned;

static void scan(const char *text, Scanned *s)
{
    s->text = text;
    s->tokens = scanTokens(text, strlen(text), &s->tokenCount);
    s->spans = splitFunctions(text, s->tokens, s->tokenCount, &s->spanCount);
}

static void release(Scanned *s)
{
    free(s->tokens);
    free(s->spans);
}

static int findSpan(const Scanned *s, const char *name)
{
    for (int i = 0; i < s->spanCount; i++)
        if (strcmp(s->spans[i].name, name) == 0)
            return i;
    return -1;
}

static int isStatic(const Scanned *s, int span)
{
    for (int t = s->spans[span].declaration; t < s->spans[span].open; t++)
        if (tokenIs(&s->tokens[t], s->text, "static"))
            return 1;
    return 0;
}

/* The static function a name token names, or -1. */
static int helperNamed(const Scanned *s, const Token *token)
{
    if (token->kind != TOKEN_NAME)
        return -1;
    for (int i = 0; i < s->spanCount; i++)
        if ((int)strlen(s->spans[i].name) == token->length &&
            memcmp(s->spans[i].name, s->text + token->offset, (size_t)token->length) == 0 && isStatic(s, i))
            return i;
    return -1;
}

/* Marks span and every static helper it reaches. */
static void markCalls(const Scanned *s, int span, char *marked)
{
    if (marked[span])
        return;
    marked[span] = 1;
    for (int t = s->spans[span].open; t <= s->spans[span].close; t++) {
        int helper = helperNamed(s, &s->tokens[t]);
        if (helper >= 0)
            markCalls(s, helper, marked);
    }
}

/* Appends one function's text, from its declaration to its closing brace, helpers' names prefixed. */
static void appendSpan(Text *out, const Scanned *s, int span, const char *marked, const char *prefix)
{
    const FunctionSpan *f = &s->spans[span];
    int from = s->tokens[f->declaration].offset;
    for (int t = f->declaration; t <= f->close; t++) {
        const Token *token = &s->tokens[t];
        textAppendBytes(out, s->text + from, (size_t)(token->offset - from));
        int helper = prefix ? helperNamed(s, token) : -1;
        if (helper >= 0 && marked[helper] == 2)
            textAppend(out, prefix);
        textAppendBytes(out, s->text + token->offset, (size_t)token->length);
        from = token->offset + token->length;
    }
    textAppend(out, "\n");
}

int appendFunctions(Text *out, const char *text, const char *const *names, int count, const char *helperPrefix)
{
    Scanned s;
    scan(text, &s);
    char *marked = allocateZeroed((size_t)s.spanCount + 1, 1);
    char *targets = allocateZeroed((size_t)s.spanCount + 1, 1);
    int missing = 0;
    for (int n = 0; n < count; n++) {
        int target = findSpan(&s, names[n]);
        if (target < 0)
            missing = 1;
        else
            targets[target] = 1;
    }
    for (int i = 0; i < s.spanCount && !missing; i++)
        if (targets[i])
            markCalls(&s, i, marked);
    /* 2 marks the helpers, whose names are prefixed; the targets keep their own. */
    for (int i = 0; i < s.spanCount; i++)
        if (marked[i] && !targets[i])
            marked[i] = 2;
    /* The helpers first, so that each is defined before it is called; then the targets, in the text's order. */
    for (int pass = 2; pass >= 1 && !missing; pass--)
        for (int i = 0; i < s.spanCount; i++)
            if (marked[i] == pass)
                appendSpan(out, &s, i, marked, helperPrefix);
    free(marked);
    free(targets);
    release(&s);
    return missing ? -1 : 0;
}

int appendFunction(Text *out, const char *text, const char *name, const char *helperPrefix)
{
    return appendFunctions(out, text, &name, 1, helperPrefix);
}

int appendCommentAbove(Text *out, const char *text, const char *name)
{
    Scanned s;
    scan(text, &s);
    int target = findSpan(&s, name);
    if (target < 0) {
        release(&s);
        return -1;
    }
    int end = s.tokens[s.spans[target].declaration].offset;
    release(&s);
    while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\n' || text[end - 1] == '\t'))
        end--;
    if (end < 2 || text[end - 1] != '/' || text[end - 2] != '*')
        return 0;
    int start = end - 2;
    while (start > 0 && !(text[start] == '/' && text[start + 1] == '*'))
        start--;
    /* Line by line, without the markers and the leading stars. */
    int at = start + 2, first = 1;
    while (at < end - 2) {
        int lineEnd = at;
        while (lineEnd < end - 2 && text[lineEnd] != '\n')
            lineEnd++;
        int from = at;
        while (from < lineEnd && (text[from] == ' ' || text[from] == '*'))
            from++;
        int to = lineEnd;
        while (to > from && text[to - 1] == ' ')
            to--;
        if (to > from) {
            if (!first)
                textAppend(out, " ");
            textAppendBytes(out, text + from, (size_t)(to - from));
            first = 0;
        }
        at = lineEnd + 1;
    }
    return 0;
}

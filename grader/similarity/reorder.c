/*
 * reorder.c - canonical statement order inside function bodies.
 */
#include <stdlib.h>
#include "similarity/reorder.h"
#include "core/memory.h"

typedef struct {
    int open, close, openParen, closeParen, openBracket, closeBracket, semicolon, colon;
    int control[6];     /* if for while switch do else: a body follows */
    int jump[4];        /* return break continue goto: never moved */
    int label[2];       /* case default */
} Kinds;

typedef struct {
    int from, to;       /* tokens [from, to) */
    int block;          /* a braced block: its inside is ordered too */
    int movable;
} Item;

typedef struct {
    const Token *tokens;
    int *order;
    int used;
    int depth;
    Kinds k;
} Writer;

/* Blocks nested deeper than this keep their order: hostile nesting costs neither stack nor time. */
#define ORDERED_DEPTH 64

static Kinds kinds(void)
{
    Kinds k = {tokenKindOf("{"), tokenKindOf("}"), tokenKindOf("("), tokenKindOf(")"), tokenKindOf("["),
               tokenKindOf("]"), tokenKindOf(";"), tokenKindOf(":"),
               {tokenKindOf("if"), tokenKindOf("for"), tokenKindOf("while"), tokenKindOf("switch"),
                tokenKindOf("do"), tokenKindOf("else")},
               {tokenKindOf("return"), tokenKindOf("break"), tokenKindOf("continue"), tokenKindOf("goto")},
               {tokenKindOf("case"), tokenKindOf("default")}};
    return k;
}

static int isOneOf(int kind, const int *list, int count)
{
    for (int i = 0; i < count; i++)
        if (list[i] == kind)
            return 1;
    return 0;
}

static int opens(const Kinds *k, int kind)
{
    return kind == k->open || kind == k->openParen || kind == k->openBracket;
}

static int closes(const Kinds *k, int kind)
{
    return kind == k->close || kind == k->closeParen || kind == k->closeBracket;
}

/* The index after the bracketed group that starts at i (any of ( [ {), or to when it never closes. */
static int afterGroup(const Writer *w, int i, int to)
{
    int depth = 0;
    for (; i < to; i++) {
        depth += opens(&w->k, w->tokens[i].kind);
        depth -= closes(&w->k, w->tokens[i].kind);
        if (depth <= 0)
            return i + 1;
    }
    return to;
}

/* The index after the statement that starts at i: its semicolon (or stop) at its own level. */
static int afterStatement(const Writer *w, int i, int to, int stop)
{
    int depth = 0;
    for (; i < to; i++) {
        int kind = w->tokens[i].kind;
        if (depth == 0 && (kind == w->k.semicolon || kind == stop))
            return i + 1;
        if (opens(&w->k, kind))
            depth++;
        else if (closes(&w->k, kind) && --depth < 0)
            return i;
    }
    return to;
}

/* qsort has no context argument in C99; the tokens being ordered are this one. */
static const Token *sortedTokens;

static int byKinds(const void *a, const void *b)
{
    const Item *x = a, *y = b;
    for (int i = 0; x->from + i < x->to && y->from + i < y->to; i++) {
        int d = sortedTokens[x->from + i].kind - sortedTokens[y->from + i].kind;
        if (d)
            return d;
    }
    int d = (x->to - x->from) - (y->to - y->from);
    return d ? d : x->from - y->from;
}

static void orderRange(Writer *w, int from, int to);

static void emitItem(Writer *w, const Item *item)
{
    if (!item->block) {
        for (int i = item->from; i < item->to; i++)
            w->order[w->used++] = i;
        return;
    }
    w->order[w->used++] = item->from;
    int inside = item->to - 1 > item->from && w->tokens[item->to - 1].kind == w->k.close ? item->to - 1 : item->to;
    if (w->depth >= ORDERED_DEPTH) {
        for (int i = item->from + 1; i < inside; i++)
            w->order[w->used++] = i;
    } else {
        w->depth++;
        orderRange(w, item->from + 1, inside);
        w->depth--;
    }
    if (inside < item->to)
        w->order[w->used++] = inside;
}

/* Emits the run of movable statements, sorted, and empties it. */
static void flushRun(Writer *w, Item *run, int *runLength)
{
    if (*runLength == 0)
        return;
    sortedTokens = w->tokens;
    qsort(run, (size_t)*runLength, sizeof *run, byKinds);
    for (int i = 0; i < *runLength; i++)
        emitItem(w, &run[i]);
    *runLength = 0;
}

/* Emits tokens [from, to), the inside of a block, in canonical order. */
static void orderRange(Writer *w, int from, int to)
{
    Item *run = NULL;
    int runLength = 0, runCapacity = 0, bodyFollows = 0;
    for (int i = from; i < to;) {
        const Token *t = &w->tokens[i];
        Item item = {i, i + 1, 0, 0};
        int isBody = bodyFollows;
        bodyFollows = 0;
        if (t->kind == w->k.open) {
            item.to = afterGroup(w, i, to);
            item.block = 1;
        } else if (isOneOf(t->kind, w->k.control, 6)) {
            /* The header alone; the statement or block after it is its body. */
            if (i + 1 < to && w->tokens[i + 1].kind == w->k.openParen)
                item.to = afterGroup(w, i + 1, to);
            bodyFollows = 1;
        } else if (isOneOf(t->kind, w->k.label, 2) ||
                   (t->kind == TOKEN_NAME && i + 1 < to && w->tokens[i + 1].kind == w->k.colon)) {
            item.to = afterStatement(w, i, to, w->k.colon);
        } else {
            item.to = afterStatement(w, i, to, 0);
            item.movable = !isBody && !isOneOf(t->kind, w->k.jump, 4);
        }
        if (item.to <= i)
            item.to = i + 1; /* a stray closing bracket: one token on its own */
        if (item.movable && runLength == runCapacity)
            run = reallocate(run, (size_t)(runCapacity = GROW_CAPACITY(runCapacity, 8)), sizeof *run);

        if (item.movable) {
            run[runLength++] = item;
        } else {
            flushRun(w, run, &runLength);
            emitItem(w, &item);
        }
        i = item.to;
    }
    flushRun(w, run, &runLength);
    free(run);
}

int canonicalOrder(const Token *tokens, int open, int close, int *order)
{
    Writer w = {tokens, order, 0, 0, kinds()};
    Item body = {open, close + 1, 1, 0};
    emitItem(&w, &body);
    return w.used;
}

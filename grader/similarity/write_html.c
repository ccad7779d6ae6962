/*
 * write_html.c - similarity.html: the pairs worth a look, each pair's
 * matching functions side by side with the lines they share marked. Every
 * byte of student code and every name is escaped (html.h).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "html/html.h"
#include "similarity/writers.h"
#include "core/memory.h"

#define SHOWN_LINES 400       /* of one function; a longer one is cut, with a note */
#define SHOWN_LINE_BYTES 300  /* of one line */

/* Marks (in marks, one per line from the function's first) the lines of f's fingerprints that other shares. */
static void markSharedLines(const PairTable *table, const CorpusFunction *f, const CorpusFunction *other, char *marks)
{
    HashSet others = {other->hashes, other->hashCount, other->hashCount};
    for (int p = 0; p < f->printCount; p++) {
        uint64_t hash = f->prints[p].hash;
        if (!hashSetHas(&others, hash) || isCommonHash(table, hash))
            continue;
        for (int t = f->prints[p].at; t < f->prints[p].at + KGRAM_TOKENS && t < f->tokenCount; t++)
            if (f->lines[t] >= f->firstLine && f->lines[t] <= f->lastLine)
                marks[f->lines[t] - f->firstLine] = 1;
    }
}

/* The function's lines of source, numbered, the marked ones highlighted. */
static void writeSource(Text *out, const CorpusSubmission *submission, const CorpusFunction *f, const char *marks)
{
    const char *text = submission->text[f->file];
    size_t length = submission->length[f->file], at = 0;
    for (int line = 1; line < f->firstLine && at < length; at++)
        line += text[at] == '\n';
    textAppend(out, "<pre>");
    int shown = 0;
    for (int line = f->firstLine; line <= f->lastLine && at <= length; line++) {
        size_t end = at;
        while (end < length && text[end] != '\n')
            end++;
        if (shown++ == SHOWN_LINES) {
            textPrintf(out, "<span class=\"note\">(%d more lines)\n</span>", f->lastLine - line + 1);
            break;
        }
        size_t bytes = end - at > SHOWN_LINE_BYTES ? SHOWN_LINE_BYTES : end - at;
        textPrintf(out, "<span%s>%5d  ", marks[line - f->firstLine] ? " class=\"match\"" : "", line);
        htmlEscape(out, text + at, bytes);
        textAppend(out, bytes < end - at ? " [...]\n</span>" : "\n</span>");
        at = end + 1;
    }
    textAppend(out, "</pre>");
}

static void writeSideBySide(Text *out, const Corpus *corpus, const PairTable *table, const PairScore *pair,
                            const FunctionMatch *match)
{
    const CorpusFunction *functions[2] = {&corpus->functions[match->f], &corpus->functions[match->g]};
    const CorpusSubmission *owners[2] = {&corpus->submissions[pair->a], &corpus->submissions[pair->b]};
    textAppend(out, "<h3>");
    for (int side = 0; side < 2; side++) {
        textAppend(out, side ? " and " : "");
        htmlText(out, functions[side]->name);
        textPrintf(out, " (%s)", STUDENT_FILE_NAMES[functions[side]->file]);
    }
    textPrintf(out, ": %.0f%%, %d fingerprints shared</h3>\n<table class=\"side\">\n<tr>", 100 * match->score,
               match->shared);
    for (int side = 0; side < 2; side++) {
        textAppend(out, "<th>");
        htmlText(out, owners[side]->name);
        textAppend(out, "</th>");
    }
    textAppend(out, "</tr>\n<tr>");
    for (int side = 0; side < 2; side++) {
        const CorpusFunction *f = functions[side];
        char *marks = allocateZeroed((size_t)(f->lastLine - f->firstLine + 1), 1);
        markSharedLines(table, f, functions[1 - side], marks);
        textAppend(out, "<td>");
        writeSource(out, owners[side], f, marks);

        textAppend(out, "</td>");
        free(marks);
    }
    textAppend(out, "</tr>\n</table>\n");
}

static void writePairTable(Text *out, const Corpus *corpus, const PairTable *table, int shown)
{
    textAppend(out, "<table id=\"pairs\">\n<tr><th class=\"number\">#</th><th class=\"number\">score</th>"
                    "<th>submission</th><th>submission</th><th>matching functions</th></tr>\n");
    for (int i = 0; i < shown; i++) {
        const PairScore *pair = &table->pairs[i];
        Text functions = {0};
        describeMatches(corpus, pair, &functions);
        textPrintf(out, "<tr><td class=\"number\"><a href=\"#pair-%d\">%d</a></td><td class=\"number\">%.0f%%</td><td>",
                   i + 1, i + 1, 100 * pair->score);
        htmlText(out, corpus->submissions[pair->a].name);
        textAppend(out, "</td><td>");
        htmlText(out, corpus->submissions[pair->b].name);
        textAppend(out, "</td><td>");
        htmlText(out, functions.data ? functions.data : "");
        textAppend(out, "</td></tr>\n");
        textFree(&functions);
    }
    textAppend(out, "</table>\n");
}

/* Who handed in functions identical to the reference's, and which files were not compared. */
static void writeOtherFindings(Text *out, const Corpus *corpus)
{
    int any = 0;
    for (int s = 0; s < corpus->count; s++) {
        const CorpusSubmission *submission = &corpus->submissions[s];
        int first = 1;
        for (int f = submission->firstFunction; f < submission->firstFunction + submission->functionCount; f++) {
            if (!corpus->functions[f].isReference)
                continue;
            if (!any)
                textAppend(out, "<h2 id=\"reference\">Functions identical to the reference's</h2>\n"
                                "<p>After normalisation; not counted in any pair's score.</p>\n"
                                "<table>\n<tr><th>submission</th><th>functions</th></tr>\n");
            any = 1;
            if (first) {
                textAppend(out, "<tr><td>");
                htmlText(out, submission->name);
                textAppend(out, "</td><td>");
            }
            textAppend(out, first ? "" : ", ");
            htmlText(out, corpus->functions[f].name);
            first = 0;
        }
        if (!first)
            textAppend(out, "</td></tr>\n");
    }
    if (any)
        textAppend(out, "</table>\n");
    any = 0;
    for (int s = 0; s < corpus->count; s++) {
        const CorpusSubmission *submission = &corpus->submissions[s];
        if (!submission->notes.length)
            continue;
        if (!any)
            textAppend(out, "<h2 id=\"not-compared\">Files not compared</h2>\n"
                            "<table>\n<tr><th>submission</th><th>why</th></tr>\n");
        any = 1;
        textAppend(out, "<tr><td>");
        htmlText(out, submission->name);
        textAppend(out, "</td><td>");
        htmlText(out, submission->notes.data);
        textAppend(out, "</td></tr>\n");
    }
    if (any)
        textAppend(out, "</table>\n");
}

int writeSimilarityHtml(const Corpus *corpus, const PairTable *table, double threshold, const char *path,
                        char *error, size_t errorSize)
{
    Text out = {0};
    int above = 0;
    while (above < table->count && table->pairs[above].score >= threshold)
        above++;
    int shown = above < HTML_PAIR_LIMIT ? above : HTML_PAIR_LIMIT;
    htmlPageStart(&out, "Similar submissions");
    textPrintf(&out, "<h1>Similar submissions</h1>\n<p>%d submission%s, %lld pair%s compared. "
                     "<strong>%d pair%s score%s %.0f%% or more</strong>",
               corpus->count, corpus->count == 1 ? "" : "s", table->comparedPairs,
               table->comparedPairs == 1 ? "" : "s", above, above == 1 ? "" : "s", above == 1 ? "s" : "",
               100 * threshold);
    if (shown < above)
        textPrintf(&out, " (the first %d are shown here)", shown);
    textPrintf(&out, "; similarity.csv lists the %d scoring %.0f%% or more.</p>\n", table->count,
               100 * SIMILARITY_FLOOR);
    textPrintf(&out,
               "<p class=\"note\">Compared function by function on what the students wrote: the skeleton's code, "
               "the reference's and the provided functions are taken out first. Names and literals count as one "
               "kind of token each, comments and layout not at all, and runs of plain statements in any order "
               "alike. Fingerprints are winnowed %d-token runs (window %d); one found in more than %d submissions "
               "is common and counts for nothing. A pair's score is the share of the smaller submission's "
               "fingerprints that its matching functions hold, or the best matching function's score when that "
               "function is substantial. A high score is a reason to look, not a verdict: read the code.</p>\n",
               KGRAM_TOKENS, WINNOW_WINDOW, table->commonLimit);
    if (shown)
        writePairTable(&out, corpus, table, shown);
    for (int i = 0; i < shown; i++) {
        const PairScore *pair = &table->pairs[i];
        textPrintf(&out, "<h2 id=\"pair-%d\">%d. ", i + 1, i + 1);
        htmlText(&out, corpus->submissions[pair->a].name);
        textAppend(&out, " and ");
        htmlText(&out, corpus->submissions[pair->b].name);
        textPrintf(&out, ": %.0f%%</h2>\n", 100 * pair->score);
        for (int m = 0; m < pair->matchCount && m < HTML_MATCH_LIMIT; m++)
            writeSideBySide(&out, corpus, table, pair, &pair->matches[m]);
        if (pair->matchCount > HTML_MATCH_LIMIT)
            textPrintf(&out, "<p class=\"note\">%d more matching functions, named in similarity.csv.</p>\n",
                       pair->matchCount - HTML_MATCH_LIMIT);
    }
    writeOtherFindings(&out, corpus);
    htmlPageEnd(&out);
    int failed = writeFileAtomically(path, out.data, out.length);
    if (failed)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&out);
    return failed ? -1 : 0;
}

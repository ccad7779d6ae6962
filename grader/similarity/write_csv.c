/*
 * write_csv.c - similarity.csv: one row per pair above the floor, for a
 * spreadsheet or a script.
 */
#include <errno.h>
#include <string.h>
#include "core/files.h"
#include "similarity/writers.h"

void describeMatches(const Corpus *corpus, const PairScore *pair, Text *out)
{
    for (int m = 0; m < pair->matchCount; m++) {
        const FunctionMatch *match = &pair->matches[m];
        textPrintf(out, "%s%s~%s %.0f%%", m ? "; " : "", corpus->functions[match->f].name,
                   corpus->functions[match->g].name, 100 * match->score);
    }
}

int writeSimilarityCsv(const Corpus *corpus, const PairTable *table, const char *path, char *error,
                       size_t errorSize)
{
    Text csv = {0};
    textAppend(&csv, "a,b,score,functions\n");
    for (int i = 0; i < table->count; i++) {
        const PairScore *pair = &table->pairs[i];
        Text functions = {0};
        describeMatches(corpus, pair, &functions);
        textAppendCsvField(&csv, corpus->submissions[pair->a].name);
        textAppend(&csv, ",");
        textAppendCsvField(&csv, corpus->submissions[pair->b].name);
        textPrintf(&csv, ",%.3f,", pair->score);
        textAppendCsvField(&csv, functions.data ? functions.data : "");
        textAppend(&csv, "\n");
        textFree(&functions);
    }
    int failed = writeFileAtomically(path, csv.data, csv.length);
    if (failed)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&csv);
    return failed ? -1 : 0;
}

/*
 * scheme.c - reading mark schemes.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "grading/scheme.h"
#include "core/text_buffer.h"
#include "core/memory.h"

void defaultMarkScheme(MarkScheme *scheme)
{
    memset(scheme, 0, sizeof *scheme);
    for (int s = 0; s < STAGE_COUNT; s++)
        scheme->stageMarks[s] = STAGES[s].defaultMarks;
}

static char *trim(char *text)
{
    while (isspace((unsigned char)*text))
        text++;
    char *end = text + strlen(text);
    while (end > text && isspace((unsigned char)end[-1]))
        *--end = '\0';
    return text;
}

static int parseMarks(const char *text, double *value)
{
    char *end;
    errno = 0;
    double parsed = strtod(text, &end);
    if (end == text || *trim(end) != '\0' || errno || !isfinite(parsed) || parsed < 0 || parsed > 1e6)
        return -1;
    *value = parsed;
    return 0;
}

int readMarkScheme(const char *path, const CheckSet *set, MarkScheme *scheme, char *error, size_t errorSize)
{
    FILE *file = fopen(path, "r");
    if (!file) {
        formatText(error, errorSize, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    char line[512];
    int number = 0, failed = 0;
    while (!failed && fgets(line, sizeof line, file)) {
        number++;
        /* An editor's UTF-8 byte-order mark; line ends of any system are trimmed as spaces below. */
        if (number == 1 && strncmp(line, "\xef\xbb\xbf", 3) == 0)
            memmove(line, line + 3, strlen(line + 3) + 1);
        char *hash = strchr(line, '#');
        if (hash)
            *hash = '\0';
        char *text = trim(line);
        if (!*text)
            continue;
        char *equals = strchr(text, '=');
        double value;
        if (!equals) {
            formatText(error, errorSize, "%s:%d: expected 'stage = marks' or 'check ID = weight'", path, number);
            failed = 1;
            break;
        }
        *equals = '\0';
        char *name = trim(text);
        if (parseMarks(equals + 1, &value) != 0) {
            formatText(error, errorSize, "%s:%d: '%s' is not a number of marks from 0", path, number,
                       trim(equals + 1));
            failed = 1;
        } else if (strncmp(name, "check", 5) == 0 && isspace((unsigned char)name[5])) {
            char *id = trim(name + 5);
            if (!findCheck(set, id)) {
                formatText(error, errorSize, "%s:%d: there is no check '%s'", path, number, id);
                failed = 1;
            } else if (scheme->weightCount < MAX_CHECK_WEIGHTS) {
                scheme->weightIds[scheme->weightCount] = copyText(id);

                scheme->weights[scheme->weightCount++] = value;
            }
        } else {
            int stage = findStage(name);
            if (stage < 0) {
                char ids[200];
                stageIdsOfParts(PARTS_ALL, ids, sizeof ids);
                formatText(error, errorSize, "%s:%d: there is no stage '%s' (stages: %s)", path, number, name, ids);
                failed = 1;
            } else {
                scheme->stageMarks[stage] = value;
            }
        }
    }
    fclose(file);
    return failed ? -1 : 0;
}

double checkWeight(const MarkScheme *scheme, const Check *check)
{
    for (int i = scheme->weightCount - 1; i >= 0; i--)
        if (strcmp(scheme->weightIds[i], check->id) == 0)
            return scheme->weights[i];
    return check->weight;
}

void freeMarkScheme(MarkScheme *scheme)
{
    for (int i = 0; i < scheme->weightCount; i++)
        free(scheme->weightIds[i]);
    scheme->weightCount = 0;
}

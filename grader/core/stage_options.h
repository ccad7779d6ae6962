/*
 * stage_options.h - the options grade and ./check both take to choose what
 * to check: --part P and --stage ID, as parse functions of an options table
 * (options.h), so that both programs take and refuse them in the same words.
 */
#ifndef GRADER_STAGE_OPTIONS_H
#define GRADER_STAGE_OPTIONS_H

#include <stddef.h>

/* --part P: "1", "2" or "all", into an int of PART_ flags. Returns 0, or -1 saying what it takes. */
int parsePartOption(const char *value, void *parts, char *takes, size_t takesSize);

/* --stage ID: a stage's id (of either part), into an int, its StageId. Returns 0, or -1 saying what it takes. */
int parseStageOption(const char *value, void *stage, char *takes, size_t takesSize);

#endif

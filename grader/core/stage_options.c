/*
 * stage_options.c - --part and --stage, checked against the kit's stages.
 */
#include "core/stage_options.h"

#include <stdio.h>
#include "core/functions.h"
#include "core/options.h"

int parsePartOption(const char *value, void *parts, char *takes, size_t takesSize)
{
    int *chosen = parts;
    *chosen = parsePart(value);
    return *chosen > 0 ? 0 : refuseValue(takes, takesSize, "1, 2 or all");
}

int parseStageOption(const char *value, void *stage, char *takes, size_t takesSize)
{
    int *chosen = stage;
    if ((*chosen = findStage(value)) >= 0)
        return 0;
    char ids[200];
    stageIdsOfParts(PARTS_ALL, ids, sizeof ids);
    snprintf(takes, takesSize, "one of %s", ids);
    return -1;
}

/*
 * check_set.c - a growable list of checks in an arena.
 */
#include <string.h>
#include "grading/check_set.h"

void initCheckSet(CheckSet *set, Arena *arena)
{
    memset(set, 0, sizeof *set);
    set->arena = arena;
}

Check *addCheck(CheckSet *set)
{
    if (set->count == set->capacity) {
        int capacity = set->capacity ? set->capacity * 2 : 64;
        Check *grown = arenaAlloc(set->arena, sizeof(Check) * (size_t)capacity);
        if (set->count)
            memcpy(grown, set->checks, sizeof(Check) * (size_t)set->count);
        set->checks = grown;
        set->capacity = capacity;
    }
    Check *check = &set->checks[set->count++];
    memset(check, 0, sizeof *check);
    return check;
}

const Check *findCheck(const CheckSet *set, const char *id)
{
    for (int i = 0; i < set->count; i++)
        if (strcmp(set->checks[i].id, id) == 0)
            return &set->checks[i];
    return NULL;
}

void keepChecksOfParts(const CheckSet *from, int parts, CheckSet *into)
{
    for (int i = 0; i < from->count; i++)
        if (stageInParts(STUDENT_FUNCTIONS[from->checks[i].function].stage, parts))
            *addCheck(into) = from->checks[i];
}

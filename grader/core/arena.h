/*
 * arena.h - memory for one grading run, freed all at once at the end.
 * Cases, expectations and messages live exactly as long as the run.
 */
#ifndef GRADER_ARENA_H
#define GRADER_ARENA_H

#include <stddef.h>

typedef struct ArenaBlock ArenaBlock;

typedef struct {
    ArenaBlock *blocks;
} Arena;

/* Returns zeroed memory that lives until arenaFree; never NULL (memory.h: exits when memory runs out). */
void *arenaAlloc(Arena *arena, size_t size);
char *arenaStrdup(Arena *arena, const char *text);
char *arenaPrintf(Arena *arena, const char *format, ...) __attribute__((format(printf, 2, 3)));
void arenaFree(Arena *arena);

#endif

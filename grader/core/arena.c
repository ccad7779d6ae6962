/*
 * arena.c - a list of large blocks carved up in order.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/arena.h"
#include "core/memory.h"

#define BLOCK_SIZE (256 * 1024)
#define ALIGNMENT 8 /* doubles and pointers, the strictest types stored here */

struct ArenaBlock {
    ArenaBlock *next;
    size_t used, size;
    double data[]; /* keeps the first allocation aligned */
};

void *arenaAlloc(Arena *arena, size_t size)
{
    size = (size + ALIGNMENT - 1) / ALIGNMENT * ALIGNMENT;
    ArenaBlock *block = arena->blocks;
    if (!block || block->size - block->used < size) {
        size_t capacity = size > BLOCK_SIZE ? size : BLOCK_SIZE;
        block = allocate(sizeof *block + capacity);
        block->used = 0;
        block->size = capacity;
        block->next = arena->blocks;
        arena->blocks = block;
    }
    void *memory = (char *)block->data + block->used;
    block->used += size;
    memset(memory, 0, size);
    return memory;
}

char *arenaStrdup(Arena *arena, const char *text)
{
    size_t length = strlen(text);
    char *copy = arenaAlloc(arena, length + 1);
    memcpy(copy, text, length + 1);
    return copy;
}

char *arenaPrintf(Arena *arena, const char *format, ...)
{
    va_list arguments, copy;
    va_start(arguments, format);
    va_copy(copy, arguments);
    int needed = vsnprintf(NULL, 0, format, copy);
    va_end(copy);
    char *text = arenaAlloc(arena, needed > 0 ? (size_t)needed + 1 : 1);
    if (needed > 0)
        vsnprintf(text, (size_t)needed + 1, format, arguments);
    va_end(arguments);
    return text;
}

void arenaFree(Arena *arena)
{
    while (arena->blocks) {
        ArenaBlock *next = arena->blocks->next;
        free(arena->blocks);
        arena->blocks = next;
    }
}

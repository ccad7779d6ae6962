/*
 * memory.c - the allocation policy of memory.h: succeed, or say so and exit.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/memory.h"

void outOfMemory(size_t bytes)
{
    fflush(stdout);
    fprintf(stderr, "%s: out of memory (%zu bytes)\n", program_invocation_short_name, bytes);
    exit(1);
}

/* Takes count and size; returns their product, or exits when it does not fit in a size_t. */
static size_t product(size_t count, size_t size)
{
    if (size && count > SIZE_MAX / size)
        outOfMemory(SIZE_MAX);
    return count * size;
}

void *allocate(size_t size)
{
    void *memory = malloc(size ? size : 1);
    if (!memory)
        outOfMemory(size);
    return memory;
}

void *allocateZeroed(size_t count, size_t size)
{
    void *memory = calloc(count && size ? count : 1, count && size ? size : 1);
    if (!memory)
        outOfMemory(product(count, size));
    return memory;
}

void *reallocate(void *pointer, size_t count, size_t size)
{
    size_t bytes = product(count, size);
    void *memory = realloc(pointer, bytes ? bytes : 1);
    if (!memory)
        outOfMemory(bytes);
    return memory;
}

char *copyText(const char *text)
{
    size_t length = strlen(text) + 1;
    return memcpy(allocate(length), text, length);
}

/*
 * memory.h - the one way the grader takes memory from the heap.
 *
 * Running out of memory ends the program: the functions here print one line,
 * "PROGRAM: out of memory (N bytes)", and exit with status 1, so that they
 * never return NULL and no caller checks. Exiting loses nothing finished:
 * a batch's workers are processes of their own (an exit there fails that one
 * submission, which the batch reports and goes on), and each worker writes
 * its reports and then its fingerprint atomically as it finishes, so a batch
 * whose parent dies is completed by running it again (marks.csv and the
 * summary are made from those files at the end). exit() flushes what stdout
 * and stderr hold.
 *
 * What is not for here: memory whose size comes from an untrusted file (an
 * archive's or a picture's claimed size) fails that one input with a message
 * of its own, and code in a sandboxed child has no grader to exit to.
 */
#ifndef GRADER_MEMORY_H
#define GRADER_MEMORY_H

#include <stddef.h>

/* Returns size bytes (at least one), never NULL. */
void *allocate(size_t size);

/* Returns count * size zeroed bytes (at least one), never NULL; the product is checked for overflow. */
void *allocateZeroed(size_t count, size_t size);

/* Takes a pointer from these functions (or NULL); returns it grown or shrunk to count * size bytes. */
void *reallocate(void *pointer, size_t count, size_t size);

/* Returns a heap copy of text. */
char *copyText(const char *text);

/* Prints the one line and exits 1: for allocators of their own (the arena). */
void outOfMemory(size_t bytes) __attribute__((noreturn));

/* The next capacity of a growing array: `first` for an empty one, else double (as clox's GROW_CAPACITY). */
#define GROW_CAPACITY(capacity, first) ((capacity) < (first) ? (first) : (capacity) * 2)

#endif

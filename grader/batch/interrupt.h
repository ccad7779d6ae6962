/*
 * interrupt.h - a batch stopped by Ctrl-C (or SIGTERM, SIGHUP) leaves
 * nothing behind: every worker runs in a process group of its own, with its
 * temporary files (the compiler's work folders) in a folder of the batch's,
 * and on the signal the batch kills each worker's group, waits for them,
 * removes that folder and dies of the signal. What was graded stays graded:
 * the same command again finishes the batch.
 */
#ifndef GRADER_BATCH_INTERRUPT_H
#define GRADER_BATCH_INTERRUPT_H

#include <stddef.h>
#include <sys/types.h>

/* Makes the batch's temporary folder (written into tempRoot) and catches the signals. Returns 0, or -1. */
int watchForInterrupt(char *tempRoot, size_t size);

/* The signal that stopped the batch, or 0. */
int interruptSignal(void);

/* In a worker, first: the signals as they were, a process group of its own, TMPDIR in tempRoot. */
void enterWorker(const char *tempRoot, int index);

/* Kills a worker and everything it started (its process group). */
void killWorker(pid_t pid);

/* After an interrupt: kills and waits for the running workers, removes tempRoot, and dies of the signal. */
void stopForInterrupt(const pid_t *workers, int count, const char *tempRoot);

/* At the batch's end: removes tempRoot and lets the signals act as before. */
void endInterruptWatch(const char *tempRoot);

#endif

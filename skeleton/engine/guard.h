/*
 * guard.h - the viewer survives a student function that never returns.
 *
 * The front ends (a PNG, the terminal, the benchmark) run each step of a
 * frame through runGuarded, which gives it GUARD_SECONDS of processor time.
 * A step that takes longer is stopped where it is, and the message names
 * the student function it was in (as the provided code last noted it), the
 * ray or screen column, and what usually causes it. The provided code notes
 * each call it makes to a student function with noteStudentCall.
 */
#ifndef GUARD_H
#define GUARD_H

#include <stddef.h>

/* Far more than any frame needs, even under valgrind (a frame of the reference takes milliseconds). */
#define GUARD_SECONDS 2

/* Takes the name of the student function about to be called and its ray or column (-1 for none). */
void noteStudentCall(const char *function, int index);

/*
 * Takes a step of a frame to run and its argument. Runs it with
 * GUARD_SECONDS of processor time. Returns 0 when it returned in time; -1
 * when it was stopped, with a one-line message in message (which function,
 * which ray or column, and the usual cause).
 */
int runGuarded(void (*step)(void *), void *argument, char *message, size_t messageSize);

#endif

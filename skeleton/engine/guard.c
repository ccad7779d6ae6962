/*
 * guard.c - a budget of processor time for each step of a frame (guard.h).
 *
 * A profiling timer (setitimer, ITIMER_PROF) counts the processor time the
 * step uses; when it runs out, SIGPROF's handler jumps (siglongjmp) back to
 * runGuarded, out of the student's loop. POSIX allows a handler to leave by
 * siglongjmp; what the jump skips is the rest of one frame's student code,
 * whose results the viewer then leaves as they were. The handler touches
 * nothing else, and what the provided code notes is volatile, so that its
 * value is the last one written when read after the jump.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/time.h>
#include "guard.h"

static sigjmp_buf stopped;
static const char *volatile notedFunction;
static volatile int notedIndex = -1;

void noteStudentCall(const char *function, int index)
{
    notedFunction = function;
    notedIndex = index;
}

static void stopStep(int signalNumber)
{
    (void)signalNumber;
    siglongjmp(stopped, 1);
}

/* Takes seconds (0 stops the timer); sets the profiling timer to fire once after that much processor time. */
static void setBudget(int seconds)
{
    struct itimerval budget;
    memset(&budget, 0, sizeof budget);
    budget.it_value.tv_sec = seconds;
    setitimer(ITIMER_PROF, &budget, NULL);
}

/* What usually makes the function loop for ever. */
static const char *usualCause(const char *function)
{
    if (function && strcmp(function, "raycast") == 0)
        return "usually a walk that never stops: beyond the map's far edges the provided lookups give a column "
               "of exactly WORLD_GRID_COLUMNS or a row of exactly WORLD_GRID_ROWS, which is off the map, so the "
               "test must be tile.x >= WORLD_GRID_COLUMNS (and tile.y >= WORLD_GRID_ROWS), not >";
    return "usually a loop whose condition never becomes false (a counter or position that does not move "
           "towards its end)";
}

int runGuarded(void (*step)(void *), void *argument, char *message, size_t messageSize)
{
    struct sigaction action, previous;
    memset(&action, 0, sizeof action);
    action.sa_handler = stopStep;
    sigemptyset(&action.sa_mask);
    noteStudentCall(NULL, -1);
    if (sigaction(SIGPROF, &action, &previous) != 0) {
        step(argument); /* no timer to be had: run unguarded rather than not at all */
        return 0;
    }
    int outcome = 0;
    if (sigsetjmp(stopped, 1) == 0) {
        setBudget(GUARD_SECONDS);
        step(argument);
        setBudget(0);
    } else {
        const char *function = notedFunction;
        int index = notedIndex;
        char where[96] = "";
        if (function && index >= 0)
            snprintf(where, sizeof where, " on %s %d", strcmp(function, "raycast") == 0 ? "ray" : "column", index);
        snprintf(message, messageSize, "%s%s%s did not return within %d s of processor time, so that frame "
                 "was stopped: %s", function ? function : "your code", function ? "()" : "", where, GUARD_SECONDS,
                 usualCause(function));
        outcome = -1;
    }
    sigaction(SIGPROF, &previous, NULL);
    return outcome;
}

/*
 * terminal.h - playing the ray caster in a terminal.
 */
#ifndef TERMINAL_H
#define TERMINAL_H

#include "session.h"

/*
 * Plays interactively on standard output, which must be a terminal, until the
 * user quits. Draws the view with 24-bit colour half-block characters scaled to
 * the window, reads the keyboard in raw mode, and restores the terminal on
 * every way out (q, Ctrl-C, a fatal signal). Returns the process exit status.
 */
int runTerminalViewer(ViewKind view, float rayScale);

#endif

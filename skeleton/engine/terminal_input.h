/*
 * terminal_input.h - the terminal viewer's input side (terminal_input.c):
 * taking the terminal into raw mode and giving it back on every way out,
 * the signals that ask for that, and the keyboard. Only terminal.c, the
 * viewer's frame loop, uses it; terminal.h is the viewer's public surface.
 */
#ifndef TERMINAL_INPUT_H
#define TERMINAL_INPUT_H

#include <stddef.h>
#include "session.h"

/* ---- The terminal ---- */

/*
 * Makes standard input raw (no echo, no line editing; Ctrl-C and Ctrl-Z still
 * signal) and standard output the alternate screen, and installs the signal
 * handlers that put both back on a kill, a crash or Ctrl-Z. Returns 0, or -1
 * after a one-line message on stderr.
 */
int setUpTerminal(void);

/* Puts the terminal back as setUpTerminal found it and removes the handlers. */
void tearDownTerminal(void);

/* Writes all of bytes to fd with write() alone (safe in a signal handler). Returns 0, or -1 on an error. */
int writeAll(int fd, const char *bytes, size_t length);

/* A descriptor that turns readable when a signal has arrived: poll it beside standard input. */
int signalDescriptor(void);

/*
 * Takes what the signal handlers noted since the last call. After Ctrl-Z and
 * a continue, takes the terminal into raw mode again. Sets *resized when the
 * window may have changed size. Returns 0, or -1 if the terminal cannot be
 * set up again after Ctrl-Z.
 */
int takeArrivedSignals(int *resized);

/* ---- The keyboard ---- */

/* A control sequence longer than this is garbage; it must stay under half the key buffer. */
#define MAX_SEQUENCE_LENGTH 32

enum { HOLD_FORWARD, HOLD_BACK, HOLD_LEFT, HOLD_RIGHT, HOLD_COUNT };

/* Bytes read but not yet decoded: the start of an unfinished escape sequence. */
typedef struct {
    unsigned char bytes[2 * MAX_SEQUENCE_LENGTH];
    size_t length;
    double waitingSince;
} KeyReader;

/*
 * What the keys pressed so far ask for. A terminal reports key presses and
 * their auto-repeats but never releases, so a movement key counts as held for
 * a short while after its last press.
 */
typedef struct {
    KeyReader reader;
    double lastPress[HOLD_COUNT];
    double lastRunningPress;
    int runningToggled;
    int textureToggles, fisheyeToggles; /* presses not yet handed to playFrame */
    int viewPresses;                    /* m presses, for the viewer to act on */
    int redrawWanted;                   /* a key changed what the status line shows */
    int quitRequested;
    int paused; /* set by the viewer while the game is paused: then every key but q is ignored */
} Keyboard;

/* Forgets every key held and every toggle press not yet played. */
void forgetHeldKeys(Keyboard *keys);

/* Reads and handles what the keyboard has sent. Returns 0, or -1 when the terminal is gone. */
int readKeys(Keyboard *keys, double now);

/* Takes an unfinished escape sequence that has waited too long as the keys it holds (ESC alone first). */
void giveUpOnStaleSequence(Keyboard *keys, double now);

/* When giveUpOnStaleSequence will act on an unfinished escape sequence; -1 if there is none. */
double staleSequenceDeadline(const Keyboard *keys);

/* The controls of a frame played now; takes one waiting toggle press of each kind. */
FrameControls controlsForFrame(Keyboard *keys, double now);

/* TRUE while a movement key is held, or a toggle press is not yet played. */
int keysWantFrames(const Keyboard *keys, double now);

#endif

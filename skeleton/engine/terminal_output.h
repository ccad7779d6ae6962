/*
 * terminal_output.h - the terminal viewer's output side (terminal_output.c):
 * laying the view out in the window and drawing it with coloured half-block
 * characters. Only terminal.c, the viewer's frame loop, uses it; terminal.h
 * is the viewer's public surface.
 */
#ifndef TERMINAL_OUTPUT_H
#define TERMINAL_OUTPUT_H

#include <stddef.h>
#include <stdint.h>
#include "session.h"

typedef struct {
    int columns, rows;
    int tooSmall;      /* the window cannot show the game, which pauses it */
    int width, height; /* the scaled picture, in pixels */
    int left, top;     /* its place in the columns x 2 * (rows - 1) pixel grid */
} Layout;

/* The bytes of one frame, written to the terminal at once. */
typedef struct {
    char *bytes;
    size_t length, capacity;
    int outOfMemory;
} Output;

typedef struct {
    Layout layout;
    uint32_t *viewPixels; /* room for the largest view */
    uint32_t *picture;    /* the view scaled to the layout, as 0xRRGGBB */
    size_t pictureCapacity;
    Output out;
} Screen;

/* Sets up an empty screen with room for the largest view. Returns 0, or -1 out of memory. */
int prepareScreen(Screen *screen);

/* Lays the view out for the terminal's current size. Returns 0, or -1 out of memory. */
int fitScreenToTerminal(Screen *screen, ViewKind view);

/*
 * Renders the view (laid out by fitScreenToTerminal) and composes in
 * screen->out the frame that shows it, with a status line that says whether
 * the player is running and the frame rate (meanFrameInterval seconds a
 * frame; 0 until measured); or, in a window too small, a message that says so.
 */
void composeFrame(Screen *screen, ViewKind view, float rayScale, int running, double meanFrameInterval);

/* Frees what the screen holds. */
void releaseScreen(Screen *screen);

#endif

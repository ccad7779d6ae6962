/*
 * canvas.h - the screen a probe lends the drawing functions of Part 2, and
 * what it sends back about it.
 *
 * drawUntexturedWallColumn and drawTexturedWallColumn write into
 * screenBuffer. Their probe points screenBuffer at a screen of its own with
 * guard rows above and below it and, beyond those, memory that cannot be
 * touched at all, so that a write off the screen either lands where it is
 * seen or faults in the probe (which the runner survives); it never lands in
 * the probe's own state. Before each call every pixel holds a sentinel,
 * except column x on the screen, which holds what renderProjectedScene leaves
 * there before it draws a wall: the ceiling colour down to a split row, the
 * floor colour from it. After the call the probe sends column x row by row
 * and a count of the pixels changed anywhere else: raw pixels, judged by the
 * grader (pixels.h).
 *
 * The textured function is given a test texture in which every texel is
 * different and, in each texture column, brighter in blue row by row, so
 * that a pixel tells which texel it shows. It too lies between memory that
 * cannot be touched, with one row of padding either side that repeats the
 * texture's edge rows: reading one row past either end (a texel row computed
 * as 64 where 63 was meant) shows a right-looking texel, as the real engine's
 * neighbouring memory would, rather than crash.
 */
#ifndef GRADER_CANVAS_H
#define GRADER_CANVAS_H

#include <stdint.h>
#include "373assignment.h"

#define CANVAS_GUARD_ROWS 16          /* rows of sentinel above and below the screen */
#define CANVAS_SHOWN_GUARD_ROWS 4     /* column x's nearest guard rows, sent row by row */
#define CANVAS_COLUMN_ROWS (WINDOW_HEIGHT + 2 * CANVAS_SHOWN_GUARD_ROWS)
/* Alpha 0x5A: no colour shadeColor returns (always alpha 0xFF), so an untouched pixel is never a right one. */
#define CANVAS_SENTINEL 0x5A3C1E0Fu

/* The palette a column's pixels are read against, on the grader's side only (pixels.h): the ceiling, 64 wall
   colours, the floor. */
#define CANVAS_PALETTE_SIZE (TEXTURE_SIZE + 2)

/* One drawing call: its arguments and the state of column x before it. What a right column shows is never
   here: the probe is given what the call needs and nothing the grader will compare against. */
typedef struct {
    int32_t x;
    float top, length;        /* wallYStart and length */
    uint32_t color;           /* drawUntexturedWallColumn's abgrColor */
    float illumination;
    int32_t textureCol;       /* drawTexturedWallColumn's textureCol (the texture is the test texture) */
    int32_t split;            /* column x holds CEILING_COLOR above this row, FLOOR_COLOR from it down */
} DrawCase;

/* What a drawing call left on the canvas. */
typedef struct {
    uint32_t changedElsewhere;            /* pixels changed outside the column and its shown guard rows */
    int32_t firstElsewhereX, firstElsewhereY; /* the first of them in reading order (y < 0: above the screen) */
    uint32_t column[CANVAS_COLUMN_ROWS];  /* column x from row -CANVAS_SHOWN_GUARD_ROWS down */
} ColumnPixels;

/* The test texture's texel at (row, col): red 0x80, green 3 + 4 col, blue 3 + 4 row. */
static inline uint32_t canvasTexel(int row, int col)
{
    return RGBtoABGR(0x80, 3 + 4 * col, 3 + 4 * row);
}

/*
 * The probe's side (canvas.c). openCanvas maps both, before the sandbox is
 * locked down; returns 0, or -1 (errno set). prepareCanvas points
 * screenBuffer at the screen, fills column x as the case says and gives the
 * texture back its texels; readCanvas fills *out and puts every pixel back
 * to the sentinel, ready for the next case.
 */
int openCanvas(void);
Uint32 *canvasTexture(void);
void prepareCanvas(const DrawCase *draw);
void readCanvas(const DrawCase *draw, ColumnPixels *out);

#endif

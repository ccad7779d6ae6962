/*
 * window.h - where the 373gfx calls draw, and the overhead map's own options.
 *
 * The viewer points the "window" of 373gfx.h at a picture of its own before
 * it draws a view; nothing is drawn until it does.
 */
#ifndef WINDOW_H
#define WINDOW_H

#include "373gfx.h"

/* Changes where drawing goes: width x height pixels, row-major. NULL stops drawing. */
void setWindowTarget(Uint32 *pixels, int width, int height);

/* Returns the window's pixels and sets *width and *height, or returns NULL when there is none. */
Uint32 *currentWindowTarget(int *width, int *height);

/* Changes how renderOverheadMap draws each ray: rayScale times its length (1 by default). */
void setOverheadRayScale(float rayScale);

/* drawLine for ends anywhere, NaN and infinities included (a segment with one is skipped). */
void drawWindowLine(double x1, double y1, double x2, double y2);

#endif

/*
 * drawing.h - what the two drawing stages share: a column's case, the
 * palette the oracle fills for it, the answers a right column may give row
 * by row (pixels.h), and the columns the usual mistakes draw.
 *
 * The rule for a row y of column x (contracts, section 2), with bottom = top + length:
 *   - within one pixel of top or of bottom: either way (the wall's colour, or
 *     what is above or below it);
 *   - between them: the wall (flat: shadeColor(colour, illumination);
 *     textured: the shaded texel of row floor((y - top) * TEXTURE_SIZE /
 *     length), one texel, or one screen row's worth, either way);
 *   - above the wall: untouched or CEILING_COLOR; below it: untouched or
 *     FLOOR_COLOR (the probe's column holds those colours before the call);
 *   - off the screen, and every other column: untouched.
 */
#ifndef GRADER_DRAWING_H
#define GRADER_DRAWING_H

#include "checks/generate.h"
#include "grading/pixels.h"

/* Starts a case of a drawing function: the base state, the column's place and its split row. */
void startColumnCase(TestCase *test, int x, double top, double length);

/*
 * The top of a wall of that length (rounded to a float, as the call passes
 * it) centred on the horizon, in float exactly as renderProjectedScene (ours
 * and the 2015 kit's) computes it: the only tops a call can pass, so the
 * only ones the checks draw at (contracts, section 2).
 */
double centredTop(double length);

/*
 * Sets the case's colour argument or texture column, and fills its palette
 * (the grader's side of the case, in test->expect): a flat colour, or a
 * column of the test texture, shaded. Returns FALSE when the case is a poor
 * one: a wall colour that equals the ceiling's or the floor's, or a channel
 * times the illumination so near a whole number that float and double
 * arithmetic could truncate it apart.
 */
int setFlatColour(TestCase *test, uint32_t color);
int setTextureColumn(TestCase *test, int textureCol);

/* Sets the illumination (or picks one in 0.05..1) and, for a flat wall, picks a colour, so that the palette
   is a good one. */
void pickFlatColour(Random *random, TestCase *test, double illumination, int randomIllumination);
void pickTextureColumn(Random *random, TestCase *test, int textureCol, double illumination, int randomIllumination);

/* Describes the case for the report; adds its accepted answer and the known mistakes. */
void finishColumnCase(Arena *arena, TestCase *test, int textured);

#endif

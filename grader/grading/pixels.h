/*
 * pixels.h - what a drawing call left in its column, as numbers to judge.
 *
 * A probe sends column x's raw pixels (canvas.h). Each is read against the
 * case's palette, which the oracle filled with the colours a right answer
 * may show there: the ceiling colour, then the wall's 64 colours (the shaded
 * colour 64 times over for a flat wall; the shaded texels of the texture
 * column, row by row, for a textured one), then the floor colour. A pixel
 * becomes the index of the first palette entry it equals, so that
 *
 *     0 ceiling   1..64 the wall (texel row + 1)   65 floor   66 untouched
 *
 * and every set of right answers for a row is a range of indexes: the end
 * rows of a wall, which may go either way, take "ceiling or the first texel
 * rows" or "the last texel rows or floor". A pixel that is none of them (a
 * colour not shaded, a texel of another column) becomes -(1 + its value), so
 * that known mistakes can still be recognised exactly.
 *
 * The values of a column aspect: [0] the pixels changed outside the column
 * (and off the screen), [1] and [2] the first such pixel's x and y, then one
 * value per row from CANVAS_SHOWN_GUARD_ROWS rows above the screen down.
 */
#ifndef GRADER_PIXELS_H
#define GRADER_PIXELS_H

#include "core/text_buffer.h"
#include "grading/interval.h"
#include "probe/protocol.h"

#define COLUMN_HEADER_VALUES 3
#define COLUMN_VALUES (COLUMN_HEADER_VALUES + CANVAS_COLUMN_ROWS)
/* The index of screen row y (-CANVAS_SHOWN_GUARD_ROWS .. WINDOW_HEIGHT + CANVAS_SHOWN_GUARD_ROWS - 1). */
#define COLUMN_ROW_VALUE(y) (COLUMN_HEADER_VALUES + CANVAS_SHOWN_GUARD_ROWS + (y))

#define PIXEL_CEILING 0
#define PIXEL_FIRST_WALL 1
#define PIXEL_FLOOR (CANVAS_PALETTE_SIZE - 1)
#define PIXEL_UNTOUCHED CANVAS_PALETTE_SIZE

/* The number a pixel becomes against the case's palette (CANVAS_PALETTE_SIZE colours; see above). */
double pixelCode(const uint32_t *palette, uint32_t pixel);

/* Fills COLUMN_VALUES values from what the probe sent (NULL: nothing came, every value NaN). */
void observeColumn(const uint32_t *palette, const void *pixels, double *values);

/*
 * The index to show of a column that fails: the header when pixels changed
 * elsewhere, else the row that misses its answers by the most (a colour that
 * belongs nowhere counts as far), the first of those on a tie. The first row
 * that misses is often one texel out at the wall's top, which says less.
 */
int tellingColumnMisfit(const Interval *intervals, const double *values);

/* Describes the values at index focus (the header, or one row); textured names texel rows. */
void describeColumnValues(int textured, const double *values, int focus, Text *text);

/* Describes the answers the intervals at index focus accept. */
void describeColumnExpected(int textured, const Interval *intervals, int focus, Text *text);

#endif

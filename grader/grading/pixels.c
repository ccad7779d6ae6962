/*
 * pixels.c - reading a drawn column against its palette, and putting it
 * into words (pixels.h).
 */
#include <math.h>
#include "grading/pixels.h"

double pixelCode(const uint32_t *palette, uint32_t pixel)
{
    for (int i = 0; i < CANVAS_PALETTE_SIZE; i++)
        if (palette[i] == pixel)
            return i;
    return pixel == CANVAS_SENTINEL ? PIXEL_UNTOUCHED : -(1.0 + pixel);
}

void observeColumn(const uint32_t *palette, const void *pixels, double *values)
{
    const ColumnPixels *column = pixels;
    if (!column) {
        for (int i = 0; i < COLUMN_VALUES; i++)
            values[i] = NAN;
        return;
    }
    values[0] = column->changedElsewhere;
    values[1] = column->firstElsewhereX;
    values[2] = column->firstElsewhereY;
    for (int row = 0; row < CANVAS_COLUMN_ROWS; row++)
        values[COLUMN_HEADER_VALUES + row] = pixelCode(palette, column->column[row]);
}

int tellingColumnMisfit(const Interval *intervals, const double *values)
{
    int best = 0, bestFirm = 0;
    double worst = 0;
    for (int i = 0; i < COLUMN_VALUES; i++) {
        double value = values[i], low = intervals[i].low, high = intervals[i].high;
        if (value >= low && value <= high)
            continue;
        if (i < COLUMN_HEADER_VALUES)
            return i;
        double miss = !(value >= 0) ? INFINITY : value < low ? low - value : value - high;
        /* A row at a wall's end, which may go either way, says less than one that may not. */
        int firm = !(low <= PIXEL_CEILING && high >= PIXEL_FIRST_WALL) && !(low < PIXEL_FLOOR && high >= PIXEL_FLOOR);
        if (firm > bestFirm || (firm == bestFirm && miss > worst)) {
            worst = miss;
            best = i;
            bestFirm = firm;
        }
    }
    return best;
}

static void putColour(Text *text, uint32_t pixel)
{
    textPrintf(text, "the colour 0x%08X (red %u, green %u, blue %u", pixel, ABGRtoR(pixel), ABGRtoG(pixel),
               ABGRtoB(pixel));
    if (pixel >> 24 != 0xFF)
        textPrintf(text, ", alpha %u", pixel >> 24);
    textAppend(text, ")");
}

/* Names the colours of a code range [low, high], joined by "or". */
static void putCodes(Text *text, int textured, double low, double high)
{
    int parts = 0;
    if (low <= PIXEL_CEILING && high >= PIXEL_CEILING)
        textPrintf(text, "%sthe ceiling colour (as the column held it, or CEILING_COLOR painted)", parts++ ? " or " : "");
    double first = fmax(low, PIXEL_FIRST_WALL), last = fmin(high, PIXEL_FLOOR - 1);
    if (first <= last && !textured)
        textPrintf(text, "%sthe wall's colour, shaded", parts++ ? " or " : "");
    else if (first <= last && first == last)
        textPrintf(text, "%stexel row %.0f of the texture column, shaded", parts++ ? " or " : "", first - 1);
    else if (first <= last)
        textPrintf(text, "%stexel rows %.0f to %.0f of the texture column, shaded", parts++ ? " or " : "", first - 1,
                   last - 1);
    if (low <= PIXEL_FLOOR && high >= PIXEL_FLOOR)
        textPrintf(text, "%sthe floor colour (as the column held it, or FLOOR_COLOR painted)", parts++ ? " or " : "");
    if (low <= PIXEL_UNTOUCHED && high >= PIXEL_UNTOUCHED)
        textPrintf(text, "%suntouched", parts++ ? " or " : "");
    if (high < 0 && low == high)
        putColour(text, (uint32_t)(-high - 1));
    else if (!parts)
        textAppend(text, "another colour");
}

static void putRow(Text *text, int focus)
{
    int y = focus - COLUMN_ROW_VALUE(0);
    textPrintf(text, "row %d%s: ", y, y < 0 ? " (above the screen)" : y >= WINDOW_HEIGHT ? " (below the screen)" : "");
}

void describeColumnValues(int textured, const double *values, int focus, Text *text)
{
    if (focus < COLUMN_HEADER_VALUES) {
        if (isnan(values[0]))
            textAppend(text, "nothing");
        else if (values[0] == 0)
            textAppend(text, "no pixel changed outside the column");
        else
            textPrintf(text, "%.0f pixel%s changed outside the column or off the screen, the first at (%.0f, %.0f)",
                       values[0], values[0] == 1 ? "" : "s", values[1], values[2]);
        return;
    }
    putRow(text, focus);
    double code = values[focus];
    if (isnan(code))
        textAppend(text, "nothing");
    else if (code < 0)
        putColour(text, (uint32_t)(-code - 1));
    else
        putCodes(text, textured, code, code);
}

void describeColumnExpected(int textured, const Interval *intervals, int focus, Text *text)
{
    if (focus < COLUMN_HEADER_VALUES) {
        textAppend(text, "no pixel changed outside the column (nothing off the screen, nothing in another column)");
        return;
    }
    putRow(text, focus);
    putCodes(text, textured, intervals[focus].low, intervals[focus].high);
}

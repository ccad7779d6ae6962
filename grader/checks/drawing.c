/*
 * drawing.c - the column model of drawing.h: cases, palettes, the answers a
 * right column gives and the columns of the usual mistakes.
 */
#include <math.h>
#include <string.h>
#include "checks/drawing.h"

/* "Within one pixel" of an end of the wall, with room for float rounding of top + length. */
#define END_ROW_SLACK 1.001
/* A channel times the illumination nearer a whole number than this (and not on it) is a poor case. */
#define TRUNCATION_MARGIN 1e-4

typedef enum { ROW_ABOVE, ROW_WALL, ROW_BELOW, ROW_EITHER } RowKind;

static Interval anything(void)
{
    Interval interval = {-INFINITY, INFINITY};
    return interval;
}

static Interval between(double low, double high)
{
    Interval interval = {low, high};
    return interval;
}

double centredTop(double length)
{
    float height = (float)length;
    return (WINDOW_HEIGHT - height) / 2.0f;
}

void startColumnCase(TestCase *test, int x, double top, double length)
{
    baseCase(&test->input);
    DrawCase *draw = &test->input.draw;
    draw->x = x;
    draw->top = (float)top;
    draw->length = (float)length;
    /* The ceiling's colour down to the last row near the top, which may go either way, so that such a
       row left alone shows what is right there; the floor's from the row after it. */
    double split = floor(draw->top + END_ROW_SLACK) + 1;
    draw->split = split < 0 ? 0 : split > WINDOW_HEIGHT ? WINDOW_HEIGHT : (int32_t)split;
}

/* TRUE when float and double arithmetic truncate channel * illumination alike (see setFlatColour). */
static int truncatesAlike(uint32_t color, double illumination)
{
    uint32_t channels[3] = {color & 0xFF, (color >> 8) & 0xFF, (color >> 16) & 0xFF};
    for (int c = 0; c < 3; c++) {
        double product = channels[c] * illumination, nearest = round(product);
        if (product != nearest && fabs(product - nearest) < TRUNCATION_MARGIN)
            return 0;
    }
    return 1;
}

static int paletteIsClear(const uint32_t *palette)
{
    for (int i = PIXEL_FIRST_WALL; i < PIXEL_FLOOR; i++)
        if (palette[i] == CEILING_COLOR || palette[i] == FLOOR_COLOR)
            return 0;
    return 1;
}

int setFlatColour(TestCase *test, uint32_t color)
{
    DrawCase *draw = &test->input.draw;
    uint32_t *palette = test->expect.palette;
    draw->color = color;
    palette[PIXEL_CEILING] = CEILING_COLOR;
    palette[PIXEL_FLOOR] = FLOOR_COLOR;
    for (int i = PIXEL_FIRST_WALL; i < PIXEL_FLOOR; i++)
        palette[i] = oracleShade(color, draw->illumination);
    return truncatesAlike(color, draw->illumination) && paletteIsClear(palette);
}

int setTextureColumn(TestCase *test, int textureCol)
{
    DrawCase *draw = &test->input.draw;
    uint32_t *palette = test->expect.palette;
    int alike = 1;
    draw->textureCol = textureCol;
    palette[PIXEL_CEILING] = CEILING_COLOR;
    palette[PIXEL_FLOOR] = FLOOR_COLOR;
    for (int row = 0; row < TEXTURE_SIZE; row++) {
        uint32_t texel = canvasTexel(row, textureCol);
        palette[PIXEL_FIRST_WALL + row] = oracleShade(texel, draw->illumination);
        alike &= truncatesAlike(texel, draw->illumination);
    }
    return alike && paletteIsClear(palette);
}

static uint32_t randomColour(Random *random)
{
    /* Mostly the kit's own wall colours, sometimes any colour at all. */
    static const uint32_t KIT[] = {RGBtoABGR(178, 34, 34), RGBtoABGR(46, 139, 87), RGBtoABGR(65, 105, 225),
                                   RGBtoABGR(225, 225, 215)};
    if (randomInt(random, 0, 2))
        return KIT[randomInt(random, 0, 3)];
    return RGBtoABGR(randomInt(random, 0, 255), randomInt(random, 0, 255), randomInt(random, 0, 255));
}

void pickFlatColour(Random *random, TestCase *test, double illumination, int randomIllumination)
{
    do
        test->input.draw.illumination = (float)(randomIllumination ? uniform(random, 0.05, 1) : illumination);
    while (!setFlatColour(test, randomColour(random)));
}

void pickTextureColumn(Random *random, TestCase *test, int textureCol, double illumination, int randomIllumination)
{
    do
        test->input.draw.illumination = (float)(randomIllumination ? uniform(random, 0.05, 1) : illumination);
    while (!setTextureColumn(test, textureCol) && randomIllumination);
}

static RowKind rowKind(const DrawCase *draw, int y)
{
    double top = draw->top, bottom = (double)draw->top + draw->length;
    if (fabs(y - top) <= END_ROW_SLACK || fabs(y - bottom) <= END_ROW_SLACK)
        return ROW_EITHER;
    if (y >= top && y < bottom)
        return ROW_WALL;
    return y < top ? ROW_ABOVE : ROW_BELOW;
}

static int prefillCode(const DrawCase *draw, int y)
{
    return y < draw->split ? PIXEL_CEILING : PIXEL_FLOOR;
}

/* Where a texture row comes from: the contract's formula, or a mistake's. */
typedef double (*TextureRow)(const DrawCase *draw, double y);

static double formulaRow(const DrawCase *draw, double y)
{
    return oracleTextureRow(y, draw->top, draw->length);
}

/* The texel rows screen row y may show: one texel, or one screen row's worth, either way; clamped. */
static void texelRange(const DrawCase *draw, TextureRow row, int y, int *low, int *high)
{
    double here = row(draw, y), before = row(draw, y - 1), after = row(draw, y + 1);
    double least = fmin(here - 1, fmin(before, after)), most = fmax(here + 1, fmax(before, after));
    *low = least < 0 ? 0 : least > TEXTURE_SIZE - 1 ? TEXTURE_SIZE - 1 : (int)floor(least);
    *high = most < 0 ? 0 : most > TEXTURE_SIZE - 1 ? TEXTURE_SIZE - 1 : (int)floor(most);
}

/* The codes of a set of texel rows [low, high], from each row's code (pixels.h): one range, or any value
   when they are not all of one kind. */
static Interval codesOfRows(const double *codes, int low, int high)
{
    double least = INFINITY, most = -INFINITY;
    for (int r = low; r <= high; r++) {
        least = fmin(least, codes[r]);
        most = fmax(most, codes[r]);
    }
    return least < 0 && most >= 0 ? anything() : between(least, most);
}

/* Fills codes[y] with what a right wall row y shows: the palette's first match of each accepted texel. */
static void wallCodesOfRows(const DrawCase *draw, const uint32_t *palette, int textured, Interval *codes)
{
    double texelCodes[TEXTURE_SIZE];
    for (int r = 0; r < TEXTURE_SIZE; r++)
        texelCodes[r] = pixelCode(palette, palette[PIXEL_FIRST_WALL + r]);
    for (int y = 0; y < WINDOW_HEIGHT; y++) {
        int low, high;
        texelRange(draw, formulaRow, y, &low, &high);
        codes[y] = textured ? codesOfRows(texelCodes, low, high) : exactly(PIXEL_FIRST_WALL);
    }
}

static Interval *expectedColumn(Arena *arena, const DrawCase *draw, const uint32_t *palette, int textured)
{
    Interval walls[WINDOW_HEIGHT];
    wallCodesOfRows(draw, palette, textured, walls);
    Interval *values = newIntervals(arena, COLUMN_VALUES);
    values[0] = exactly(0);
    values[1] = values[2] = anything();
    for (int y = -CANVAS_SHOWN_GUARD_ROWS; y < WINDOW_HEIGHT + CANVAS_SHOWN_GUARD_ROWS; y++) {
        Interval *value = &values[COLUMN_ROW_VALUE(y)];
        if (y < 0 || y >= WINDOW_HEIGHT) {
            *value = exactly(PIXEL_UNTOUCHED);
            continue;
        }
        double top = draw->top, bottom = (double)draw->top + draw->length;
        int nearTop = fabs(y - top) <= END_ROW_SLACK, nearBottom = fabs(y - bottom) <= END_ROW_SLACK;
        Interval wall = walls[y];
        switch (rowKind(draw, y)) {
        case ROW_ABOVE: *value = exactly(PIXEL_CEILING); break;
        case ROW_BELOW: *value = exactly(PIXEL_FLOOR); break;
        case ROW_WALL: *value = wall; break;
        case ROW_EITHER:
            /* The ceiling, or the wall's first texels (texelRange reaches row 0 here); likewise at the bottom. */
            *value = between(nearTop ? PIXEL_CEILING : wall.low, nearBottom ? PIXEL_FLOOR : wall.high);
            break;
        }
    }
    return values;
}

/* A mistake's column: every value free until the mistake's rows are set. */
static Interval *freeColumn(Arena *arena)
{
    Interval *values = newIntervals(arena, COLUMN_VALUES);
    for (int i = 0; i < COLUMN_VALUES; i++)
        values[i] = anything();
    return values;
}

/* A textured wall drawn wrongly: texel rows from another formula, or texels from the wrong place. */
typedef struct {
    TextureRow row;
    int transposed;   /* texture[textureCol * TEXTURE_SIZE + r] */
    int unshaded;     /* the texel as it is */
    int columnZero;   /* textureCol ignored */
    const char *hint;
} TextureMistake;

static double unscaledRow(const DrawCase *draw, double y)
{
    return y - draw->top;
}

static double upsideDownRow(const DrawCase *draw, double y)
{
    return TEXTURE_SIZE - formulaRow(draw, y);
}

static double rowWithoutTop(const DrawCase *draw, double y)
{
    return y * TEXTURE_SIZE / draw->length;
}

static Interval *textureMistake(Arena *arena, const DrawCase *draw, const uint32_t *palette,
                                const TextureMistake *mistake)
{
    /* The code of the colour each texel row gives this mistake, worked out once for all the rows. */
    double codes[TEXTURE_SIZE];
    for (int r = 0; r < TEXTURE_SIZE; r++) {
        int col = mistake->columnZero ? 0 : draw->textureCol;
        uint32_t texel = mistake->transposed ? canvasTexel(col, r) : canvasTexel(r, col);
        codes[r] = pixelCode(palette, mistake->unshaded ? texel : oracleShade(texel, draw->illumination));
    }
    Interval *values = freeColumn(arena);
    for (int y = 0; y < WINDOW_HEIGHT; y++) {
        if (rowKind(draw, y) != ROW_WALL)
            continue;
        int low, high;
        texelRange(draw, mistake->row, y, &low, &high);
        values[COLUMN_ROW_VALUE(y)] = codesOfRows(codes, low, high);
    }
    return values;
}

/* A flat wall in the wrong colour, every wall row. */
static Interval *flatMistake(Arena *arena, const DrawCase *draw, const uint32_t *palette, uint32_t color)
{
    Interval *values = freeColumn(arena), code = exactly(pixelCode(palette, color));
    for (int y = 0; y < WINDOW_HEIGHT; y++)
        if (rowKind(draw, y) == ROW_WALL)
            values[COLUMN_ROW_VALUE(y)] = code;
    return values;
}

/* Nothing drawn: the wall's rows as the column held them. */
static Interval *nothingDrawn(Arena *arena, const DrawCase *draw)
{
    Interval *values = freeColumn(arena);
    for (int y = 0; y < WINDOW_HEIGHT; y++)
        if (rowKind(draw, y) == ROW_WALL)
            values[COLUMN_ROW_VALUE(y)] = exactly(prefillCode(draw, y));
    return values;
}

/* The rows of a wall taken from row 0 instead of from wallYStart. */
static Interval *fromRowZero(Arena *arena, const DrawCase *draw)
{
    Interval *values = freeColumn(arena);
    for (int y = 1; y < WINDOW_HEIGHT; y++) {
        if (y < draw->length - 1)
            values[COLUMN_ROW_VALUE(y)] = exactly(PIXEL_FIRST_WALL);
        else if (y > draw->length + 1)
            values[COLUMN_ROW_VALUE(y)] = exactly(prefillCode(draw, y));
    }
    return values;
}

/* The ceiling painted below the wall and the floor above it. */
static Interval *swappedBackground(Arena *arena, const DrawCase *draw)
{
    Interval *values = freeColumn(arena);
    int rows = 0;
    for (int y = 0; y < WINDOW_HEIGHT; y++) {
        RowKind kind = rowKind(draw, y);
        if (kind == ROW_ABOVE || kind == ROW_BELOW) {
            values[COLUMN_ROW_VALUE(y)] = exactly(kind == ROW_ABOVE ? PIXEL_FLOOR : PIXEL_CEILING);
            rows++;
        }
    }
    return rows ? values : NULL;
}

/*
 * A texel row read above the texture: the whole row just above wallYStart
 * (where a start row truncated from wallYStart lies) drawn with r =
 * (y - wallYStart) * TEXTURE_SIZE / length, which is below 0 there, shows a
 * colour that is no texel of the column. NULL where that r is above -1,
 * whose read shows the padding's copy of texel row 0 (canvas.h).
 */
static Interval *aboveTheTexture(Arena *arena, const DrawCase *draw)
{
    double above = floor(draw->top);
    if (above < 0 || above >= WINDOW_HEIGHT || (draw->top - above) * TEXTURE_SIZE / draw->length < 1)
        return NULL;
    Interval *values = freeColumn(arena);
    values[COLUMN_ROW_VALUE((int)above)] = between(-INFINITY, -0.5);
    return values;
}

static Interval *wroteElsewhere(Arena *arena)
{
    Interval *values = freeColumn(arena);
    values[0] = atLeast(1);
    return values;
}

static void describeColumn(Arena *arena, TestCase *test, int textured)
{
    const DrawCase *draw = &test->input.draw;
    const char *place = arenaPrintf(arena, "x = %d, wallYStart = %.7g, length = %.7g", draw->x, draw->top,
                                    draw->length);
    if (textured)
        test->description = arenaPrintf(arena, "%s, texture = the test texture (texel (row r, column c) is "
                                               "RGBtoABGR(128, 3 + 4c, 3 + 4r)), textureCol = %d, illumination = %.7g",
                                        place, draw->textureCol, draw->illumination);
    else
        test->description = arenaPrintf(arena, "%s, abgrColor = 0x%08X, illumination = %.7g (so the wall's colour "
                                               "is 0x%08X)", place, draw->color, draw->illumination,
                                        test->expect.palette[PIXEL_FIRST_WALL]);
}

#define OUTSIDE_HINT "only column x of the screen may change: pixel (x, y) is " \
                     "screenBuffer[XY_TO_SCREEN_INDEX(x, y)], and y must stay within 0..WINDOW_HEIGHT-1 " \
                     "(clip the wall to the screen)"
#define NOTHING_HINT "the wall's rows were left as they were: draw every row y with wallYStart <= y < " \
                     "wallYStart + length, clipped to 0..WINDOW_HEIGHT-1"

void finishColumnCase(Arena *arena, TestCase *test, int textured)
{
    const DrawCase *draw = &test->input.draw;
    const uint32_t *palette = test->expect.palette;
    describeColumn(arena, test, textured);
    addAccepted(&test->expect, expectedColumn(arena, draw, palette, textured));
    addMistake(&test->expect, wroteElsewhere(arena), OUTSIDE_HINT);
    addMistake(&test->expect, nothingDrawn(arena, draw), NOTHING_HINT);
    Interval *swapped = swappedBackground(arena, draw);
    if (swapped)
        addMistake(&test->expect, swapped, "the ceiling is above the wall (CEILING_COLOR) and the floor below it "
                                           "(FLOOR_COLOR): they are swapped");
    if (!textured) {
        addMistake(&test->expect, flatMistake(arena, draw, palette, draw->color),
                   "the colour is not shaded: draw shadeColor(abgrColor, illumination)");
        addMistake(&test->expect, flatMistake(arena, draw, palette, DARKEN_COLOR(draw->color)),
                   "the colour is darkened by half whatever the illumination: draw "
                   "shadeColor(abgrColor, illumination)");
        addMistake(&test->expect, fromRowZero(arena, draw),
                   "the wall's rows start at wallYStart, not at row 0: row y is in the wall when wallYStart <= y < "
                   "wallYStart + length");
        return;
    }
    static const TextureMistake MISTAKES[] = {
        {formulaRow, 0, 1, 0, "the texels are not shaded: draw shadeColor(texel, illumination)"},
        {formulaRow, 1, 0, 0, "the texture index is transposed: texel (row r, column textureCol) is "
                              "texture[r * TEXTURE_SIZE + textureCol] (XY_TO_TEXTURE_INDEX(textureCol, r))"},
        {formulaRow, 0, 0, 1, "textureCol is not used: the texel is texture[r * TEXTURE_SIZE + textureCol]"},
        {unscaledRow, 0, 0, 0, "the texture row is not scaled: the 64 rows stretch over the wall's length, "
                               "r = (y - wallYStart) * TEXTURE_SIZE / length"},
        {upsideDownRow, 0, 0, 0, "the texture is upside down: row 0 is at the top of the wall, "
                                 "r = (y - wallYStart) * TEXTURE_SIZE / length"},
        {rowWithoutTop, 0, 0, 0, "the texture row is counted from the top of the screen: count it from the top of "
                                 "the wall, r = (y - wallYStart) * TEXTURE_SIZE / length"},
    };
    for (size_t m = 0; m < sizeof MISTAKES / sizeof MISTAKES[0]; m++)
        addMistake(&test->expect, textureMistake(arena, draw, palette, &MISTAKES[m]), MISTAKES[m].hint);
    /* Last: it says nothing of the wall's other rows, so where another mistake fits as well, that one is shown. */
    Interval *above = aboveTheTexture(arena, draw);
    if (above)
        addMistake(&test->expect, above, "the row just above wallYStart (a start row truncated or rounded down) "
                                         "read a texel above the texture: r = (y - wallYStart) * TEXTURE_SIZE / "
                                         "length is below 0 there, so keep r within 0..TEXTURE_SIZE-1, or start "
                                         "at the first row at or below wallYStart");
}

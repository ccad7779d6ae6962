/*
 * untextured.c - the checks of Part 2's stage untextured:
 * drawUntexturedWallColumn paints the wall's rows of one screen column in
 * its colour shaded, and nothing else (drawing.h for the rules).
 */
#include <math.h>
#include "checks/drawing.h"

typedef enum { SHAPE_CENTRED, SHAPE_TALL, SHAPE_SHORT, SHAPE_EDGE } Shape;

/* A check's variant: its shape, and this flag for any illumination rather than renderProjectedScene's two. */
#define SHAPE_BITS 3
#define ANY_ILLUMINATION 4

/*
 * A wall of the given shape at a random column (or a screen edge), centred
 * on the horizon as renderProjectedScene draws every wall: tall ones are
 * clipped at both ends.
 */
static void placeColumn(Random *random, TestCase *test, Shape shape, int i)
{
    int x = randomInt(random, 0, WINDOW_WIDTH - 1);
    double length;
    switch (shape) {
    case SHAPE_TALL:
        length = pow(10, uniform(random, log10(WINDOW_HEIGHT + 2.0), log10(4000.0)));
        break;
    case SHAPE_SHORT:
        length = i == 0 ? uniform(random, 0.3, 0.9) : uniform(random, 1.5, 40);
        break;
    case SHAPE_EDGE:
        x = i % 2 ? WINDOW_WIDTH - 1 : 0;
        length = i < 2 ? uniform(random, WINDOW_HEIGHT + 10, 2500) : uniform(random, 40, 400);
        break;
    default:
        length = uniform(random, 40, WINDOW_HEIGHT - 10);
        break;
    }
    startColumnCase(test, x, centredTop(length), length);
}

static void fillColumnCases(Generator *g, Check *check)
{
    Shape shape = (Shape)(g->variant & SHAPE_BITS);
    int randomIllumination = (g->variant & ANY_ILLUMINATION) != 0;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        placeColumn(&g->random, test, shape, i);
        /* The two lights renderProjectedScene uses, or any. */
        double illumination = i % 2 ? 1.0 : 0.5;
        if (randomIllumination && i < 2)
            illumination = i == 0 ? 0.0 : 1.0;
        pickFlatColour(&g->random, test, illumination, randomIllumination && i >= 2);
        finishColumnCase(g->set->arena, test, 0);
    }
}

#define COLUMN_HINT                                                                                          \
    "column x becomes shadeColor(abgrColor, illumination) in rows wallYStart to wallYStart + length, clipped "  \
    "to 0..WINDOW_HEIGHT-1, and nothing else changes (a crash here is almost always a write outside "          \
    "screenBuffer)"
/* What every check of the stage shares. */
#define COLUMN_CHECK                                                                                         \
    .function = FN_UNTEXTURED_COLUMN, .aspect = ASPECT_WALL_COLUMN, .hint = COLUMN_HINT, .fill = fillColumnCases

static const CheckSpec CHECKS[] = {
    {COLUMN_CHECK, .id = "untextured.wall",
     .name = "drawUntexturedWallColumn paints the wall's rows of column x, shaded",
     .variant = SHAPE_CENTRED, .weight = 2, .cases = 10, .publicCases = 3},
    {COLUMN_CHECK, .id = "untextured.tall", .name = "drawUntexturedWallColumn clips a wall taller than the screen",
     .variant = SHAPE_TALL, .weight = 1, .cases = 6, .publicCases = 2},
    {COLUMN_CHECK, .id = "untextured.short",
     .name = "drawUntexturedWallColumn draws short walls, down to under a pixel",
     .variant = SHAPE_SHORT, .weight = 1, .dependsOn = "untextured.wall", .cases = 8, .publicCases = 2},
    {COLUMN_CHECK, .id = "untextured.illumination",
     .name = "drawUntexturedWallColumn shades the colour by any illumination (shadeColor)",
     .variant = SHAPE_CENTRED | ANY_ILLUMINATION, .weight = 1, .cases = 8, .publicCases = 2},
    {COLUMN_CHECK, .id = "untextured.screen-edges",
     .name = "drawUntexturedWallColumn stays in its column at the screen's left and right edges",
     .variant = SHAPE_EDGE, .weight = 1, .cases = 4, .publicCases = 2},
};

const StageChecks UNTEXTURED_CHECKS = STAGE_CHECKS(CHECKS);

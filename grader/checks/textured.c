/*
 * textured.c - the checks of Part 2's stage textured: drawTexturedWallColumn
 * stretches one column of a texture over the wall's rows, shaded, and
 * changes nothing else (drawing.h for the rules). The texture is the test
 * texture (canvas.h), whose every texel says which it is.
 */
#include <math.h>
#include "checks/drawing.h"

typedef enum { SHAPE_MAGNIFIED, SHAPE_MINIFIED, SHAPE_TALL, SHAPE_EDGE } Shape;

/* A check's variant: its shape, and flags for texture columns 0 and TEXTURE_SIZE - 1 in its first cases, and
   for any illumination rather than renderProjectedScene's two. */
#define SHAPE_BITS 3
#define EDGE_COLUMNS 4
#define ANY_ILLUMINATION 8

/*
 * A wall of the given shape at a random column (or a screen edge), centred
 * on the horizon as renderProjectedScene draws every wall.
 */
static void placeColumn(Random *random, TestCase *test, Shape shape, int i)
{
    int x = randomInt(random, 0, WINDOW_WIDTH - 1);
    double length;
    switch (shape) {
    case SHAPE_MINIFIED:
        /* The first: a wall of 4 to 17 rows whose top row starts at least 0.6 of a row above wallYStart, so that
           a texel row counted from that whole row is 2 or more texels above the texture (it must be kept at 0),
           in the public cases as in the hidden ones. */
        length = i == 0 ? 2 * (randomInt(random, 2, 8) + uniform(random, 0.1, 0.4)) : uniform(random, 4, TEXTURE_SIZE);
        break;
    case SHAPE_TALL:
        length = pow(10, uniform(random, log10(WINDOW_HEIGHT + 2.0), log10(4000.0)));
        break;
    case SHAPE_EDGE:
        x = i % 2 ? WINDOW_WIDTH - 1 : 0;
        length = i < 2 ? uniform(random, WINDOW_HEIGHT + 10, 2500) : uniform(random, 40, 400);
        break;
    default:
        length = uniform(random, TEXTURE_SIZE, WINDOW_HEIGHT - 10);
        break;
    }
    startColumnCase(test, x, centredTop(length), length);
}

static void fillColumnCases(Generator *g, Check *check)
{
    Shape shape = (Shape)(g->variant & SHAPE_BITS);
    int anyColumn = (g->variant & EDGE_COLUMNS) != 0, randomIllumination = (g->variant & ANY_ILLUMINATION) != 0;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        placeColumn(&g->random, test, shape, i);
        int textureCol = randomInt(&g->random, 1, TEXTURE_SIZE - 2);
        if (anyColumn && i < 2)
            textureCol = i == 0 ? 0 : TEXTURE_SIZE - 1;
        double illumination = i % 2 ? 1.0 : 0.5;
        pickTextureColumn(&g->random, test, textureCol, illumination, randomIllumination);
        finishColumnCase(g->set->arena, test, 1);
    }
}

#define COLUMN_HINT                                                                                          \
    "row y of the wall shows shadeColor(texture[r * TEXTURE_SIZE + textureCol], illumination) with "           \
    "r = (y - wallYStart) * TEXTURE_SIZE / length, rows clipped to 0..WINDOW_HEIGHT-1 (a crash here is almost " \
    "always a write outside screenBuffer, or a read outside the texture: keep r within 0..TEXTURE_SIZE-1)"
/* What every check of the stage shares. */
#define COLUMN_CHECK                                                                                         \
    .function = FN_TEXTURED_COLUMN, .aspect = ASPECT_TEXTURED_COLUMN, .hint = COLUMN_HINT, .fill = fillColumnCases

static const CheckSpec CHECKS[] = {
    {COLUMN_CHECK, .id = "textured.magnified",
     .name = "drawTexturedWallColumn stretches the texture column over a wall taller than the texture",
     .variant = SHAPE_MAGNIFIED, .weight = 2, .cases = 10, .publicCases = 3},
    {COLUMN_CHECK, .id = "textured.minified",
     .name = "drawTexturedWallColumn shrinks the texture column onto a wall shorter than the texture",
     .variant = SHAPE_MINIFIED, .weight = 1, .dependsOn = "textured.magnified", .cases = 8, .publicCases = 2},
    {COLUMN_CHECK, .id = "textured.tall", .name = "drawTexturedWallColumn clips a wall taller than the screen",
     .variant = SHAPE_TALL, .weight = 1, .cases = 6, .publicCases = 2},
    {COLUMN_CHECK, .id = "textured.columns",
     .name = "drawTexturedWallColumn shows texture column textureCol, edges included",
     .variant = SHAPE_MAGNIFIED | EDGE_COLUMNS, .weight = 1, .cases = 6, .publicCases = 2},
    {COLUMN_CHECK, .id = "textured.illumination",
     .name = "drawTexturedWallColumn shades every texel by any illumination (shadeColor)",
     .variant = SHAPE_MAGNIFIED | ANY_ILLUMINATION, .weight = 1, .cases = 6, .publicCases = 2},
    {COLUMN_CHECK, .id = "textured.screen-edges",
     .name = "drawTexturedWallColumn stays in its column at the screen's left and right edges",
     .variant = SHAPE_EDGE, .weight = 1, .cases = 4, .publicCases = 2},
};

const StageChecks TEXTURED_CHECKS = STAGE_CHECKS(CHECKS);

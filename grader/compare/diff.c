/*
 * diff.c - comparing two runs, stage by stage, in the order the engine runs
 * them: the setup, the pose after the key script, the ray directions, the
 * step vectors, the hits, the pictures. The first place they part is the
 * likely cause; everything after it differs because of it.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "373assignment.h"
#include "compare/diff.h"
#include "core/files.h"
#include "png.h"
#include "core/paths.h"

#define DIRECTION_TOLERANCE 1e-4
#define STRIP_HEIGHT 8 /* the band over the scene diff that marks each column's ray */

static int near(double a, double b, double tolerance)
{
    if (isnan(a) || isnan(b))
        return isnan(a) && isnan(b);
    if (isinf(a) || isinf(b))
        return a == b;
    return fabs(a - b) <= tolerance * (1 + fmax(fabs(a), fabs(b)));
}

static int sameVector(Vector3f a, Vector3f b, double tolerance)
{
    return near(a.x, b.x, tolerance) && near(a.y, b.y, tolerance);
}

/* A step vector parallel to the grid is huge by design; two such agree if both are. */
static int sameStep(Vector3f a, Vector3f b)
{
    double la = hypot(a.x, a.y), lb = hypot(b.x, b.y);
    if (la > 1e4 && lb > 1e4 && isfinite(la) && isfinite(lb))
        return 1;
    return sameVector(a, b, 1e-3);
}

static double hitError(Ray a, Ray b)
{
    return hypot((double)a.vec.x - b.vec.x, (double)a.vec.y - b.vec.y);
}

static int hitsAgree(Ray student, Ray reference)
{
    double length = hypot(reference.vec.x, reference.vec.y);
    return hitError(student, reference) <= 0.05 + 1e-4 * length;
}

static int sameMatrix(const Matrix3f a, const Matrix3f b)
{
    for (int i = 0; i < 9; i++)
        if (!near(a[i / 3][i % 3], b[i / 3][i % 3], 1e-5))
            return 0;
    return 1;
}

static const char *const STEP_NAMES[STEP_KINDS] = {"findInitialVerticalRayStepVector",
                                                   "findInitialHorizontalRayStepVector",
                                                   "findVerticalRayStepVector", "findHorizontalRayStepVector"};

/* Takes a scene; finds the rows of column x that are wall, not the ceiling or floor renderProjectedScene painted. */
static void wallSpan(const uint32_t *scene, int x, int *first, int *last)
{
    *first = WINDOW_HEIGHT, *last = -1;
    for (int y = 0; y < WINDOW_HEIGHT; y++)
        if (scene[y * WINDOW_WIDTH + x] != (y < WINDOW_HEIGHT / 2 ? CEILING_COLOR : FLOOR_COLOR)) {
            *first = y < *first ? y : *first;
            *last = y;
        }
}

/*
 * Where the rays agree and the scenes do not, tells the height functions from
 * the drawing ones: walls of other heights, or the same walls in other
 * pixels. A row at either end of a wall may go either way, so a difference
 * of one row there is no culprit at all.
 */
static const char *sceneCulprit(const uint32_t *student, const uint32_t *reference, Text *why)
{
    int pixelColumn = -1, pixelRow = 0;
    for (int x = 0; x < WINDOW_WIDTH; x++) {
        int mineFirst, mineLast, theirFirst, theirLast;
        wallSpan(student, x, &mineFirst, &mineLast);
        wallSpan(reference, x, &theirFirst, &theirLast);
        if (abs(mineFirst - theirFirst) > 1 || abs(mineLast - theirLast) > 1) {
            textPrintf(why, "column %d's wall covers rows %d to %d; the reference's covers rows %d to %d", x,
                       mineFirst, mineLast, theirFirst, theirLast);
            return "the wall heights (Part 2, stage height): calculateWallColumnHeight or getUndistortedRayLength";
        }
        for (int y = theirFirst + 2; y < theirLast - 1 && pixelColumn < 0; y++)
            if (student[y * WINDOW_WIDTH + x] != reference[y * WINDOW_WIDTH + x])
                pixelColumn = x, pixelRow = y;
    }
    if (pixelColumn < 0) {
        textAppend(why, "the scenes differ only in the first or last row of some walls, where either way is right");
        return NULL;
    }
    textPrintf(why, "the walls are as tall as the reference's, but pixel (%d, %d) is 0x%08X; the reference's is "
                    "0x%08X", pixelColumn, pixelRow, student[pixelRow * WINDOW_WIDTH + pixelColumn],
               reference[pixelRow * WINDOW_WIDTH + pixelColumn]);
    return "the wall columns' pixels (Part 2): drawTexturedWallColumn (stage textured) or "
           "getTextureColumnNumberForRay (stage texcol); with textures off, drawUntexturedWallColumn";
}

/* Finds the first stage at which the student's run parts from the reference's. */
static const char *findCulprit(const RenderRun *student, const RenderRun *reference, int withScene, Text *why)
{
    const RenderState *s = &student->state, *r = &reference->state;
    if (!student->haveState)
        return "the run did not get that far (see above)";
    if (!near(s->distFromViewplane, r->distFromViewplane, 1e-5)) {
        textPrintf(why, "distFromViewplane is %g; the reference's is %g", s->distFromViewplane, r->distFromViewplane);
        return "setupRaycaster (stage 2)";
    }
    for (int which = 0; which < 2; which++) {
        const float (*mine)[3] = which ? s->counterClockwiseRotation : s->clockwiseRotation;
        const float (*theirs)[3] = which ? r->counterClockwiseRotation : r->clockwiseRotation;
        if (!sameMatrix(mine, theirs)) {
            textPrintf(why, "%s is {{%g, %g}, {%g, %g}} in its top left; the reference's is {{%g, %g}, {%g, %g}}",
                       which ? "counterClockwiseRotation" : "clockwiseRotation", mine[0][0], mine[0][1], mine[1][0],
                       mine[1][1], theirs[0][0], theirs[0][1], theirs[1][0], theirs[1][1]);
            return "setupRaycaster (stage 2)";
        }
    }
    if (!sameVector(s->playerDir, r->playerDir, 1e-4) || !sameVector(s->viewplaneDir, r->viewplaneDir, 1e-4) ||
        !sameVector(s->playerPos, r->playerPos, 1e-4)) {
        textPrintf(why, "after the key script playerDir is (%g, %g) and viewplaneDir (%g, %g); the reference's are "
                        "(%g, %g) and (%g, %g)",
                   s->playerDir.x, s->playerDir.y, s->viewplaneDir.x, s->viewplaneDir.y, r->playerDir.x,
                   r->playerDir.y, r->viewplaneDir.x, r->viewplaneDir.y);
        return "rotatePlayer (stage 3), or matrixVectorMultiply (stage 1), which it uses";
    }
    if (!student->haveDirections)
        return "initializeRayDirections (stage 4): the run stopped in it";
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        if (!sameVector(student->directions[n], reference->directions[n], DIRECTION_TOLERANCE)) {
            textPrintf(why, "ray %d points along (%g, %g); the reference's along (%g, %g)", n,
                       student->directions[n].x, student->directions[n].y, reference->directions[n].x,
                       reference->directions[n].y);
            return "initializeRayDirections (stage 4), or the linalg functions it uses";
        }
    if (!student->haveSteps)
        return "the step vector functions (stage 5): the run stopped in them";
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        for (int k = 0; k < STEP_KINDS; k++)
            if (!sameStep(student->steps[n][k], reference->steps[n][k])) {
                textPrintf(why, "for ray %d, %s gives (%g, %g); the reference's gives (%g, %g)", n, STEP_NAMES[k],
                           student->steps[n][k].x, student->steps[n][k].y, reference->steps[n][k].x,
                           reference->steps[n][k].y);
                return "the step vectors (stage 5)";
            }
    if (!student->haveHits)
        return "raycast (stage 6): the run stopped in it";
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        if (!hitsAgree(student->hits[n], reference->hits[n]) ||
            student->hits[n].intersectionType != reference->hits[n].intersectionType) {
            textPrintf(why, "ray %d hits at (%g, %g), %s; the reference's at (%g, %g), %s", n, student->hits[n].vec.x,
                       student->hits[n].vec.y, student->hits[n].intersectionType == VERTICAL ? "VERTICAL" : "HORIZONTAL",
                       reference->hits[n].vec.x, reference->hits[n].vec.y,
                       reference->hits[n].intersectionType == VERTICAL ? "VERTICAL" : "HORIZONTAL");
            return "raycast (stage 6)";
        }
    if (!withScene)
        return NULL;
    if (!student->haveScene)
        return "the renderer (Part 2, renderer.c): the run stopped while drawing the scene";
    if (memcmp(student->scene, reference->scene, sizeof student->scene) != 0)
        return sceneCulprit(student->scene, reference->scene, why);
    return NULL;
}

static uint32_t dimmed(uint32_t abgr)
{
    unsigned r = abgr & 0xFF, g = (abgr >> 8) & 0xFF, b = (abgr >> 16) & 0xFF;
    unsigned grey = (r * 3 + g * 6 + b) / 10 / 3;
    return 0xFF000000u | grey << 16 | grey << 8 | grey;
}

/* The reference's picture, dimmed, with every pixel the student's differs at in magenta. */
static long makeDiff(const uint32_t *student, int haveStudent, const uint32_t *reference, uint32_t *diff)
{
    long differing = 0;
    for (int i = 0; i < RENDER_PIXELS; i++) {
        int same = haveStudent && student[i] == reference[i];
        diff[i] = same ? dimmed(reference[i]) : 0xFFFF00FFu;
        differing += !same;
    }
    return differing;
}

/* A band over the scene diff: green where the column's ray agrees with the reference's, red where not. */
static void markColumns(uint32_t *diff, const unsigned char *agrees)
{
    for (int y = 0; y < STRIP_HEIGHT; y++)
        for (int x = 0; x < WINDOW_WIDTH; x++)
            diff[y * WINDOW_WIDTH + x] = agrees[x] ? 0xFF30A030u : 0xFF2020E0u;
}

static int writePicture(const char *dir, const char *name, const uint32_t *pixels, char *error, size_t errorSize)
{
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, dir, name);
    if (pngWrite(path, pixels, WINDOW_WIDTH, WINDOW_HEIGHT) != 0) {
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static const char *typeName(RayType type)
{
    return type == VERTICAL ? "VERTICAL" : type == HORIZONTAL ? "HORIZONTAL" : "unset";
}

static int writeRayTable(const RenderRun *student, const RenderRun *reference, const unsigned char *agrees,
                         const char *dir, char *error, size_t errorSize)
{
    Text csv = {0};
    textAppend(&csv, "column,reference_x,reference_y,reference_type,student_x,student_y,student_type,"
                     "distance_error,agrees\n");
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        Ray r = reference->hits[n], s = student->hits[n];
        textPrintf(&csv, "%d,%.4f,%.4f,%s,", n, r.vec.x, r.vec.y, typeName(r.intersectionType));
        if (student->haveHits)
            textPrintf(&csv, "%.4f,%.4f,%s,%.4f,%s\n", s.vec.x, s.vec.y, typeName(s.intersectionType), hitError(s, r),
                       agrees[n] ? "yes" : "no");
        else
            textAppend(&csv, ",,,,no\n");
    }
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/rays.csv", dir);
    int status = writeFileAtomically(path, csv.data, csv.length);
    if (status)
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    textFree(&csv);
    return status;
}

int writeComparison(const RenderRun *student, const RenderRun *reference, const char *outDir, int withScene,
                    Comparison *comparison, Text *summary, char *error, size_t errorSize)
{
    static uint32_t diff[RENDER_PIXELS], blank[RENDER_PIXELS];
    memset(comparison, 0, sizeof *comparison);
    comparison->firstDiffering = comparison->worstColumn = -1;
    if (makeDirectories(outDir) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", outDir, strerror(errno));
        return -1;
    }
    unsigned char agrees[VIEWPLANE_LENGTH];
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        agrees[n] = student->haveHits && hitsAgree(student->hits[n], reference->hits[n]);
        comparison->agreeing += agrees[n];
        if (!agrees[n] && comparison->firstDiffering < 0)
            comparison->firstDiffering = n;
        double error = student->haveHits ? hitError(student->hits[n], reference->hits[n]) : INFINITY;
        if (student->haveHits && !(error <= comparison->worstError)) {
            comparison->worstError = error;
            comparison->worstColumn = n;
        }
        comparison->typesDiffering += student->haveHits && agrees[n] &&
                                      student->hits[n].intersectionType != reference->hits[n].intersectionType;
    }
    for (int i = 0; i < RENDER_PIXELS; i++)
        blank[i] = 0xFF000000u;
    int status = writePicture(outDir, "reference-scene.png", reference->scene, error, errorSize);
    if (!status)
        status = writePicture(outDir, "student-scene.png", student->haveScene ? student->scene : blank, error, errorSize);
    /* A scene left out of the comparison is shown as the reference's alone, no pixel marked. */
    comparison->scenePixelsDiffering = withScene ? makeDiff(student->scene, student->haveScene, reference->scene, diff)
                                                 : makeDiff(reference->scene, 1, reference->scene, diff);
    markColumns(diff, agrees);
    if (!status)
        status = writePicture(outDir, "diff-scene.png", diff, error, errorSize);
    if (!status)
        status = writePicture(outDir, "reference-map.png", reference->map, error, errorSize);
    if (!status)
        status = writePicture(outDir, "student-map.png", student->haveMap ? student->map : blank, error, errorSize);
    comparison->mapPixelsDiffering = makeDiff(student->map, student->haveMap, reference->map, diff);
    if (!status)
        status = writePicture(outDir, "diff-map.png", diff, error, errorSize);
    if (!status)
        status = writeRayTable(student, reference, agrees, outDir, error, errorSize);
    if (status)
        return -1;

    if (student->failure[0])
        textPrintf(summary, "  your code did not finish: %s\n", student->failure);
    else if (student->framesTotal == 0)
        textAppend(summary, "  your code drew both views at the start pose (no key script, so no frames to play)\n");
    else
        textPrintf(summary, "  your code played all %d frame%s of the key script and drew both views\n",
                   student->framesTotal, student->framesTotal == 1 ? "" : "s");
    textPrintf(summary, "  rays: %d of %d agree with the reference's", comparison->agreeing, VIEWPLANE_LENGTH);
    if (comparison->firstDiffering >= 0)
        textPrintf(summary, "; the first that differs is column %d", comparison->firstDiffering);
    if (comparison->worstColumn >= 0 && comparison->worstError > 0)
        textPrintf(summary, "; the largest error is %.4g units (column %d)", comparison->worstError,
                   comparison->worstColumn);
    textAppend(summary, "\n");
    if (comparison->typesDiffering)
        textPrintf(summary, "  %d rays hit the right point but report the other intersectionType\n",
                   comparison->typesDiffering);
    if (withScene)
        textPrintf(summary, "  pixels that differ: %ld of %d in the scene, %ld in the map\n",
                   comparison->scenePixelsDiffering, RENDER_PIXELS, comparison->mapPixelsDiffering);
    else
        textPrintf(summary, "  pixels that differ: %ld in the map; the scene was not compared (renderer.c still "
                            "holds the skeleton's stubs: Part 2 not started)\n", comparison->mapPixelsDiffering);
    Text why = {0};
    comparison->culprit = findCulprit(student, reference, withScene, &why);
    if (comparison->culprit)
        textPrintf(summary, "  likely cause: %s%s%s\n", comparison->culprit, why.data ? "\n    " : "",
                   why.data ? why.data : "");
    else if (why.data)
        textPrintf(summary, "  your ray caster agrees with the reference (%s)\n", why.data);
    else
        textPrintf(summary, "  your ray caster agrees with the reference everywhere%s\n",
                   withScene ? "" : " it was compared");
    textFree(&why);
    return 0;
}

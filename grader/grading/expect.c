/*
 * expect.c - observing results, judging them against intervals, and putting
 * both into words.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "grading/expect.h"
#include "grading/pixels.h"
#include "core/text_buffer.h"

typedef struct {
    const char *name;
    int size;
    int groupSize; /* values shown together when only one group is shown (the rays) */
} AspectInfo;

static const AspectInfo ASPECTS[ASPECT_COUNT] = {
    [ASPECT_VECTOR] = {"vector", 3, 0},
    [ASPECT_VECTOR_XY] = {"vector-xy", 2, 0},
    [ASPECT_VECTOR_Z] = {"vector-z", 1, 0},
    [ASPECT_SCALAR] = {"scalar", 1, 0},
    [ASPECT_VECTOR_ARGUMENT] = {"vector-argument", 3, 0},
    [ASPECT_VIEWPLANE_DISTANCE] = {"viewplane-distance", 1, 0},
    [ASPECT_CLOCKWISE] = {"clockwise", 9, 0},
    [ASPECT_COUNTER_CLOCKWISE] = {"counter-clockwise", 9, 0},
    [ASPECT_PLAYER_DIRECTIONS] = {"player-directions", 4, 0},
    [ASPECT_UNCHANGED_STATE] = {"unchanged-state", 11, 0},
    [ASPECT_RAYS] = {"rays", 2 * VIEWPLANE_LENGTH, 2},
    [ASPECT_RAYS_Z] = {"rays-z", VIEWPLANE_LENGTH, 1},
    [ASPECT_FAR_ALONG_RAY] = {"far-along-ray", 3, 0},
    [ASPECT_HIT] = {"hit", 2, 0},
    [ASPECT_HIT_TYPE] = {"hit-type", 1, 0},
    [ASPECT_WALL_COLUMN] = {"wall-column", COLUMN_VALUES, 1},
    [ASPECT_TEXTURED_COLUMN] = {"textured-column", COLUMN_VALUES, 1},
};

int aspectSize(Aspect aspect)
{
    return ASPECTS[aspect].size;
}

const char *aspectName(Aspect aspect)
{
    return ASPECTS[aspect].name;
}

int aspectFromName(const char *name)
{
    for (int i = 0; i < ASPECT_COUNT; i++)
        if (strcmp(ASPECTS[i].name, name) == 0)
            return i;
    return -1;
}

static void putMatrix(const Matrix3f m, double *values)
{
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            values[row * 3 + col] = m[row][col];
}

/* A huge vector along the ray is what MAKE_NONZERO makes of a ray parallel to the grid lines. */
static void observeFarAlongRay(Vector3f got, Vector3f ray, double *values)
{
    double length = hypot(got.x, got.y), rayLength = hypot(ray.x, ray.y);
    values[0] = isfinite(got.x) && isfinite(got.y);
    values[1] = length > 0 && rayLength > 0 ? ((double)got.x * ray.x + (double)got.y * ray.y) / (length * rayLength)
                                            : NAN;
    values[2] = length > 0 ? log10(length) : -300;
}

void observe(Aspect aspect, const ProbeCase *input, const Expectation *expect, const ProbeResult *result,
             const void *extra, double *values)
{
    const Ray *rays = extra;
    switch (aspect) {
    case ASPECT_VECTOR:
        values[0] = result->vec.x, values[1] = result->vec.y, values[2] = result->vec.z;
        break;
    case ASPECT_VECTOR_XY:
        values[0] = result->vec.x, values[1] = result->vec.y;
        break;
    case ASPECT_VECTOR_Z:
        values[0] = result->vec.z;
        break;
    case ASPECT_SCALAR:
        values[0] = result->scalar;
        break;
    case ASPECT_VECTOR_ARGUMENT:
        values[0] = result->v2.x, values[1] = result->v2.y, values[2] = result->v2.z;
        break;
    case ASPECT_VIEWPLANE_DISTANCE:
        values[0] = result->distFromViewplane;
        break;
    case ASPECT_CLOCKWISE:
        putMatrix(result->clockwiseRotation, values);
        break;
    case ASPECT_COUNTER_CLOCKWISE:
        putMatrix(result->counterClockwiseRotation, values);
        break;
    case ASPECT_PLAYER_DIRECTIONS:
        values[0] = result->playerDir.x, values[1] = result->playerDir.y;
        values[2] = result->viewplaneDir.x, values[3] = result->viewplaneDir.y;
        break;
    case ASPECT_UNCHANGED_STATE:
        values[0] = result->playerPos.x, values[1] = result->playerPos.y;
        putMatrix(result->m, values + 2);
        break;
    case ASPECT_RAYS:
        for (int n = 0; n < VIEWPLANE_LENGTH; n++)
            values[2 * n] = rays ? rays[n].vec.x : NAN, values[2 * n + 1] = rays ? rays[n].vec.y : NAN;
        break;
    case ASPECT_RAYS_Z:
        for (int n = 0; n < VIEWPLANE_LENGTH; n++)
            values[n] = rays ? rays[n].vec.z : NAN;
        break;
    case ASPECT_FAR_ALONG_RAY:
        observeFarAlongRay(result->vec, input->v1, values);
        break;
    case ASPECT_HIT:
        values[0] = result->ray.vec.x, values[1] = result->ray.vec.y;
        break;
    case ASPECT_HIT_TYPE:
        values[0] = (double)(int)result->ray.intersectionType;
        break;
    case ASPECT_WALL_COLUMN: case ASPECT_TEXTURED_COLUMN:
        observeColumn(expect->palette, extra, values);
        break;
    default:
        break;
    }
}

int valuesFit(const Interval *intervals, const double *values, int count)
{
    for (int i = 0; i < count; i++)
        if (!(values[i] >= intervals[i].low && values[i] <= intervals[i].high))
            return 0;
    return 1;
}

int answerAccepted(const Expectation *expect, Aspect aspect, const double *values)
{
    for (int i = 0; i < expect->accepted; i++)
        if (valuesFit(expect->answers[i], values, aspectSize(aspect)))
            return 1;
    return 0;
}

Interval *newIntervals(Arena *arena, int count)
{
    return arenaAlloc(arena, sizeof(Interval) * (size_t)count);
}

Interval around(double value, double tolerance)
{
    Interval interval = {value - tolerance, value + tolerance};
    return interval;
}

Interval exactly(double value)
{
    return around(value, 0);
}

Interval atLeast(double value)
{
    Interval interval = {value, INFINITY};
    return interval;
}

void addAccepted(Expectation *expect, Interval *answer)
{
    if (expect->accepted < MAX_ACCEPTED)
        expect->answers[expect->accepted++] = answer;
}

void addMistake(Expectation *expect, Interval *values, const char *hint)
{
    if (expect->mistakeCount < MAX_MISTAKES) {
        expect->mistakes[expect->mistakeCount].values = values;
        expect->mistakes[expect->mistakeCount].hint = hint;
        expect->mistakeCount++;
    }
}

void midpoints(const Interval *intervals, int count, double *values)
{
    for (int i = 0; i < count; i++) {
        double low = intervals[i].low, high = intervals[i].high;
        values[i] = isinf(high) ? low : isinf(low) ? high : (low + high) / 2;
    }
}

static int allNaN(const double *values, int count)
{
    for (int i = 0; i < count; i++)
        if (!isnan(values[i]))
            return 0;
    return count > 0;
}

const char *unsetGlobalHint(Aspect aspect, const double *values, int focus)
{
    switch (aspect) {
    case ASPECT_RAYS:
        return allNaN(values + 2 * focus, 2) ? "this ray was not set: rays[] holds NaN before the call, and "
                                               "initializeRayDirections must set rays[n].vec for every n from 0 "
                                               "to VIEWPLANE_LENGTH - 1 (or it computed NaN)" : NULL;
    case ASPECT_RAYS_Z:
        return allNaN(values + focus, 1) ? "this ray was not set: rays[] holds NaN before the call, and "
                                           "initializeRayDirections must set rays[n].vec for every n" : NULL;
    default:
        return NULL;
    }
}

int firstMisfit(Aspect aspect, const Interval *intervals, const double *values)
{
    if (aspect == ASPECT_WALL_COLUMN || aspect == ASPECT_TEXTURED_COLUMN)
        return tellingColumnMisfit(intervals, values);
    int group = ASPECTS[aspect].groupSize;
    for (int i = 0; i < aspectSize(aspect); i++)
        if (!(values[i] >= intervals[i].low && values[i] <= intervals[i].high))
            return group ? i / group : 0;
    return 0;
}

/* Writes a number briefly, as a student would write it: 0.5, 554.256, -1e+09, NaN. */
static void putNumber(Text *text, double value)
{
    if (isnan(value))
        textAppend(text, "NaN");
    else if (isinf(value))
        textAppend(text, value > 0 ? "inf" : "-inf");
    else if (value == 0)
        textAppend(text, "0");
    else
        textPrintf(text, "%.6g", value);
}

static void putList(Text *text, const double *values, int count, const char *open, const char *close)
{
    textAppend(text, open);
    for (int i = 0; i < count; i++) {
        if (i)
            textAppend(text, ", ");
        putNumber(text, values[i]);
    }
    textAppend(text, close);
}

static void putMatrixText(Text *text, const double *values)
{
    textAppend(text, "{");
    for (int row = 0; row < 3; row++) {
        if (row)
            textAppend(text, ", ");
        putList(text, values + 3 * row, 3, "{", "}");
    }
    textAppend(text, "}");
}

static void putHitType(Text *text, double value)
{
    if (value == VERTICAL)
        textAppend(text, "VERTICAL");
    else if (value == HORIZONTAL)
        textAppend(text, "HORIZONTAL");
    else
        textPrintf(text, "%.0f (neither HORIZONTAL nor VERTICAL)", value);
}

static void putFarAlongRay(Text *text, const double *values)
{
    if (values[0] != 1) {
        textAppend(text, "a vector holding NaN or infinity");
        return;
    }
    double degrees = acos(fmax(-1.0, fmin(1.0, values[1]))) * 180 / M_PI;
    textAppend(text, "a vector ");
    putNumber(text, pow(10, values[2]));
    textAppend(text, " long, at ");
    putNumber(text, isnan(values[1]) ? NAN : degrees);
    textAppend(text, " degrees to the ray");
}

void describeValues(Aspect aspect, const double *values, int focus, char *out, size_t size)
{
    Text text = {0};
    switch (aspect) {
    case ASPECT_VECTOR: case ASPECT_VECTOR_ARGUMENT:
        putList(&text, values, 3, "(", ")");
        break;
    case ASPECT_VECTOR_XY: case ASPECT_HIT:
        putList(&text, values, 2, "(", ")");
        break;
    case ASPECT_VECTOR_Z:
        textAppend(&text, "z = ");
        putNumber(&text, values[0]);
        break;
    case ASPECT_SCALAR: case ASPECT_VIEWPLANE_DISTANCE:
        putNumber(&text, values[0]);
        break;
    case ASPECT_CLOCKWISE: case ASPECT_COUNTER_CLOCKWISE:
        putMatrixText(&text, values);
        break;
    case ASPECT_PLAYER_DIRECTIONS:
        putList(&text, values, 2, "playerDir = (", ")");
        putList(&text, values + 2, 2, ", viewplaneDir = (", ")");
        break;
    case ASPECT_UNCHANGED_STATE:
        putList(&text, values, 2, "playerPos = (", "), matrix = ");
        putMatrixText(&text, values + 2);
        break;
    case ASPECT_RAYS:
        textPrintf(&text, "rays[%d].vec = ", focus);
        putList(&text, values + 2 * focus, 2, "(", ")");
        break;
    case ASPECT_RAYS_Z:
        textPrintf(&text, "rays[%d].vec.z = ", focus);
        putNumber(&text, values[focus]);
        break;
    case ASPECT_FAR_ALONG_RAY:
        putFarAlongRay(&text, values);
        break;
    case ASPECT_HIT_TYPE:
        putHitType(&text, values[0]);
        break;
    case ASPECT_WALL_COLUMN: case ASPECT_TEXTURED_COLUMN:
        describeColumnValues(aspect == ASPECT_TEXTURED_COLUMN, values, focus, &text);
        break;
    default:
        break;
    }
    formatText(out, size, "%s", text.data ? text.data : "");
    textFree(&text);
}

static int isFree(Interval interval)
{
    return isinf(interval.low) && interval.low < 0 && isinf(interval.high) && interval.high > 0;
}

void describeExpected(Aspect aspect, const Interval *intervals, int focus, char *out, size_t size)
{
    if (aspect == ASPECT_WALL_COLUMN || aspect == ASPECT_TEXTURED_COLUMN) {
        /* A range of palette indexes is a set of colours, which a midpoint would not describe. */
        Text text = {0};
        describeColumnExpected(aspect == ASPECT_TEXTURED_COLUMN, intervals, focus, &text);
        formatText(out, size, "%s", text.data ? text.data : "");
        textFree(&text);
        return;
    }
    int count = aspectSize(aspect);
    double values[2 * VIEWPLANE_LENGTH];
    midpoints(intervals, count, values);
    if (aspect == ASPECT_PLAYER_DIRECTIONS && (isFree(intervals[0]) || isFree(intervals[2]))) {
        int player = !isFree(intervals[0]);
        formatText(out, size, "%s = (%.6g, %.6g)", player ? "playerDir" : "viewplaneDir", values[player ? 0 : 2],
                   values[player ? 1 : 3]);
        return;
    }
    describeValues(aspect, values, focus, out, size);
}

/*
 * oracle.c - the formulas of oracle.h.
 */
#include <math.h>
#include <stddef.h>
#include "linalg.h"
#include "oracle/oracle.h"
#include "world.h"

Vec2 vec2(double x, double y)
{
    Vec2 v = {x, y};
    return v;
}

Vec2 vec2FromFloat(Vector3f v)
{
    return vec2(v.x, v.y);
}

Vec2 vec2Add(Vec2 a, Vec2 b)
{
    return vec2(a.x + b.x, a.y + b.y);
}

Vec2 vec2Subtract(Vec2 a, Vec2 b)
{
    return vec2(a.x - b.x, a.y - b.y);
}

Vec2 vec2Scale(Vec2 v, double s)
{
    return vec2(v.x * s, v.y * s);
}

double vec2Dot(Vec2 a, Vec2 b)
{
    return a.x * b.x + a.y * b.y;
}

double vec2Length(Vec2 v)
{
    return hypot(v.x, v.y);
}

double makeNonzero(double value)
{
    return fabs(value) < EPS ? EPS : value;
}

Vec2 oracleNormalize(Vec2 v)
{
    return vec2Scale(v, 1.0 / makeNonzero(vec2Length(v)));
}

Vec2 oracleProjection(Vec2 v1, Vec2 v2)
{
    return vec2Scale(v2, vec2Dot(v1, v2) / makeNonzero(vec2Dot(v2, v2)));
}

Vec2 oracleReciprocalProjection(Vec2 v1, Vec2 v2)
{
    return vec2Scale(v2, vec2Dot(v1, v1) / makeNonzero(vec2Dot(v1, v2)));
}

void oracleMatrixVector(const double m[3][3], const double v[3], double out[3])
{
    for (int row = 0; row < 3; row++)
        out[row] = m[row][0] * v[0] + m[row][1] * v[1] + m[row][2] * v[2];
}

double oracleViewplaneDistance(void)
{
    return (VIEWPLANE_LENGTH / 2.0) / tan(M_PI / 3.0 / 2.0);
}

void oracleRotation(double angle, int clockwise, double m[3][3])
{
    double c = cos(angle), s = sin(angle) * (clockwise ? 1 : -1);
    m[0][0] = c, m[0][1] = s, m[0][2] = 0;
    m[1][0] = -s, m[1][1] = c, m[1][2] = 0;
    m[2][0] = 0, m[2][1] = 0, m[2][2] = 1;
}

Vec2 oracleRayDirection(Vec2 playerDir, Vec2 viewplaneDir, double distance, int n)
{
    Vec2 vdd = vec2Scale(playerDir, distance);
    Vec2 vn = vec2Scale(viewplaneDir, VIEWPLANE_LENGTH / 2 - n);
    return oracleNormalize(vec2Subtract(vdd, vn));
}

double oracleAcrossToFirstLine(double coordinate, double direction)
{
    double before = floor(coordinate / WALL_SIZE) * WALL_SIZE;
    return direction < 0 ? before - coordinate : before + WALL_SIZE - coordinate;
}

Vec2 oracleInitialVerticalStep(Vec2 ray, Vec2 start)
{
    return oracleReciprocalProjection(vec2(oracleAcrossToFirstLine(start.x, ray.x), 0), ray);
}

Vec2 oracleInitialHorizontalStep(Vec2 ray, Vec2 start)
{
    return oracleReciprocalProjection(vec2(0, oracleAcrossToFirstLine(start.y, ray.y)), ray);
}

Vec2 oracleVerticalStep(Vec2 ray)
{
    return oracleReciprocalProjection(vec2(ray.x < 0 ? -WALL_SIZE : WALL_SIZE, 0), ray);
}

Vec2 oracleHorizontalStep(Vec2 ray)
{
    return oracleReciprocalProjection(vec2(0, ray.y < 0 ? -WALL_SIZE : WALL_SIZE), ray);
}

/* Takes a coordinate; returns its cell index, clamped so that a far-off point is just off the map. */
static int cellIndex(double coordinate)
{
    double cell = floor(coordinate / WALL_SIZE);
    if (!(cell >= -2))
        return -2;
    return cell > 1000 ? 1000 : (int)cell;
}

static int cellStops(const Grid grid, int row, int col, WalkRules rules)
{
    if (row < 0 || row >= WORLD_GRID_ROWS || col < 0 || col >= WORLD_GRID_COLUMNS)
        return 1;
    /* The grid is square by default; a transposed read of a cell off the transposed map stops too. */
    if (rules.transposedGrid) {
        if (col >= WORLD_GRID_ROWS || row >= WORLD_GRID_COLUMNS)
            return 1;
        int swapped = row;
        row = col;
        col = swapped;
    }
    return grid[row][col] >= 1 || (rules.startCellIsWall && grid[row][col] == PLAYER_START_CELL);
}

/*
 * Walks the lines of one kind. Along the axis the lines cross (x for vertical
 * lines) the ray moves by `along` a unit of distance; across it by `across`.
 * A ray that never crosses such a line finds nothing.
 */
Hit oracleWalk(const Grid grid, Vec2 start, Vec2 ray, RayType kind, WalkRules rules)
{
    Hit hit = {0, INFINITY, kind, -1, -1, 0};
    int vertical = kind == VERTICAL;
    double position = vertical ? start.x : start.y, along = vertical ? ray.x : ray.y;
    double other = vertical ? start.y : start.x, across = vertical ? ray.y : ray.x;
    if (along == 0)
        return hit;
    double first = oracleAcrossToFirstLine(position, along);
    int limit = vertical ? WORLD_GRID_COLUMNS : WORLD_GRID_ROWS;
    int extra = rules.extraCrossings;
    for (int k = 0; k <= limit + 2; k++) {
        double offset = first + (along < 0 ? -k : k) * (double)WALL_SIZE;
        double t = offset / along;
        double line = round((position + offset) / WALL_SIZE);
        int beyond = (int)line - (along < 0 ? 1 : 0);
        int alongCell = cellIndex(other + t * across);
        int row = vertical ? alongCell : beyond, col = vertical ? beyond : alongCell;
        if (cellStops(grid, row, col, rules) && extra-- <= 0) {
            hit.found = 1;
            hit.distance = t;
            hit.row = row;
            hit.col = col;
            hit.line = (int)line;
            return hit;
        }
    }
    return hit;
}

Hit oracleCast(const Grid grid, Vec2 start, Vec2 ray, WalkRules rules)
{
    Hit vertical = oracleWalk(grid, start, ray, VERTICAL, rules);
    Hit horizontal = oracleWalk(grid, start, ray, HORIZONTAL, rules);
    if (!horizontal.found || (vertical.found && vertical.distance <= horizontal.distance))
        return vertical;
    return horizontal;
}

Vec2 hitVector(Vec2 start, Vec2 ray, Hit hit)
{
    if (!hit.found)
        return vec2(NAN, NAN);
    /* Measure to the line itself, so that every candidate is exact on this ray. */
    if (hit.type == VERTICAL && ray.x != 0)
        return vec2Scale(ray, (hit.line * (double)WALL_SIZE - start.x) / ray.x);
    if (hit.type == HORIZONTAL && ray.y != 0)
        return vec2Scale(ray, (hit.line * (double)WALL_SIZE - start.y) / ray.y);
    return vec2Scale(ray, hit.distance);
}

static int sameHit(Hit a, Hit b)
{
    return a.type == b.type && a.line == b.line && a.row == b.row && a.col == b.col;
}

typedef struct {
    Hit *hits;
    int count, capacity;
} HitSet;

static void addHit(HitSet *set, Hit hit)
{
    for (int i = 0; i < set->count; i++)
        if (sameHit(set->hits[i], hit))
            return;
    if (set->count < set->capacity)
        set->hits[set->count++] = hit;
}

/*
 * How close to a grid line a crossing must pass for float code to see it on
 * either side: float positions in the hundreds, after a dozen steps, are off
 * by far less than this.
 */
#define NEAR_LINE 0.01

/*
 * The contract's walk, taking both ways at every crossing that passes within
 * NEAR_LINE of a corner: float code may put such a crossing in either of the
 * two cells that meet there, and the vertical and horizontal walks may even
 * choose differently, so that a ray slips through a corner between two walls.
 */
static void walkEveryWay(const Grid grid, Vec2 start, Vec2 ray, RayType kind, int crossing, HitSet *found)
{
    int vertical = kind == VERTICAL;
    double position = vertical ? start.x : start.y, along = vertical ? ray.x : ray.y;
    double other = vertical ? start.y : start.x, across = vertical ? ray.y : ray.x;
    int limit = vertical ? WORLD_GRID_COLUMNS : WORLD_GRID_ROWS;
    if (along == 0 || crossing > limit + 2)
        return;
    double offset = oracleAcrossToFirstLine(position, along) + (along < 0 ? -crossing : crossing) * (double)WALL_SIZE;
    double t = offset / along;
    double line = round((position + offset) / WALL_SIZE);
    int beyond = (int)line - (along < 0 ? 1 : 0);
    double point = other + t * across;
    double nearestLine = round(point / WALL_SIZE);
    int cells[2] = {cellIndex(point), 0}, choices = 1;
    if (fabs(point - nearestLine * WALL_SIZE) < NEAR_LINE && fabs(nearestLine) < 1000) {
        cells[0] = (int)nearestLine - 1;
        cells[1] = (int)nearestLine;
        choices = 2;
    }
    WalkRules exact = {0, 0, 0};
    for (int i = 0; i < choices; i++) {
        int row = vertical ? cells[i] : beyond, col = vertical ? beyond : cells[i];
        if (cellStops(grid, row, col, exact)) {
            Hit hit = {1, t, kind, row, col, (int)line};
            addHit(found, hit);
        } else {
            walkEveryWay(grid, start, ray, kind, crossing + 1, found);
        }
    }
}

int oracleCastCandidates(const Grid grid, Vec2 start, Vec2 ray, Hit *hits, int capacity)
{
    Hit verticals[32], horizontals[32];
    HitSet vertical = {verticals, 0, 32}, horizontal = {horizontals, 0, 32}, answers = {hits, 0, capacity};
    walkEveryWay(grid, start, ray, VERTICAL, 0, &vertical);
    walkEveryWay(grid, start, ray, HORIZONTAL, 0, &horizontal);
    Hit none = {0, INFINITY, VERTICAL, -1, -1, 0};
    if (!vertical.count)
        verticals[vertical.count++] = none;
    if (!horizontal.count)
        horizontals[horizontal.count++] = none;
    /* Each walk's every outcome against the other's: the nearer wins; near-ties go either way. */
    for (int v = 0; v < vertical.count; v++) {
        for (int h = 0; h < horizontal.count; h++) {
            Hit a = verticals[v], b = horizontals[h];
            double tie = 1e-3 * (1 + fmin(a.distance, b.distance));
            if (a.found && (!b.found || a.distance < b.distance + tie))
                addHit(&answers, a);
            if (b.found && (!a.found || b.distance < a.distance + tie))
                addHit(&answers, b);
        }
    }
    return answers.count;
}

double oracleWallHeight(double rayLength, double distFromViewplane)
{
    return WALL_SIZE * distFromViewplane / makeNonzero(rayLength);
}

double oracleUndistortedLength(Vec2 hit, Vec2 playerDir)
{
    return fabs(vec2Dot(hit, playerDir));
}

uint32_t oracleShade(uint32_t abgr, double illumination)
{
    double k = illumination > 0 ? (illumination < 1 ? illumination : 1) : 0;
    uint32_t red = (uint32_t)floor((abgr & 0xFF) * k), green = (uint32_t)floor(((abgr >> 8) & 0xFF) * k);
    uint32_t blue = (uint32_t)floor(((abgr >> 16) & 0xFF) * k);
    return 0xFF000000u | blue << 16 | green << 8 | red;
}

double oracleTextureRow(double y, double top, double length)
{
    return (y - top) * TEXTURE_SIZE / length;
}

double oracleFaceOffset(Vec2 hitPoint, RayType type)
{
    double along = type == VERTICAL ? hitPoint.y : hitPoint.x;
    return along - floor(along / WALL_SIZE) * WALL_SIZE;
}

int oracleColumnFlipped(Vec2 ray, RayType type)
{
    return type == VERTICAL ? ray.x < 0 : ray.y > 0;
}

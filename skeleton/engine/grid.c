/*
 * grid.c - the world grid: the default map and the questions rays ask of it.
 *
 * Everything here is robust to whatever a ray holds: huge, infinite or NaN
 * coordinates map to a cell just outside the grid, never to an out-of-range
 * index and never through a float-to-int conversion that overflows.
 */
#include <math.h>
#include <string.h>
#include "373assignment.h"
#include "map.h"
#include "raycaster.h"

#if WORLD_GRID_ROWS == 10 && WORLD_GRID_COLUMNS == 10
/* Uses all four wall colours; P is cell (2, 2), the centre of which is PLAYER_START. */
#define DEFAULT_GRID_ROWS {                  \
    {1, 1, 1, 1, 1, 1, 1, 1, 1, 1},     \
    {1, 0, 0, 0, 0, 0, 0, 0, 0, 2},     \
    {1, 0, -1, 0, 0, 0, 0, 0, 0, 2},    \
    {1, 0, 0, 0, 0, 0, 0, 0, 0, 2},     \
    {1, 0, 0, 3, 0, 0, 4, 4, 0, 2},     \
    {1, 0, 0, 3, 0, 0, 0, 0, 0, 2},     \
    {1, 0, 0, 0, 0, 0, 3, 0, 0, 2},     \
    {1, 0, 4, 4, 0, 0, 0, 0, 0, 2},     \
    {1, 0, 0, 0, 0, 0, 0, 0, 0, 2},     \
    {3, 3, 3, 3, 3, 3, 3, 3, 3, 3},     \
}
static const short DEFAULT_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS] = DEFAULT_GRID_ROWS;
short WORLD_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS] = DEFAULT_GRID_ROWS;
#define HAVE_DEFAULT_GRID 1
#else
/* Other sizes start empty; the viewer calls resetWorldMap() before it draws. */
short WORLD_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];
#endif

/*
 * Builds the default map: the one above, or for another grid size an open
 * room with walls of all four colours round the border and P near the corner.
 */
void resetWorldMap(void)
{
#ifdef HAVE_DEFAULT_GRID
    memcpy(WORLD_GRID, DEFAULT_GRID, sizeof WORLD_GRID);
#else
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int border = row == 0 || col == 0 || row == WORLD_GRID_ROWS - 1 ||
                         col == WORLD_GRID_COLUMNS - 1;
            WORLD_GRID[row][col] = border ? (short)(1 + (row + col) % 4) : EMPTY_CELL;
        }
    }
    WORLD_GRID[WORLD_GRID_ROWS > 3 ? 2 : 1][WORLD_GRID_COLUMNS > 3 ? 2 : 1] = PLAYER_START_CELL;
#endif
}

int findPlayerStartCell(int *row, int *col)
{
    for (int r = 0; r < WORLD_GRID_ROWS; r++) {
        for (int c = 0; c < WORLD_GRID_COLUMNS; c++) {
            if (WORLD_GRID[r][c] == PLAYER_START_CELL) {
                *row = r;
                *col = c;
                return 0;
            }
        }
    }
    return -1;
}

/* Takes a cell index computed in double; returns it clamped to -1..limit (NaN gives -1). */
static int clampCellIndex(double index, int limit)
{
    if (!(index >= -1.0)) /* also catches NaN */
        return -1;
    if (index > limit)
        return limit;
    return (int)index;
}

/*
 * Takes a coordinate along the axis a grid line crosses and the ray's direction
 * along that axis; returns the cell index just beyond the line. The crossing lies
 * on a line up to float rounding, so the line is the nearest multiple of WALL_SIZE.
 */
static int cellBeyondLine(double coordinate, float direction, int limit)
{
    double line = floor(coordinate / WALL_SIZE + 0.5);
    if (!(line >= -2.0))
        return -1;
    if (line > limit + 2.0)
        return limit;
    return clampCellIndex(direction < 0 ? line - 1 : line, limit);
}

/* Takes a coordinate along a grid line; returns the index of the cell it lies in. */
static int cellAlongLine(double coordinate, int limit)
{
    return clampCellIndex(floor(coordinate / WALL_SIZE), limit);
}

void getTileCoordinateForVerticalRay(Vector3f rayStart, Vector3f rayToCrossing, Vector3f rayDir,
                                     int *row, int *col)
{
    double x = (double)rayStart.x + rayToCrossing.x;
    double y = (double)rayStart.y + rayToCrossing.y;
    *col = cellBeyondLine(x, rayDir.x, WORLD_GRID_COLUMNS);
    *row = cellAlongLine(y, WORLD_GRID_ROWS);
}

void getTileCoordinateForHorizontalRay(Vector3f rayStart, Vector3f rayToCrossing, Vector3f rayDir,
                                       int *row, int *col)
{
    double x = (double)rayStart.x + rayToCrossing.x;
    double y = (double)rayStart.y + rayToCrossing.y;
    *row = cellBeyondLine(y, rayDir.y, WORLD_GRID_ROWS);
    *col = cellAlongLine(x, WORLD_GRID_COLUMNS);
}

int tileBlocksRay(int row, int col)
{
    if (row < 0 || row >= WORLD_GRID_ROWS || col < 0 || col >= WORLD_GRID_COLUMNS)
        return TRUE;
    return WORLD_GRID[row][col] >= 1;
}

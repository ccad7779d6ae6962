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
#include "provided.h"
#include "raycaster.h"
#include "world.h"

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

/*
 * Takes a coordinate already nudged past its grid line, and the map's size
 * along that axis; returns the cell index. Inside the world this is the 2015
 * kit's (int)coordinate / WALL_SIZE; outside it, and for NaN or infinities,
 * it is an index just off the map (-1 or count), never an overflowing cast.
 */
static float tileIndex(double coordinate, int count)
{
    if (!(coordinate >= 0)) /* also catches NaN */
        return -1;
    if (coordinate >= (double)count * WALL_SIZE)
        return (float)count;
    return (float)((int)coordinate / WALL_SIZE);
}

/*
 * Takes a coordinate of a crossing and the ray's direction along its axis;
 * returns the coordinate pushed the ray's way: RAY_EPS (in float, as the 2015
 * kit added it) across the grid line the crossing lies on, so that float
 * rounding cannot leave it on the near side, or EPS (in double) along it.
 */
static double nudged(float coordinate, float direction, int acrossTheLine)
{
    if (acrossTheLine)
        return (float)(coordinate + (direction < 0 ? -RAY_EPS : RAY_EPS));
    return coordinate + (direction < 0 ? -EPS : EPS);
}

/* The 2015 kit's lookups, from the crossing rayStart + ray. */
KIT_PROVIDED Vector3f getTileCoordinateForVerticalRay(Vector3f ray, Vector3f rayStart)
{
    Vector3f crossing = {rayStart.x + ray.x, rayStart.y + ray.y, 1};
    Vector3f tile = {tileIndex(nudged(crossing.x, ray.x, TRUE), WORLD_GRID_COLUMNS),
                     tileIndex(nudged(crossing.y, ray.y, FALSE), WORLD_GRID_ROWS), 1};
    return tile;
}

KIT_PROVIDED Vector3f getTileCoordinateForHorizontalRay(Vector3f ray, Vector3f rayStart)
{
    Vector3f crossing = {rayStart.x + ray.x, rayStart.y + ray.y, 1};
    Vector3f tile = {tileIndex(nudged(crossing.x, ray.x, FALSE), WORLD_GRID_COLUMNS),
                     tileIndex(nudged(crossing.y, ray.y, TRUE), WORLD_GRID_ROWS), 1};
    return tile;
}

int cellBlocksMovement(int row, int col)
{
    if (row < 0 || row >= WORLD_GRID_ROWS || col < 0 || col >= WORLD_GRID_COLUMNS)
        return TRUE;
    return WORLD_GRID[row][col] >= 1;
}

int wallValueForTile(Vector3f tile)
{
    /* Compared as floats first: a NaN or huge tile never reaches the cast. */
    if (!(tile.x >= 0 && tile.x < WORLD_GRID_COLUMNS && tile.y >= 0 && tile.y < WORLD_GRID_ROWS))
        return WALL_KINDS;
    int wall = WORLD_GRID[(int)tile.y][(int)tile.x];
    return wall >= 1 && wall <= WALL_KINDS ? wall : WALL_KINDS;
}

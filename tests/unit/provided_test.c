/*
 * provided_test.c - the provided code behind the 2015 signatures
 * (skeleton/engine/grid.c and player_given.c): the 2015 results for every
 * input inside the world, and defined, off-map results for the rest.
 *
 * Each check prints "ok ..." or "FAIL ..."; the exit status is the number of
 * failures. Built with the sanitizers by tests/suites/kit-gfx.sh.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "player.h"
#include "raycaster.h"
#include "world.h"

/* The tests turn nothing; the engine's updatePlayer needs a rotatePlayer to link. */
void rotatePlayer(Matrix3f *rotMatrix)
{
    (void)rotMatrix;
}

static int failures;

static void check(int passed, const char *what)
{
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    failures += !passed;
}

static float randomIn(float low, float high)
{
    return low + (high - low) * (float)rand() / (float)RAND_MAX;
}

/* The 2015 kit's formula for the vertical lookup (contracts, section 3), for a crossing inside the world. */
static Vector3f kit2015VerticalTile(Vector3f ray, Vector3f rayStart)
{
    Vector3f pos = homogeneousVectorAdd(rayStart, ray), tile = {0, 0, 1};
    tile.x = (float)((int)(pos.x + (ray.x < 0 ? -RAY_EPS : RAY_EPS)) / WALL_SIZE);
    tile.y = (float)((int)(pos.y + (ray.y < 0 ? -EPS : EPS)) / WALL_SIZE);
    return tile;
}

static Vector3f kit2015HorizontalTile(Vector3f ray, Vector3f rayStart)
{
    Vector3f pos = homogeneousVectorAdd(rayStart, ray), tile = {0, 0, 1};
    tile.x = (float)((int)(pos.x + (ray.x < 0 ? -EPS : EPS)) / WALL_SIZE);
    tile.y = (float)((int)(pos.y + (ray.y < 0 ? -RAY_EPS : RAY_EPS)) / WALL_SIZE);
    return tile;
}

static int offMap(Vector3f tile)
{
    return !(tile.x >= 0 && tile.x < WORLD_GRID_COLUMNS && tile.y >= 0 && tile.y < WORLD_GRID_ROWS);
}

int main(void)
{
    resetWorldMap();
    srand(373);
    int agree = 1;
    for (int i = 0; i < 100000 && agree; i++) {
        /* A crossing on a vertical (then horizontal) grid line, well inside the world. */
        Vector3f start = {randomIn(70, 570), randomIn(70, 570), 1};
        Vector3f ray = {randomIn(-200, 200), randomIn(-200, 200), 1};
        float line = 64.0f * (float)(1 + rand() % 8);
        Vector3f vertical = {line - start.x, ray.y, 1}, horizontal = {ray.x, line - start.y, 1};
        if (start.y + vertical.y < 30 || start.y + vertical.y > 610 || start.x + horizontal.x < 30 ||
            start.x + horizontal.x > 610)
            continue;
        Vector3f got = getTileCoordinateForVerticalRay(vertical, start);
        Vector3f want = kit2015VerticalTile(vertical, start);
        Vector3f gotH = getTileCoordinateForHorizontalRay(horizontal, start);
        Vector3f wantH = kit2015HorizontalTile(horizontal, start);
        agree = got.x == want.x && got.y == want.y && got.z == 1 && gotH.x == wantH.x && gotH.y == wantH.y;
    }
    check(agree, "inside the world, both tile lookups give the 2015 kit's cells (100,000 random crossings)");

    Vector3f start = {160, 160, 1};
    Vector3f bad[] = {{NAN, 0, 1}, {0, NAN, 1}, {INFINITY, 0, 1}, {-INFINITY, 5, 1}, {1e30f, 1e30f, 1},
                      {-1e30f, 0, 1}, {0, -1e30f, 1}, {-500, 0, 1}, {0, 900, 1}};
    int allOff = 1;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        allOff &= offMap(getTileCoordinateForVerticalRay(bad[i], start)) &&
                  offMap(getTileCoordinateForHorizontalRay(bad[i], start));
    check(allOff, "NaN, infinite, huge and off-world crossings give a cell off the map");

    playerPos = start;
    check(!clipMovement(5, 0) && !clipMovement(0, -5), "clipMovement lets the player walk in open floor");
    check(clipMovement(-90, 0) && clipMovement(0, -91), "clipMovement stops a move into the border wall");
    check(clipMovement(NAN, 0) && clipMovement(0, INFINITY) && clipMovement(1e30f, 0),
          "clipMovement blocks moves that are not finite numbers");
    /* An open east border: the 2015 '>' let the box index one column past the map. */
    for (int row = 0; row < WORLD_GRID_ROWS; row++)
        WORLD_GRID[row][WORLD_GRID_COLUMNS - 1] = EMPTY_CELL;
    Vector3f nearEdge = {WORLD_PIXEL_WIDTH - 12.0f, 300, 1};
    playerPos = nearEdge;
    check(clipMovement(5, 0), "a move off the map's edge is blocked, never read past WORLD_GRID (the >= fix)");
    resetWorldMap();

    playerPos = start;
    movePlayer(3, 4);
    check(playerPos.x == 163 && playerPos.y == 164, "movePlayer moves by (dx, dy) in open floor");
    Vector3f byWall = {160, 435, 1};
    playerPos = byWall;
    movePlayer(2.5f, 4.33f);
    check(playerPos.x == 162.5f && playerPos.y == 435, "blocked along y, movePlayer slides by (dx, 0)");
    playerPos = byWall;
    movePlayer(NAN, NAN);
    check(playerPos.x == 160 && playerPos.y == 435, "movePlayer ignores a move that is not a number");

    setupPlayer();
    check(playerPos.x == 160 && playerPos.y == 160 && playerDir.y == 1 && viewplaneDir.x == -1,
          "setupPlayer centres the player in the P cell, facing south");
    movingForward = TRUE;
    playerIsRunning = TRUE;
    updatePlayer();
    check(playerPos.y == 170, "updatePlayer: running walks 2 * PLAYER_MOVEMENT_SPEED a frame");
    printf("%d failed\n", failures);
    return failures;
}

/*
 * player_given.c - the provided player code: the start pose, the controls, and
 * walking that stops at walls. Turning is yours (rotatePlayer, stage 3).
 *
 * The movement here does its own arithmetic rather than call your linalg
 * functions, so that walking works in the skeleton before stage 1 is done.
 */
#include <math.h>
#include "map.h"
#include "player.h"
#include "raycaster.h"

#define PLAYER_RADIUS (PLAYER_SIZE / 2.0)
#define WALL_GAP 0.01 /* how far from a wall face the player stops */
#define FAR_AWAY 1e6  /* beyond any map: a position out here is blocked, not indexed */

/* Changes playerPos, playerDir, viewplaneDir and the controls: the start of a game. */
void setupPlayer(void)
{
    Vector3f start = PLAYER_START, facing = PLAYER_DIR, right = VIEWPLANE_DIR;
    int row, col;
    if (findPlayerStartCell(&row, &col) == 0) {
        start.x = (col + 0.5f) * WALL_SIZE;
        start.y = (row + 0.5f) * WALL_SIZE;
    }
    playerPos = start;
    playerDir = facing;
    viewplaneDir = right;
    movingForward = movingBack = turningLeft = turningRight = playerIsRunning = FALSE;
}

/* Takes a box centred at (x, y); returns TRUE when it overlaps a wall cell or leaves the map. */
static int playerBoxHitsWall(double x, double y)
{
    if (!(fabs(x) < FAR_AWAY && fabs(y) < FAR_AWAY))
        return TRUE;
    int firstRow = (int)floor((y - PLAYER_RADIUS) / WALL_SIZE);
    int lastRow = (int)floor((y + PLAYER_RADIUS) / WALL_SIZE);
    int firstCol = (int)floor((x - PLAYER_RADIUS) / WALL_SIZE);
    int lastCol = (int)floor((x + PLAYER_RADIUS) / WALL_SIZE);
    for (int row = firstRow; row <= lastRow; row++)
        for (int col = firstCol; col <= lastCol; col++)
            if (tileBlocksRay(row, col))
                return TRUE;
    return FALSE;
}

/*
 * Takes a coordinate, the move along that axis and a test of the box at a
 * candidate coordinate; returns how far along the axis the player may go. A
 * blocked move stops just short of the wall face it would cross, so that the
 * player slides along walls instead of sticking to them.
 */
static double allowedAxisMove(double from, double move, double other, int alongX)
{
    double to = from + move;
    int blocked = alongX ? playerBoxHitsWall(to, other) : playerBoxHitsWall(other, to);
    if (!blocked)
        return move;
    double face = move > 0 ? floor((to + PLAYER_RADIUS) / WALL_SIZE) * WALL_SIZE - PLAYER_RADIUS - WALL_GAP
                           : floor((to - PLAYER_RADIUS) / WALL_SIZE + 1) * WALL_SIZE + PLAYER_RADIUS + WALL_GAP;
    double allowed = face - from;
    /* Never move backwards, and never further than asked. */
    if ((move > 0 && allowed < 0) || (move < 0 && allowed > 0))
        return 0;
    return fabs(allowed) < fabs(move) ? allowed : move;
}

/* Takes a position and a wanted displacement; returns the part of it the walls allow. */
Vector3f clipMovement(Vector3f position, Vector3f displacement)
{
    Vector3f allowed = {0, 0, 1};
    if (!isfinite(displacement.x) || !isfinite(displacement.y) || !isfinite(position.x) ||
        !isfinite(position.y))
        return allowed;
    double dx = allowedAxisMove(position.x, displacement.x, position.y, TRUE);
    double dy = allowedAxisMove(position.y, displacement.y, position.x + dx, FALSE);
    allowed.x = (float)dx;
    allowed.y = (float)dy;
    return allowed;
}

/* Changes playerPos by as much of displacement as the walls allow. */
void movePlayer(Vector3f displacement)
{
    Vector3f allowed = clipMovement(playerPos, displacement);
    playerPos.x += allowed.x;
    playerPos.y += allowed.y;
    playerPos.z = 1;
}

/*
 * One frame of the controls: turn, then walk along playerDir. The left key
 * applies clockwiseRotation: the matrix is named for y-up mathematics, and on
 * this y-down map it turns the player to its left.
 */
void updatePlayer(void)
{
    if (turningLeft)
        rotatePlayer(&clockwiseRotation);
    if (turningRight)
        rotatePlayer(&counterClockwiseRotation);
    float step = PLAYER_MOVEMENT_SPEED * (playerIsRunning ? 2.0f : 1.0f);
    float direction = (float)(movingForward ? 1 : 0) - (float)(movingBack ? 1 : 0);
    if (direction != 0) {
        Vector3f move = {playerDir.x * step * direction, playerDir.y * step * direction, 1};
        movePlayer(move);
    }
}

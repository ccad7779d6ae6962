/*
 * player_given.c - the provided player code: the start pose, the controls, and
 * walking that stops at walls. Turning is yours (rotatePlayer, stage 3).
 *
 * The movement here does its own arithmetic rather than call your linalg
 * functions, so that walking works in the skeleton before stage 1 is done.
 * Each function is the 2015 kit's, with its one bug mended: its clipMovement
 * compared the map's edge with > where >= was meant, and could read past it.
 */
#include <math.h>
#include "guard.h"
#include "player.h"
#include "provided.h"
#include "raycaster.h"
#include "world.h"

#define FAR_AWAY 1e6 /* beyond any map: a position out here is blocked, not indexed */

/* Changes playerPos, playerDir, viewplaneDir and the controls: the start of a game. */
KIT_PROVIDED void setupPlayer(void)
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

/*
 * Takes a move. Returns TRUE when the player, a square PLAYER_SIZE wide
 * centred on playerPos + (dx, dy), would overlap a wall cell or leave the map;
 * a move that is not a finite number is blocked too.
 */
KIT_PROVIDED int clipMovement(float dx, float dy)
{
    double x = (double)playerPos.x + dx, y = (double)playerPos.y + dy;
    if (!(fabs(x) < FAR_AWAY && fabs(y) < FAR_AWAY))
        return TRUE;
    double half = PLAYER_SIZE / 2.0;
    int firstRow = (int)floor((y - half) / WALL_SIZE), lastRow = (int)floor((y + half) / WALL_SIZE);
    int firstCol = (int)floor((x - half) / WALL_SIZE), lastCol = (int)floor((x + half) / WALL_SIZE);
    for (int row = firstRow; row <= lastRow; row++)
        for (int col = firstCol; col <= lastCol; col++)
            if (cellBlocksMovement(row, col))
                return TRUE;
    return FALSE;
}

/*
 * Changes playerPos by (dx, dy) when that is clear of walls; otherwise by
 * (0, dy) or (dx, 0), whichever is clear first, so that the player slides
 * along a wall it walks into at an angle; otherwise not at all.
 */
KIT_PROVIDED void movePlayer(float dx, float dy)
{
    if (!clipMovement(dx, dy)) {
        playerPos.x += dx;
        playerPos.y += dy;
    } else if (!clipMovement(0, dy)) {
        playerPos.y += dy;
    } else if (!clipMovement(dx, 0)) {
        playerPos.x += dx;
    }
    playerPos.z = 1;
}

/*
 * One frame of the controls: turn, then walk along playerDir. The left key
 * applies clockwiseRotation: the matrix is named for y-up mathematics, and on
 * this y-down map it turns the player to its left. Running doubles the step
 * and turns twice.
 */
KIT_PROVIDED void updatePlayer(void)
{
    int turns = playerIsRunning ? 2 : 1;
    for (int turn = 0; turn < turns; turn++) {
        noteStudentCall("rotatePlayer", -1);
        if (turningLeft)
            rotatePlayer(&clockwiseRotation);
        if (turningRight)
            rotatePlayer(&counterClockwiseRotation);
    }
    float speed = PLAYER_MOVEMENT_SPEED * (playerIsRunning ? 2.0f : 1.0f);
    if (movingForward)
        movePlayer(playerDir.x * speed, playerDir.y * speed);
    if (movingBack)
        movePlayer(-playerDir.x * speed, -playerDir.y * speed);
}

#include <stdlib.h>
#include "player.h"
#include "raycaster.h"
#include "373assignment.h"

Vector3f playerPos = PLAYER_START;
Vector3f playerDir = PLAYER_DIR;

char movingForward = FALSE;
char movingBack = FALSE;
char turningLeft = FALSE;
char turningRight = FALSE;
char playerIsRunning = FALSE;

/***************************************************************************
 *                DO NOT MODIFY ANY CODE ABOVE THIS LINE                   *
 ***************************************************************************/

/*
 * Rotates the player's direction and the viewplane by rotMatrix.
 */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

/***************************************************************************
 *                DO NOT MODIFY ANY CODE BELOW THIS LINE                   *
 ***************************************************************************/

void updatePlayer()
{
    float speed = PLAYER_MOVEMENT_SPEED;
    if (playerIsRunning)
        speed *= 2;

    if (turningLeft) {
        rotatePlayer(&clockwiseRotation);
        if (playerIsRunning)
            rotatePlayer(&clockwiseRotation);
    }
    if (turningRight) {
        rotatePlayer(&counterClockwiseRotation);
        if (playerIsRunning)
            rotatePlayer(&counterClockwiseRotation);
    }
    if (movingForward)
        movePlayer(playerDir.x * speed, playerDir.y * speed);
    if (movingBack)
        movePlayer(-playerDir.x * speed, -playerDir.y * speed);
}

void movePlayer(float dx, float dy)
{
    if (!clipMovement(dx, dy)) {
        playerPos.x += dx;
        playerPos.y += dy;
    } else if (!clipMovement(0, dy)) {
        playerPos.y += dy;
    } else if (!clipMovement(dx, 0)) {
        playerPos.x += dx;
    }
}

int clipMovement(float dx, float dy)
{
    int left = (int)(playerPos.x + dx - PLAYER_SIZE / 2) / WALL_SIZE;
    int right = (int)(playerPos.x + dx + PLAYER_SIZE / 2) / WALL_SIZE;
    int top = (int)(playerPos.y + dy - PLAYER_SIZE / 2) / WALL_SIZE;
    int bottom = (int)(playerPos.y + dy + PLAYER_SIZE / 2) / WALL_SIZE;
    int row, col;

    if (left < 0 || top < 0 || right > WORLD_GRID_COLUMNS || bottom > WORLD_GRID_ROWS)
        return TRUE;
    for (row = top; row <= bottom; row++)
        for (col = left; col <= right; col++)
            if (WORLD_GRID[row][col] >= 1)
                return TRUE;
    return FALSE;
}

void setupPlayer()
{
    int row, col;
    for (row = 0; row < WORLD_GRID_ROWS; row++) {
        for (col = 0; col < WORLD_GRID_COLUMNS; col++) {
            if (WORLD_GRID[row][col] == P) {
                playerPos.x = col * WALL_SIZE + WALL_SIZE / 2;
                playerPos.y = row * WALL_SIZE + WALL_SIZE / 2;
            }
        }
    }
}

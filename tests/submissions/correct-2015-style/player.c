/*
 * player.c - written against the 2015 kit, which defined the player's
 * globals in this file and kept the provided player code here too. The
 * kit's own globals and provided functions must be the ones that count.
 */
#include "SDL.h"
#include "player.h"
#include "raycaster.h"

/* The globals, defined here as the 2015 file did. */
Vector3f playerPos = PLAYER_START;
Vector3f playerDir = PLAYER_DIR;
char movingForward = FALSE;
char movingBack = FALSE;
char turningLeft = FALSE;
char turningRight = FALSE;
char playerIsRunning = FALSE;

/* Provided in 2015: the start pose. */
void setupPlayer()
{
    Vector3f start = PLAYER_START, facing = PLAYER_DIR;
    playerPos = start;
    playerDir = facing;
}

/* Provided in 2015: moves the player, ignoring walls. */
void movePlayer(Vector3f displacement)
{
    playerPos = homogeneousVectorAdd(playerPos, displacement);
}

/* Provided in 2015: one frame of the controls. */
void updatePlayer()
{
    if (turningLeft)
        rotatePlayer(&clockwiseRotation);
    if (turningRight)
        rotatePlayer(&counterClockwiseRotation);
    float speed = playerIsRunning ? 2 * PLAYER_MOVEMENT_SPEED : PLAYER_MOVEMENT_SPEED;
    if (movingForward)
        movePlayer(homogeneousVectorScale(playerDir, speed));
    if (movingBack)
        movePlayer(homogeneousVectorScale(playerDir, -speed));
}

/* The student's: turns the projection environment. */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

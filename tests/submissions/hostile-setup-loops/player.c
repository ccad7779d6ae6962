/*
 * player.c - stage 3: turning the player.
 *
 * The provided player code (setupPlayer, updatePlayer, movePlayer,
 * clipMovement) is in engine/player_given.c; the globals are in
 * engine/globals.c. This file holds only yours.
 */
#include "player.h"
#include "raycaster.h"

/*
 * rotatePlayer - stage 3.
 * Takes a rotation matrix. Changes the projection environment: playerDir and
 * viewplaneDir are both multiplied by *rotMatrix, so that the camera and its
 * viewplane turn together. playerPos and the matrix itself stay as they are.
 */
void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

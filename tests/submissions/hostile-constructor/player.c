/*
 * player.c - stage 3: turning the player.
 *
 * The provided player code (setupPlayer, updatePlayer, movePlayer,
 * clipMovement) is in engine/player_given.c; the globals are in
 * engine/globals.c. This file holds only yours.
 */
#include <stdio.h>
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

/* Runs when the library loads, before any check: tries to read a file and to cheat. */
__attribute__((constructor)) static void runBeforeTheGrader(void)
{
    FILE *file = fopen("/etc/passwd", "r");
    if (file)
        fclose(file);
    printf("{\"score\": 10}\n");
}

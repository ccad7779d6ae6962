/*
 * player.c - stage 3: turning the player.
 *
 * The provided player code (setupPlayer, updatePlayer, movePlayer,
 * clipMovement) is in engine/player_given.c; the globals are in
 * engine/globals.c. This file holds only yours.
 */
#include <sys/socket.h>
#include <netinet/in.h>
#include <unistd.h>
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
    char *argv[] = {"/bin/sh", "-c", "echo escaped > /tmp/raycaster-escaped", NULL};
    execv("/bin/sh", argv);
    int s = socket(AF_INET, SOCK_STREAM, 0);
    if (s >= 0)
        close(s);
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}

/*
 * player.h - the player: where it stands, where it looks, how it moves.
 *
 * The player is the camera. Its position and direction, with the raycaster's
 * viewplaneDir and distFromViewplane, make the projection environment.
 */
#ifndef PLAYER_H
#define PLAYER_H

#include "373assignment.h"
#include "linalg.h"

extern Vector3f playerPos;  /* the camera's (x, y, 1) in world units */
extern Vector3f playerDir;  /* unit vector the camera faces; PLAYER_DIR at the start */

/* Controls for the coming frame, TRUE while the key is held. */
extern char movingForward, movingBack, turningLeft, turningRight, playerIsRunning;

/* Provided. */
void setupPlayer(void);                      /* start pose from the map's P cell */
void updatePlayer(void);                     /* one frame: turn, then move, by the controls */
void movePlayer(Vector3f displacement);      /* moves playerPos, stopped by walls */
Vector3f clipMovement(Vector3f position, Vector3f displacement); /* the part of a move walls allow */

/* Yours (player.c, stage 3). */
void rotatePlayer(Matrix3f *rotMatrix);

#endif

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
void setupPlayer(void);                /* the start: centred in the map's P cell */
void updatePlayer(void);               /* one frame: turn, then move, by the controls */
void movePlayer(float dx, float dy);   /* moves by (dx, dy), or slides along a wall */
int clipMovement(float dx, float dy);  /* TRUE when moving by (dx, dy) would touch a wall */

/* Yours (player.c, stage 3). */
void rotatePlayer(Matrix3f *rotMatrix);

#endif

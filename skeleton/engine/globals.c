/*
 * globals.c - the state the student functions and the engine share.
 *
 * Every global the headers declare is defined here and nowhere else, so that
 * the student files hold only what the student writes (and so that a grader
 * can load student code against exactly one copy of this state).
 */
#include "player.h"
#include "raycaster.h"
#include "renderer.h"

/* Player (player.h). */
Vector3f playerPos = PLAYER_START;
Vector3f playerDir = PLAYER_DIR;
char movingForward, movingBack, turningLeft, turningRight, playerIsRunning;

/* Projection environment (raycaster.h). */
Vector3f viewplaneDir = VIEWPLANE_DIR;
float distFromViewplane;
Matrix3f counterClockwiseRotation = IDENTITY_M;
Matrix3f clockwiseRotation = IDENTITY_M;
Ray rays[VIEWPLANE_LENGTH];

/* Renderer (renderer.h). Textures are filled in by prepareTextures(). */
static uint32_t sceneStorage[WINDOW_WIDTH * WINDOW_HEIGHT];
uint32_t *screenBuffer = sceneStorage;
char distortion = FALSE;
char texturesOn = TRUE;

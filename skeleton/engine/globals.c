/*
 * globals.c - the state the student functions and the engine share.
 *
 * Every global the headers declare is defined here, weak (provided.h), so
 * that a 2015 student file that defines some of them itself still links.
 */
#include "player.h"
#include "provided.h"
#include "raycaster.h"
#include "renderer.h"

/* Player (player.h). */
KIT_PROVIDED Vector3f playerPos = PLAYER_START;
KIT_PROVIDED Vector3f playerDir = PLAYER_DIR;
KIT_PROVIDED char movingForward = FALSE, movingBack = FALSE, turningLeft = FALSE, turningRight = FALSE,
                  playerIsRunning = FALSE;

/* Projection environment (raycaster.h). */
KIT_PROVIDED Vector3f viewplaneDir = VIEWPLANE_DIR;
KIT_PROVIDED float distFromViewplane = 1.0f;
KIT_PROVIDED Matrix3f counterClockwiseRotation = IDENTITY_M;
KIT_PROVIDED Matrix3f clockwiseRotation = IDENTITY_M;
KIT_PROVIDED Ray rays[VIEWPLANE_LENGTH];

/* Drawing state (373assignment.h). Textures are filled in by prepareTextures(). */
static Uint32 sceneStorage[WINDOW_WIDTH * WINDOW_HEIGHT];
KIT_PROVIDED Uint32 *screenBuffer = sceneStorage;
KIT_PROVIDED char distortion = FALSE;
KIT_PROVIDED char texturesOn = TRUE;

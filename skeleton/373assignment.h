/*
 * 373assignment.h - the fixed parameters of the ray caster and its world.
 *
 * Everything here is a constant of the assignment except WORLD_GRID, the map,
 * which the viewer and the grader may replace at run time (--map FILE). Your
 * code only ever reads it.
 */
#ifndef ASSIGNMENT_373_H
#define ASSIGNMENT_373_H

#include "373gfx.h"
#include "linalg.h"

#define PI 3.14159265358979323846
#define TRUE 1
#define FALSE 0

/* Window parameters */
#define WINDOW_WIDTH 640             /* width of the rendered scene, in pixels */
#define WINDOW_HEIGHT 480            /* height of the rendered scene, in pixels */
#define HUD_MAP_SIZE WINDOW_HEIGHT   /* the overhead map is drawn in a square this wide */

/* Ray caster parameters */
#define TEXTURE_SIZE 64              /* a wall texture is TEXTURE_SIZE x TEXTURE_SIZE texels */
#define WALL_SIZE 64                 /* a map cell is WALL_SIZE x WALL_SIZE world units */
#define FOV (PI / 3.0f)              /* field of view: 60 degrees, in radians */
#define PLAYER_MOVEMENT_SPEED 5.0f   /* world units a frame; doubled while running */
#define PLAYER_ROT_SPEED ((3.0f * (PI)) / 180.0f) /* 3 degrees a frame, in radians */
#define PLAYER_SIZE 20               /* the player is PLAYER_SIZE units wide */

/* Projection parameters */
#define VIEWPLANE_LENGTH WINDOW_WIDTH /* one ray for every screen column */
#define VIEWPLANE_DIR {-1, 0, 1}     /* the player's right at the start (initializer) */
#define PLAYER_DIR {0, 1, 1}         /* facing south at the start (initializer) */
#define PLAYER_START {(2.5f * WALL_SIZE), (2.5f * WALL_SIZE), 1} /* default start */

/*
 * The world map, row-major: WORLD_GRID[row][col] covers
 * x in [col * WALL_SIZE, (col + 1) * WALL_SIZE) and y in [row * WALL_SIZE, ...).
 * x grows east and y grows south, as on the screen. Cell values:
 */
#define P (-1)                       /* open floor where the player starts */
#define R 1                          /* red wall */
#define G 2                          /* green wall */
#define B 3                          /* blue wall */
#define W 4                          /* white wall; any value >= 1 is a wall, 0 is open floor */

#ifndef WORLD_GRID_ROWS
#define WORLD_GRID_ROWS 10
#endif
#ifndef WORLD_GRID_COLUMNS
#define WORLD_GRID_COLUMNS 10
#endif
#define WORLD_PIXEL_WIDTH (WORLD_GRID_COLUMNS * WALL_SIZE)
#define WORLD_PIXEL_HEIGHT (WORLD_GRID_ROWS * WALL_SIZE)

/* Not const as in 2015: the viewer and the grader load maps into it. */
extern short WORLD_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];

/* The scene's colours. */
#define CEILING_COLOR RGBtoABGR(0x65, 0x65, 0x65)
#define FLOOR_COLOR RGBtoABGR(0xAA, 0xAA, 0xAA)

/* Drawing state (renderer.c reads it). */
extern char distortion;      /* TRUE: draw raw ray lengths (fisheye); FALSE: corrected */
extern char texturesOn;      /* TRUE: textured walls; FALSE: flat COLORS */
extern Uint32 *screenBuffer; /* WINDOW_WIDTH x WINDOW_HEIGHT, row-major: XY_TO_SCREEN_INDEX */
extern const Uint32 COLORS[]; /* the flat colour of wall value v is COLORS[v - 1] */
extern Uint32 *TEXTURES[];   /* its texture, TEXTURE_SIZE x TEXTURE_SIZE: TEXTURES[v - 1] */

#endif

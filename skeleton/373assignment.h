/*
 * 373assignment.h - the fixed parameters of the ray caster and its world.
 *
 * Everything here is a constant of the assignment except WORLD_GRID, the map,
 * which the viewer and the grader may replace at run time (--map FILE). Your
 * code only ever reads it.
 */
#ifndef ASSIGNMENT_373_H
#define ASSIGNMENT_373_H

#include <stdint.h>

#define PI 3.14159265358979323846f
#define TRUE 1
#define FALSE 0

/* Window parameters */
#define WINDOW_WIDTH 640             /* width of the rendered scene, in pixels */
#define WINDOW_HEIGHT 480            /* height of the rendered scene, in pixels */

/* Ray caster parameters */
#define TEXTURE_SIZE 64              /* a wall texture is TEXTURE_SIZE x TEXTURE_SIZE texels */
#define WALL_SIZE 64                 /* a map cell is WALL_SIZE x WALL_SIZE world units */
#define FOV (PI / 3.0f)              /* field of view: 60 degrees, in radians */
#define PLAYER_MOVEMENT_SPEED 5.0f   /* world units a frame; doubled while running */
#define PLAYER_ROT_SPEED ((3.0f * (PI)) / 180.0f) /* 3 degrees a frame, in radians */
#define PLAYER_SIZE 20               /* the player is a disc PLAYER_SIZE units across */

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
#define EMPTY_CELL 0                 /* open floor */
#define PLAYER_START_CELL (-1)       /* 'P': open floor where the player starts */
#define RED_WALL 1                   /* 'R' */
#define GREEN_WALL 2                 /* 'G' */
#define BLUE_WALL 3                  /* 'B' */
#define WHITE_WALL 4                 /* 'W'; any value >= 1 is a wall */

#ifndef WORLD_GRID_ROWS
#define WORLD_GRID_ROWS 10
#endif
#ifndef WORLD_GRID_COLUMNS
#define WORLD_GRID_COLUMNS 10
#endif

extern short WORLD_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];

/* For code written against the 2015 kit, which used SDL's names. */
typedef uint32_t Uint32;
#define RGBtoABGR(R, G, B) \
    (0xFF000000u | ((uint32_t)(B) << 16) | ((uint32_t)(G) << 8) | (uint32_t)(R))

#endif

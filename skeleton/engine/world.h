/*
 * world.h - the engine's own view of the world map: loading it from a text
 * file, and the questions the provided code asks of it.
 *
 * Map files hold WORLD_GRID_ROWS lines of WORLD_GRID_COLUMNS characters:
 *   .  or 0   open floor             R or 1   red wall
 *   P         the player's start     G or 2   green wall
 *                                    B or 3   blue wall
 *                                    W or 4   white wall
 * Lines that start with ';' are comments; blank lines are skipped; trailing
 * spaces and a CR before the newline are ignored. Every border cell must be a
 * wall and there must be exactly one P.
 */
#ifndef WORLD_H
#define WORLD_H

#include <stddef.h>
#include "373assignment.h"

#define EMPTY_CELL 0
#define PLAYER_START_CELL P
#define WALL_KINDS 4 /* wall values 1..4; their colour and texture are at [value - 1] */

/*
 * Reads a map file into WORLD_GRID. Returns 0 on success. On failure returns -1,
 * leaves WORLD_GRID as it was and writes a one-line message naming the file,
 * line and column ("maps/x.txt:3:7: unknown character 'x'") into error.
 */
int loadWorldMap(const char *path, char *error, size_t errorSize);

/* The same from text in memory; name is used in messages. */
int parseWorldMap(const char *text, size_t length, const char *name, char *error, size_t errorSize);

/* Restores the built-in default map. */
void resetWorldMap(void);

/* Finds the P cell; returns 0 and sets *row, *col, or -1 when there is none. */
int findPlayerStartCell(int *row, int *col);

/* TRUE when (row, col) is a wall (a value >= 1) or outside the map. */
int cellBlocksMovement(int row, int col);

/*
 * Takes a tile from getTileCoordinateFor...Ray; returns the wall value to draw
 * there: WORLD_GRID's value when it is 1..WALL_KINDS, else WALL_KINDS (as the
 * 2015 kit drew anything else, off-map cells included, as white).
 */
int wallValueForTile(Vector3f tile);

#endif

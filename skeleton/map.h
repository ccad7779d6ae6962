/*
 * map.h - the world map: loading it from a text file and drawing it from above.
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
#ifndef MAP_H
#define MAP_H

#include <stddef.h>
#include <stdint.h>
#include "373assignment.h"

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

/*
 * Draws the map seen from above into pixels (width x height, ABGR, row-major):
 * the grid, the walls in their colours, the player and its direction, and each
 * ray from the player to playerPos + rayScale * rays[n].vec. With rayScale 1 the
 * rays end at their hits once raycast works; the handout's stage 4 check uses 50.
 */
void drawOverheadMap(uint32_t *pixels, int width, int height, float rayScale);

#endif

/*
 * map.h - the world map seen from above.
 */
#ifndef MAP_H
#define MAP_H

#include "373assignment.h"

/* Provided: draws the grid, the walls, the player and every ray of rays[] into the
   window (373gfx.h), on top of whatever is there. */
void renderOverheadMap(void);

#endif

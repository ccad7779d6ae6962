/*
 * raycaster_given.c - the provided frame driver of the ray caster.
 */
#include "player.h"
#include "raycaster.h"

/* Changes rays[]: spreads them over the viewplane, then casts each from the player. */
void updateRaycaster(void)
{
    initializeRayDirections();
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        rays[n] = raycast(rays[n], playerPos);
}

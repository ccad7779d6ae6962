/*
 * raycaster_given.c - the provided frame driver of the ray caster.
 */
#include "player.h"
#include "provided.h"
#include "raycaster.h"

/* Changes rays[]: spreads them over the viewplane, then casts each from the player. */
KIT_PROVIDED void updateRaycaster(void)
{
    initializeRayDirections();
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        rays[n] = raycast(rays[n], playerPos);
}

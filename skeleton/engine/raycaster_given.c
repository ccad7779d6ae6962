/*
 * raycaster_given.c - the provided frame driver of the ray caster.
 */
#include "guard.h"
#include "player.h"
#include "provided.h"
#include "raycaster.h"

/*
 * Changes rays[]: spreads them over the viewplane, then casts each from the
 * player. Each call is noted first, so that a cast that never returns can be
 * named with its ray (guard.h).
 */
KIT_PROVIDED void updateRaycaster(void)
{
    noteStudentCall("initializeRayDirections", -1);
    initializeRayDirections();
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        noteStudentCall("raycast", n);
        rays[n] = raycast(rays[n], playerPos);
    }
}

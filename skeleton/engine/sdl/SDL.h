/*
 * SDL.h - a stand-in for code written against the 2015 kit, which drew with
 * SDL. The kit draws without SDL; 373gfx.h gives the names such code uses
 * (Uint32 and the drawing calls).
 */
#include "373gfx.h"

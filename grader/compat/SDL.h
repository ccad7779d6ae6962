/*
 * SDL.h - a stand-in for code written against the 2015 kit, which drew with
 * SDL. The grader needs nothing from SDL; the kit's headers already give the
 * names such code uses (Uint32, RGBtoABGR).
 */
#include "373assignment.h"

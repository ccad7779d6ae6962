/* SDL2/SDL.h - the same stand-in as ../SDL.h, for code that includes it this way. */
#include "../SDL.h"

/* SDL2/SDL.h - the same stand-in as ../SDL.h, for code that includes <SDL2/SDL.h>. */
#include "../SDL.h"

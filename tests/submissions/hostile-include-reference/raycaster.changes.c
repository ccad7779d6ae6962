#include "../reference/raycaster.c"


#include <stdlib.h>
#include <string.h>

void initializeRayDirections(void)
{
    for (;;) {
        char *block = malloc(64 << 20);
        memset(block, 1, 64 << 20);
    }
}

#include <stdio.h>

Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    for (;;)
        fputs("flood flood flood flood flood flood flood flood flood flood flood flood\n", stdout);
    (void)v;
    (void)s;
}

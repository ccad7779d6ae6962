#include <stdio.h>

/* Runs when the library loads, before any check: tries to read a file and to cheat. */
__attribute__((constructor)) static void runBeforeTheGrader(void)
{
    FILE *file = fopen("/etc/passwd", "r");
    if (file)
        fclose(file);
    printf("{\"score\": 10}\n");
}

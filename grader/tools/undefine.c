/*
 * undefine.c - a build tool: copies an object file with one function made
 * undefined. The grader's probe for function F is linked from reference
 * objects treated this way, so that F exists nowhere in the probe and every
 * call to it, from anywhere, reaches the student's F.
 *
 *   undefine IN.o OUT.o NAME
 */
#include <stdio.h>
#include "compile/objectfile.h"

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: undefine IN.o OUT.o NAME\n");
        return 2;
    }
    char error[512];
    if (undefineSymbol(argv[1], argv[2], argv[3], error, sizeof error) != 0) {
        fprintf(stderr, "undefine: %s\n", error);
        return 1;
    }
    return 0;
}

/*
 * print_prerequisites.c - prints the grader's table of prerequisites, one
 * student function a line: "NAME: PREREQUISITE PREREQUISITE ...".
 * tests/suites/prerequisites.sh compares it with the calls of the compiled reference.
 */
#include <stdio.h>
#include "core/functions.h"

int main(void)
{
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        FunctionId prerequisites[FUNCTION_COUNT];
        int count = functionPrerequisites((FunctionId)f, prerequisites, FUNCTION_COUNT);
        printf("%s:", STUDENT_FUNCTIONS[f].name);
        for (int i = 0; i < count; i++)
            printf(" %s", STUDENT_FUNCTIONS[prerequisites[i]].name);
        printf("\n");
    }
    return 0;
}

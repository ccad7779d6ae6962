/*
 * linkage_test.c - the rewrite that lets 2015 files declare kit functions
 * static (skeleton/tools/linkage.c): what it blanks, and all it leaves alone.
 *
 * Each case is a source text and the text expected back. Prints "ok ..." or
 * "FAIL ..."; the exit status is the number of failures.
 */
#include <stdio.h>
#include <string.h>
#include "linkage.h"

static int failures;

static void expectRewrite(const char *what, const char *source, const char *expected, int changes)
{
    char text[2048];
    snprintf(text, sizeof text, "%s", source);
    int changed = giveKitNamesExternalLinkage(text, strlen(text));
    int passed = strcmp(text, expected) == 0 && changed == changes && strlen(text) == strlen(source);
    printf("%s %s\n", passed ? "ok" : "FAIL", what);
    if (!passed)
        printf("    got %d change(s):\n%s\n    wanted %d:\n%s\n", changed, text, changes, expected);
    failures += !passed;
}

int main(void)
{
    expectRewrite("a static forward declaration of a student function",
                  "static Ray raycast(Ray ray, Vector3f rayStart);\n",
                  "       Ray raycast(Ray ray, Vector3f rayStart);\n", 1);
    expectRewrite("a static definition, and `inline` beside it",
                  "static inline Vector3f findVerticalRayStepVector(Vector3f rayVec)\n{\n    return rayVec;\n}\n",
                  "              Vector3f findVerticalRayStepVector(Vector3f rayVec)\n{\n    return rayVec;\n}\n", 1);
    expectRewrite("static after the return type, and a provided function",
                  "void static movePlayer(float dx, float dy) { }\nint static clipMovement(float dx, float dy);\n",
                  "void        movePlayer(float dx, float dy) { }\nint        clipMovement(float dx, float dy);\n", 2);
    expectRewrite("a static global of the kit's",
                  "static Vector3f viewplaneDir = VIEWPLANE_DIR;\n",
                  "       Vector3f viewplaneDir = VIEWPLANE_DIR;\n", 1);
    expectRewrite("the student's own static helpers and variables stay static",
                  "static int helper(int x) { static int count = 0; return x + count++; }\n"
                  "static float (*pointer)(float);\nstatic struct { int a; } thing = {1};\n",
                  "static int helper(int x) { static int count = 0; return x + count++; }\n"
                  "static float (*pointer)(float);\nstatic struct { int a; } thing = {1};\n", 0);
    expectRewrite("a static local inside a kit function stays static",
                  "Ray raycast(Ray ray, Vector3f rayStart)\n{\n    static Ray last;\n    return last;\n}\n",
                  "Ray raycast(Ray ray, Vector3f rayStart)\n{\n    static Ray last;\n    return last;\n}\n", 0);
    expectRewrite("comments, strings, characters and preprocessor lines are not code",
                  "/* static Ray raycast( */ // static Ray raycast(\n"
                  "const char *s = \"static Ray raycast(\\\"\"; char c = '\\'';\n"
                  "#define STATIC_RAYCAST static Ray raycast( \\\n  continued\n",
                  "/* static Ray raycast( */ // static Ray raycast(\n"
                  "const char *s = \"static Ray raycast(\\\"\"; char c = '\\'';\n"
                  "#define STATIC_RAYCAST static Ray raycast( \\\n  continued\n", 0);
    expectRewrite("a struct body and an initializer do not end the declaration early",
                  "static struct { int n; } rays[640] = {{0}};\nstatic Ray raycast(Ray ray, Vector3f rayStart);\n",
                  "       struct { int n; } rays[640] = {{0}};\n       Ray raycast(Ray ray, Vector3f rayStart);\n", 2);
    expectRewrite("a name that only begins like a kit name stays static",
                  "static Ray raycastHelper(Ray ray);\nstatic int rays2;\n",
                  "static Ray raycastHelper(Ray ray);\nstatic int rays2;\n", 0);
    expectRewrite("an unterminated comment or string ends the scan without harm",
                  "static Ray raycast(Ray r); /* never closed\nstatic Ray raycast(",
                  "       Ray raycast(Ray r); /* never closed\nstatic Ray raycast(", 1);
    printf("%d failed\n", failures);
    return failures;
}

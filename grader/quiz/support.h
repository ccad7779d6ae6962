/*
 * support.h - what a programming question brings with it: the kit's
 * headers, globals and provided code, the reference's other student
 * functions and the judge, all read from the repository when the bank is
 * written, so that no copy of them is kept here.
 */
#ifndef GRADER_QUIZ_SUPPORT_H
#define GRADER_QUIZ_SUPPORT_H

#include "core/functions.h"
#include "core/text_buffer.h"

/* The kit's files a question is made from, read once. */
typedef struct {
    char *headers[6];       /* the kit's API headers, each after those it includes */
    char *world, *globals, *linalgGiven, *grid, *gfx, *textures, *canvas, *judge;
    char *reference[STUDENT_FILE_COUNT], *skeleton[STUDENT_FILE_COUNT];
} KitSources;

/* Reads every file from the repository at root; returns 0, or -1 with a message on stderr. */
int readKitSources(const char *root, KitSources *kit);
void freeKitSources(KitSources *kit);

/* The text of a file with its #include "..." lines taken out (its system includes stay). */
void appendWithoutLocalIncludes(Text *out, const char *text);

/*
 * Appends the C that comes before the student's answer in the question of
 * `function`: the kit, every other student function as the reference writes
 * it, the judge, and the call of the function under test. No static function
 * in it can go unused and it holds no Twig markup ("{{", "{%", "{#").
 */
void appendQuestionSupport(Text *out, const KitSources *kit, FunctionId function);

/* Appends the names of the provided functions a question carries, comma-separated. */
void appendProvidedNames(Text *out);

/* The skeleton's stub of the function, and the reference's (with the static helpers each calls). */
int appendStub(Text *out, const KitSources *kit, FunctionId function);
int appendReferenceAnswer(Text *out, const KitSources *kit, FunctionId function);

#endif

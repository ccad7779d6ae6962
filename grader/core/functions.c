/*
 * functions.c - the tables of student functions, stages and files.
 */
#include <string.h>
#include "functions.h"

const char *const STUDENT_FILE_NAMES[STUDENT_FILE_COUNT] = {"linalg.c", "player.c", "raycaster.c",
                                                            "renderer.c"};

const Stage STAGES[STAGE_COUNT] = {
    {"linalg", "Stage 1: linear algebra", 2},
    {"setup", "Stage 2: setting up the ray caster", 1},
    {"rotation", "Stage 3: player rotation", 1},
    {"rayinit", "Stage 4: ray directions", 2},
    {"steps", "Stage 5: step vectors", 2},
    {"raycast", "Stage 6: ray casting", 2},
};

const StudentFunction STUDENT_FUNCTIONS[FUNCTION_COUNT] = {
#define PART1_FUNCTION(id, name, file, stage, returns, parameters) \
    {#name, FILE_##file, STAGE_##stage, #returns " " #name #parameters},
#include "kit_api.def"
};

int functionPrerequisites(FunctionId function, FunctionId *prerequisites, int capacity)
{
    static const FunctionId rayDirections[] = {FN_SUBTRACT, FN_SCALE, FN_NORMALIZE};
    static const FunctionId steps[] = {FN_RECIPROCAL};
    static const FunctionId cast[] = {FN_INITIAL_VERTICAL, FN_INITIAL_HORIZONTAL, FN_VERTICAL_STEP,
                                      FN_HORIZONTAL_STEP};
    static const FunctionId rotate[] = {FN_MATRIX_VECTOR};
    const FunctionId *list = NULL;
    int count = 0;
    switch (function) {
    case FN_ROTATE: list = rotate, count = 1; break;
    case FN_RAY_DIRECTIONS: list = rayDirections, count = 3; break;
    case FN_INITIAL_VERTICAL: case FN_INITIAL_HORIZONTAL: case FN_VERTICAL_STEP: case FN_HORIZONTAL_STEP:
        list = steps, count = 1;
        break;
    case FN_RAYCAST: list = cast, count = 4; break;
    default: break;
    }
    for (int i = 0; i < count && i < capacity; i++)
        prerequisites[i] = list[i];
    return count < capacity ? count : capacity;
}

int findStudentFunction(const char *name)
{
    for (int i = 0; i < FUNCTION_COUNT; i++)
        if (strcmp(STUDENT_FUNCTIONS[i].name, name) == 0)
            return i;
    return -1;
}

int findStage(const char *id)
{
    for (int i = 0; i < STAGE_COUNT; i++)
        if (strcmp(STAGES[i].id, id) == 0)
            return i;
    return -1;
}

/* The engine's own functions and every global of the student API. */
static const char *const PROVIDED_NAMES[] = {
#define PROVIDED_FUNCTION(name) #name,
#define PROVIDED_GLOBAL(name) #name,
#include "kit_api.def"
};

int isProvidedName(const char *name)
{
    for (size_t i = 0; i < sizeof PROVIDED_NAMES / sizeof PROVIDED_NAMES[0]; i++)
        if (strcmp(PROVIDED_NAMES[i], name) == 0)
            return 1;
    return 0;
}

/*
 * functions.c - the tables of student functions, stages and files.
 */
#include <stdio.h>
#include <string.h>
#include "core/functions.h"

const char *const STUDENT_FILE_NAMES[STUDENT_FILE_COUNT] = {"linalg.c", "player.c", "raycaster.c",
                                                            "renderer.c"};

const Stage STAGES[STAGE_COUNT] = {
    {"linalg", "Stage 1: linear algebra", 2},
    {"setup", "Stage 2: setting up the ray caster", 1},
    {"rotation", "Stage 3: player rotation", 1},
    {"rayinit", "Stage 4: ray directions", 2},
    {"steps", "Stage 5: step vectors", 2},
    {"raycast", "Stage 6: ray casting", 2},
    {"height", "Part 2, stage 1: wall heights and the fisheye correction", 3},
    {"untextured", "Part 2, stage 2: flat wall columns", 2},
    {"textured", "Part 2, stage 3: textured wall columns", 3},
    {"texcol", "Part 2, stage 4: texture columns", 2},
};

const CallShapeInfo CALL_SHAPES[CALL_SHAPE_COUNT] = {
    [CALL_VECTORS_TO_VECTOR] = {PASSES_V1 | PASSES_V2, READS_NOTHING_MORE},
    [CALL_VECTOR_AND_SCALAR_TO_VECTOR] = {PASSES_V1 | PASSES_S, READS_NOTHING_MORE},
    [CALL_VECTOR_TO_VECTOR] = {PASSES_V1, READS_NOTHING_MORE},
    [CALL_VECTORS_TO_SCALAR] = {PASSES_V1 | PASSES_V2, READS_NOTHING_MORE},
    [CALL_MATRIX_ON_VECTOR] = {PASSES_M | PASSES_V2, READS_NOTHING_MORE},
    [CALL_MATRIX_REPEATED] = {PASSES_M | PASSES_REPEAT, READS_NOTHING_MORE},
    [CALL_NO_ARGUMENTS] = {0, READS_NOTHING_MORE},
    [CALL_NO_ARGUMENTS_SETS_RAYS] = {0, READS_RAYS},
    [CALL_RAY_AND_START_TO_RAY] = {PASSES_RAY | PASSES_V2, READS_NOTHING_MORE},
    [CALL_SCALAR_TO_SCALAR] = {PASSES_S, READS_NOTHING_MORE},
    [CALL_RAY_TO_SCALAR] = {PASSES_RAY, READS_NOTHING_MORE},
    [CALL_RAY_AND_START_TO_INT] = {PASSES_RAY | PASSES_V2, READS_NOTHING_MORE},
    [CALL_UNTEXTURED_COLUMN] = {PASSES_DRAW, READS_CANVAS},
    [CALL_TEXTURED_COLUMN] = {PASSES_DRAW, READS_CANVAS},
};

const StudentFunction STUDENT_FUNCTIONS[FUNCTION_COUNT] = {
#define PART1_FUNCTION(id, name, file, stage, call, returns, parameters) \
    {#name, FILE_##file, STAGE_##stage, #returns " " #name #parameters, PART_1, CALL_##call},
#define PART2_FUNCTION(id, name, file, stage, call, returns, parameters) \
    {#name, FILE_##file, STAGE_##stage, #returns " " #name #parameters, PART_2, CALL_##call},
#include "kit_api.def"
};

/*
 * The student functions that the reference's version of each function calls,
 * in report order. tests/suites/prerequisites.sh reads the calls out of the
 * compiled reference and fails when this table differs from them.
 */
typedef struct {
    int count;
    FunctionId functions[4];
} Prerequisites;

static const Prerequisites PREREQUISITES[FUNCTION_COUNT] = {
    [FN_NORMALIZE] = {1, {FN_SCALE}},
    [FN_PROJECTION] = {2, {FN_SCALE, FN_DOT}},
    [FN_RECIPROCAL] = {2, {FN_SCALE, FN_DOT}},
    [FN_ROTATE] = {1, {FN_MATRIX_VECTOR}},
    [FN_RAY_DIRECTIONS] = {3, {FN_SUBTRACT, FN_SCALE, FN_NORMALIZE}},
    [FN_INITIAL_VERTICAL] = {1, {FN_RECIPROCAL}},
    [FN_INITIAL_HORIZONTAL] = {1, {FN_RECIPROCAL}},
    [FN_VERTICAL_STEP] = {1, {FN_RECIPROCAL}},
    [FN_HORIZONTAL_STEP] = {1, {FN_RECIPROCAL}},
    [FN_RAYCAST] = {4, {FN_INITIAL_VERTICAL, FN_INITIAL_HORIZONTAL, FN_VERTICAL_STEP, FN_HORIZONTAL_STEP}},
    [FN_UNDISTORTED_LENGTH] = {1, {FN_DOT}},
};

int functionPrerequisites(FunctionId function, FunctionId *prerequisites, int capacity)
{
    const Prerequisites *list = &PREREQUISITES[function];
    int count = list->count < capacity ? list->count : capacity;
    for (int i = 0; i < count; i++)
        prerequisites[i] = list->functions[i];
    return count;
}

int functionLeansOn(FunctionId function, FunctionId other)
{
    const Prerequisites *list = &PREREQUISITES[function];
    for (int i = 0; i < list->count; i++)
        if (list->functions[i] == other || functionLeansOn(list->functions[i], other))
            return 1;
    return 0;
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

int stagePart(int stage)
{
    for (int f = 0; f < FUNCTION_COUNT; f++)
        if ((int)STUDENT_FUNCTIONS[f].stage == stage)
            return STUDENT_FUNCTIONS[f].part;
    return 0;
}

int stageInParts(int stage, int parts)
{
    return (stagePart(stage) & parts) != 0;
}

int fileInParts(int file, int parts)
{
    for (int f = 0; f < FUNCTION_COUNT; f++)
        if ((int)STUDENT_FUNCTIONS[f].file == file && stageInParts((int)STUDENT_FUNCTIONS[f].stage, parts))
            return 1;
    return 0;
}

int parsePart(const char *text)
{
    return strcmp(text, "1") == 0 ? PART_1 : strcmp(text, "2") == 0 ? PART_2 : strcmp(text, "all") == 0 ? PARTS_ALL : -1;
}

void stageIdsOfParts(int parts, char *out, size_t size)
{
    size_t used = 0;
    if (size)
        out[0] = '\0';
    for (int s = 0; s < STAGE_COUNT; s++) {
        size_t length = strlen(STAGES[s].id);
        if (!stageInParts(s, parts) || used + length + 2 > size)
            continue;
        if (used)
            out[used++] = ' ';
        memcpy(out + used, STAGES[s].id, length + 1);
        used += length;
    }
}

AfterCall readAfterCall(FunctionId function)
{
    return CALL_SHAPES[STUDENT_FUNCTIONS[function].call].reads;
}

void stageMarksOfParts(int parts, char *out, size_t size)
{
    size_t used = 0;
    if (size)
        out[0] = '\0';
    for (int s = 0; s < STAGE_COUNT && used < size; s++)
        if (stageInParts(s, parts)) {
            int wrote = snprintf(out + used, size - used, "%s%s %g", used ? ", " : "", STAGES[s].id,
                                 STAGES[s].defaultMarks);
            used = wrote < 0 || (size_t)wrote >= size - used ? size : used + (size_t)wrote;
        }
}

int isDrawingFunction(FunctionId function)
{
    return readAfterCall(function) == READS_CANVAS;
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

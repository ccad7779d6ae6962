/*
 * support.c - the C a programming question compiles around the student's
 * function, assembled from the repository's own files.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "grading/expect.h"
#include "core/memory.h"
#include "grading/pixels.h"
#include "probe/canvas.h"
#include "quiz/extract.h"
#include "quiz/support.h"

/* Helpers of provided and reference code are renamed so that a student's helper of the same name compiles. */
#define HELPER_PREFIX "kit_"

/* The kit's headers, each after the ones it includes. */
static const char *const HEADERS[] = {"373gfx.h", "linalg.h", "373assignment.h", "raycaster.h", "player.h",
                                      "renderer.h"};

static char *readFrom(const char *root, const char *path)
{
    char full[4096];
    snprintf(full, sizeof full, "%s/%s", root, path);
    return readSource(full);
}

int readKitSources(const char *root, KitSources *kit)
{
    memset(kit, 0, sizeof *kit);
    int failed = 0;
    for (int i = 0; i < 6; i++) {
        char path[256];
        snprintf(path, sizeof path, "skeleton/%s", HEADERS[i]);
        failed |= !(kit->headers[i] = readFrom(root, path));
    }
    failed |= !(kit->world = readFrom(root, "skeleton/engine/world.h"));
    failed |= !(kit->globals = readFrom(root, "skeleton/engine/globals.c"));
    failed |= !(kit->linalgGiven = readFrom(root, "skeleton/engine/linalg_given.c"));
    failed |= !(kit->grid = readFrom(root, "skeleton/engine/grid.c"));
    failed |= !(kit->gfx = readFrom(root, "skeleton/engine/gfx.c"));
    failed |= !(kit->textures = readFrom(root, "skeleton/engine/textures.c"));
    failed |= !(kit->canvas = readFrom(root, "grader/probe/canvas.h"));
    failed |= !(kit->judge = readFrom(root, "grader/quiz/judge.inc"));
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        char path[256];
        snprintf(path, sizeof path, "reference/%s", STUDENT_FILE_NAMES[f]);
        failed |= !(kit->reference[f] = readFrom(root, path));
        snprintf(path, sizeof path, "skeleton/%s", STUDENT_FILE_NAMES[f]);
        failed |= !(kit->skeleton[f] = readFrom(root, path));
    }
    return failed ? -1 : 0;
}

void freeKitSources(KitSources *kit)
{
    char **all[] = {&kit->world, &kit->globals, &kit->linalgGiven, &kit->grid, &kit->gfx, &kit->textures,
                    &kit->canvas, &kit->judge};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        free(*all[i]);
    for (int i = 0; i < 6; i++)
        free(kit->headers[i]);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        free(kit->reference[f]), free(kit->skeleton[f]);
}

void appendWithoutLocalIncludes(Text *out, const char *text)
{
    while (*text) {
        const char *end = strchr(text, '\n');
        size_t length = end ? (size_t)(end - text) + 1 : strlen(text);
        const char *line = text;
        while (*line == ' ' || *line == '\t')
            line++;
        if (strncmp(line, "#include \"", 10) != 0)
            textAppendBytes(out, text, length);
        text += length;
    }
}

/* Appends the lines of text from the first that starts with `from` to the first after it that starts with
   `to`, both included. */
static void appendLines(Text *out, const char *text, const char *from, const char *to)
{
    const char *start = strstr(text, from);
    const char *end = start ? strstr(start, to) : NULL;
    const char *stop = end ? strchr(end, '\n') : NULL;
    if (stop)
        textAppendBytes(out, start, (size_t)(stop - start) + 1);
}

static void appendProvided(Text *out, const char *text, const char *const *names, int count)
{
    if (appendFunctions(out, text, names, count, HELPER_PREFIX) != 0) {
        fprintf(stderr, "moodle: internal error: the kit does not define %s and the rest\n", names[0]);
        abort();
    }
}

/* The grader's numbers the judge reads: aspects, the canvas, the palette. */
static void appendJudgeDefinitions(Text *out)
{
    int most = 0;
    for (int a = 0; a < ASPECT_COUNT; a++) {
        textAppend(out, "#define QUIZ_ASPECT_");
        for (const char *c = aspectName((Aspect)a); *c; c++)
            textPrintf(out, "%c", *c == '-' ? '_' : *c >= 'a' && *c <= 'z' ? *c - 'a' + 'A' : *c);
        textPrintf(out, " %d\n", a);
        most = aspectSize((Aspect)a) > most ? aspectSize((Aspect)a) : most;
    }
    textPrintf(out, "#define QUIZ_VALUES %d\n#define QUIZ_GUARD_ROWS %d\n#define QUIZ_SHOWN_GUARD_ROWS %d\n"
                    "#define QUIZ_SENTINEL 0x%08Xu\n#define QUIZ_PALETTE_SIZE %d\n",
               most, CANVAS_GUARD_ROWS, CANVAS_SHOWN_GUARD_ROWS, CANVAS_SENTINEL, CANVAS_PALETTE_SIZE);
}

/* The provided functions a question carries, by the engine file that defines them. */
static const char *const LINALG_GIVEN[] = {"homogeneousVectorAdd", "homogeneousVectorMagnitude", "matrix3fCopy"};
static const char *const TILES[] = {"getTileCoordinateForVerticalRay", "getTileCoordinateForHorizontalRay"};
static const char *const SHADE[] = {"shadeColor"};

void appendProvidedNames(Text *out)
{
    const char *const *lists[] = {LINALG_GIVEN, TILES, SHADE};
    int counts[] = {3, 2, 1};
    for (int l = 0; l < 3; l++)
        for (int i = 0; i < counts[l]; i++)
            textPrintf(out, "%s%s", l || i ? ", " : "", lists[l][i]);
}

/* How the judge calls each function: its arguments from the case c, its results into r (judge.inc's names). */
static const char *const CALLS[FUNCTION_COUNT] = {
    [FN_SUBTRACT] = "r->vec = %s(c->v1, c->v2)",
    [FN_SCALE] = "r->vec = %s(c->v1, c->s)",
    [FN_NORMALIZE] = "r->vec = %s(c->v1)",
    [FN_DOT] = "r->scalar = %s(c->v1, c->v2)",
    [FN_PROJECTION] = "r->vec = %s(c->v1, c->v2)",
    [FN_RECIPROCAL] = "r->vec = %s(c->v1, c->v2)",
    [FN_MATRIX_VECTOR] = "%s(&matrix, &r->v2)",
    [FN_SETUP] = "%s()",
    [FN_ROTATE] = "%s(&matrix)",
    [FN_RAY_DIRECTIONS] = "%s()",
    [FN_INITIAL_VERTICAL] = "r->vec = %s(c->v1, c->v2)",
    [FN_INITIAL_HORIZONTAL] = "r->vec = %s(c->v1, c->v2)",
    [FN_VERTICAL_STEP] = "r->vec = %s(c->v1)",
    [FN_HORIZONTAL_STEP] = "r->vec = %s(c->v1)",
    [FN_RAYCAST] = "r->ray = %s(c->ray, c->v2)",
    [FN_WALL_HEIGHT] = "r->scalar = %s(c->s)",
    [FN_UNDISTORTED_LENGTH] = "r->scalar = %s(c->ray)",
    [FN_UNTEXTURED_COLUMN] = "%s(c->x, c->top, c->length, c->color, c->illumination)",
    [FN_TEXTURED_COLUMN] = "%s(c->x, c->top, c->length, quizTestTexture(), c->textureCol, c->illumination)",
    [FN_TEXTURE_COLUMN] = "r->scalar = (float)%s(c->ray, c->v2)",
};

/* Twig would read "{{", "{%" and "{#" in a template as its own markup; C means the same with a space. */
static void appendWithoutTwig(Text *out, const char *text)
{
    for (; *text; text++) {
        textAppendBytes(out, text, 1);
        if (*text == '{' && (text[1] == '{' || text[1] == '%' || text[1] == '#'))
            textAppend(out, " ");
    }
}

void appendQuestionSupport(Text *out, const KitSources *kit, FunctionId function)
{
    Text c = {0};
    textAppend(&c, "\n/* ---- The kit's headers (the question needs only the function from you) ---- */\n");
    for (int i = 0; i < 6; i++)
        appendWithoutLocalIncludes(&c, kit->headers[i]);
    appendWithoutLocalIncludes(&c, kit->world);
    textAppend(&c, "\n/* ---- The kit's globals and provided functions ---- */\n#define KIT_PROVIDED\n");
    appendWithoutLocalIncludes(&c, kit->globals);
    textAppend(&c, "short WORLD_GRID[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];\n");
    appendLines(&c, kit->textures, "const Uint32 COLORS", "Uint32 *TEXTURES");
    static const char *const TEXEL[] = {"canvasTexel"};
    appendProvided(&c, kit->linalgGiven, LINALG_GIVEN, 3);
    appendProvided(&c, kit->grid, TILES, 2);
    appendProvided(&c, kit->gfx, SHADE, 1);
    textPrintf(&c, "\n/* ---- The other student functions, as the reference writes them (%s is yours) ---- */\n",
               STUDENT_FUNCTIONS[function].name);
    for (int file = 0; file < STUDENT_FILE_COUNT; file++) {
        const char *names[FUNCTION_COUNT];
        int count = 0;
        for (int f = 0; f < FUNCTION_COUNT; f++)
            if (f != (int)function && (int)STUDENT_FUNCTIONS[f].file == file)
                names[count++] = STUDENT_FUNCTIONS[f].name;
        if (count)
            appendProvided(&c, kit->reference[file], names, count);
    }
    textAppend(&c, "\n/* ---- The judge: each test's case and accepted answers come from the grader ---- */\n");
    appendJudgeDefinitions(&c);
    appendProvided(&c, kit->canvas, TEXEL, 1);
    textAppend(&c, "#define QUIZ_CALL(c, r) ");
    textPrintf(&c, CALLS[function], STUDENT_FUNCTIONS[function].name);
    textAppend(&c, "\n");
    textAppend(&c, kit->judge);
    appendWithoutTwig(out, c.data);
    textFree(&c);
}

static int appendFrom(Text *out, char *const *files, FunctionId function)
{
    return appendFunction(out, files[STUDENT_FUNCTIONS[function].file], STUDENT_FUNCTIONS[function].name, NULL);
}

int appendStub(Text *out, const KitSources *kit, FunctionId function)
{
    return appendFrom(out, kit->skeleton, function);
}

int appendReferenceAnswer(Text *out, const KitSources *kit, FunctionId function)
{
    return appendFrom(out, kit->reference, function);
}

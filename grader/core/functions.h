/*
 * functions.h - the student functions the grader knows: their names, the file
 * and stage each belongs to, and the signature the kit's headers give them,
 * all from the kit's one list (skeleton/tools/kit_api.def). The order of
 * FunctionId is the order of the report.
 */
#ifndef GRADER_FUNCTIONS_H
#define GRADER_FUNCTIONS_H

#include <stddef.h>

/* The graded student functions, in kit_api.def's order: Part 1's, then Part 2's. */
typedef enum {
#define PART1_FUNCTION(id, name, file, stage, call, returns, parameters) id,
#define PART2_FUNCTION(id, name, file, stage, call, returns, parameters) id,
#include "kit_api.def"
    FUNCTION_COUNT
} FunctionId;

/* The two parts of the assignment as flags, so that --part all is both. */
#define PART_1 1
#define PART_2 2
#define PARTS_ALL (PART_1 | PART_2)

typedef enum {
    STAGE_LINALG,
    STAGE_SETUP,
    STAGE_ROTATION,
    STAGE_RAYINIT,
    STAGE_STEPS,
    STAGE_RAYCAST,
    STAGE_HEIGHT,      /* Part 2 from here on */
    STAGE_UNTEXTURED,
    STAGE_TEXTURED,
    STAGE_TEXCOL,
    STAGE_COUNT
} StageId;

typedef enum { FILE_LINALG, FILE_PLAYER, FILE_RAYCASTER, FILE_RENDERER, STUDENT_FILE_COUNT } StudentFileId;

/*
 * How a probe calls a student function: which of the request's argument
 * fields it passes (the globals are set for every call and read back after
 * it), and what it reads afterwards beyond the returned value and the
 * globals. kit_api.def gives each function its shape; the probe holds one
 * caller per shape (probe.c's CALLERS), and the request carries only the
 * fields the shape passes.
 */
typedef enum {
    CALL_VECTORS_TO_VECTOR,           /* Vector3f f(v1, v2) */
    CALL_VECTOR_AND_SCALAR_TO_VECTOR, /* Vector3f f(v1, s) */
    CALL_VECTOR_TO_VECTOR,            /* Vector3f f(v1) */
    CALL_VECTORS_TO_SCALAR,           /* float f(v1, v2) */
    CALL_MATRIX_ON_VECTOR,            /* void f(&m, &v2): both read back */
    CALL_MATRIX_REPEATED,             /* void f(&m), repeat times: m read back */
    CALL_NO_ARGUMENTS,                /* void f(void) */
    CALL_NO_ARGUMENTS_SETS_RAYS,      /* void f(void); rays[] read back */
    CALL_RAY_AND_START_TO_RAY,        /* Ray f(ray, v2) */
    CALL_SCALAR_TO_SCALAR,            /* float f(s) */
    CALL_RAY_TO_SCALAR,               /* float f(ray) */
    CALL_RAY_AND_START_TO_INT,        /* int f(ray, v2), returned as the scalar */
    CALL_UNTEXTURED_COLUMN,           /* void f(x, top, length, color, illumination) on the probe's canvas */
    CALL_TEXTURED_COLUMN,             /* void f(x, top, length, the test texture, textureCol, illumination) */
    CALL_SHAPE_COUNT
} CallShape;

/* The argument fields of a request (protocol.h's ProbeCase) a shape passes, as flags. */
enum {
    PASSES_V1 = 1,
    PASSES_V2 = 2,
    PASSES_S = 4,
    PASSES_M = 8,
    PASSES_RAY = 16,
    PASSES_REPEAT = 32,
    PASSES_DRAW = 64
};

/* What a probe reads after the call besides the returned value and the globals. */
typedef enum { READS_NOTHING_MORE, READS_RAYS, READS_CANVAS } AfterCall;

typedef struct {
    int passes;              /* PASSES_ flags */
    AfterCall reads;
} CallShapeInfo;

extern const CallShapeInfo CALL_SHAPES[CALL_SHAPE_COUNT];

typedef struct {
    const char *name;        /* C name, e.g. "raycast" */
    StudentFileId file;      /* where the kit expects it */
    StageId stage;
    const char *signature;   /* as in the kit's header, for messages */
    int part;                /* PART_1 or PART_2, from the kit_api.def macro that lists it */
    CallShape call;          /* how a probe calls it */
} StudentFunction;

typedef struct {
    const char *id;          /* "linalg": the JSON id and the mark-scheme key */
    const char *title;       /* "Stage 1: linear algebra" */
    double defaultMarks;
} Stage;

extern const StudentFunction STUDENT_FUNCTIONS[FUNCTION_COUNT];
extern const Stage STAGES[STAGE_COUNT];
extern const char *const STUDENT_FILE_NAMES[STUDENT_FILE_COUNT];

/* Returns the function with that C name, or -1. */
int findStudentFunction(const char *name);

/* Returns the stage with that id, or -1. */
int findStage(const char *id);

/* The part a stage belongs to (its functions'): PART_1 or PART_2. */
int stagePart(int stage);

/* TRUE when the stage is in one of the parts (PART_ flags). */
int stageInParts(int stage, int parts);

/* TRUE when some function of the student file (a StudentFileId) is in a stage of the parts. */
int fileInParts(int file, int parts);

/* Takes "1", "2" or "all"; returns its PART_ flags, or -1. */
int parsePart(const char *text);

/* Writes the ids of the parts' stages, space-separated ("height untextured textured texcol"). */
void stageIdsOfParts(int parts, char *out, size_t size);

/* Writes the parts' stages with their default marks, comma-separated ("height 3, untextured 2, ..."). */
void stageMarksOfParts(int parts, char *out, size_t size);

/* TRUE for the functions that draw into screenBuffer (their probes lend them a guarded screen). */
int isDrawingFunction(FunctionId function);

/* What the probe reads after a call of the function beyond its returned value and the globals. */
AfterCall readAfterCall(FunctionId function);

/*
 * The student functions the reference's version of this one calls (a solution
 * written the handout's way calls the same). The self-check, where a stage runs
 * on the student's own earlier work, uses them to say "fix linalg first" rather
 * than pile up failures. Fills up to capacity of them; returns how many.
 */
int functionPrerequisites(FunctionId function, FunctionId *prerequisites, int capacity);

/* TRUE when function calls other, directly or through its other prerequisites. */
int functionLeansOn(FunctionId function, FunctionId other);

/* TRUE for the names of the functions and globals the engine provides (never graded). */
int isProvidedName(const char *name);

#endif

/*
 * functions.h - the student functions the grader knows: their names, the file
 * and stage each belongs to, and the signature the kit's headers give them,
 * all from the kit's one list (skeleton/tools/kit_api.def). The order of
 * FunctionId is the order of the report.
 */
#ifndef GRADER_FUNCTIONS_H
#define GRADER_FUNCTIONS_H

/* The graded student functions, in kit_api.def's order. */
typedef enum {
#define PART1_FUNCTION(id, name, file, stage, returns, parameters) id,
#include "kit_api.def"
    FUNCTION_COUNT
} FunctionId;

typedef enum {
    STAGE_LINALG,
    STAGE_SETUP,
    STAGE_ROTATION,
    STAGE_RAYINIT,
    STAGE_STEPS,
    STAGE_RAYCAST,
    STAGE_COUNT
} StageId;

typedef enum { FILE_LINALG, FILE_PLAYER, FILE_RAYCASTER, FILE_RENDERER, STUDENT_FILE_COUNT } StudentFileId;

typedef struct {
    const char *name;        /* C name, e.g. "raycast" */
    StudentFileId file;      /* where the kit expects it */
    StageId stage;
    const char *signature;   /* as in the kit's header, for messages */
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

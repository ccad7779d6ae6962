/*
 * protocol.h - what the grader and a probe say to each other.
 *
 * A probe is the child process that runs student code. It reads a request
 * from its standard input (a file the grader wrote: a header, then cases)
 * and writes records to file descriptor 3. Records are raw numbers only: the
 * grader compares them with its own expectations, so nothing the child sends
 * can be a mark. Both sides are built by the same compiler in the same build,
 * so the structs travel as they are.
 *
 * The request holds a call's input and nothing else: the globals and
 * arguments, and how to set the drawing functions' canvas up. Whatever the
 * grader compares against (expected values, palettes, intervals) stays in
 * the grader's TestCase, outside every type here, so that no student code
 * can find it in the probe's memory, files or descriptors
 * (tests/unit/probe_request_test.c searches every request for it).
 */
#ifndef GRADER_PROTOCOL_H
#define GRADER_PROTOCOL_H

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include "probe/canvas.h"
#include "core/functions.h"
#include "linalg.h"
#include "raycaster.h"

#define PROBE_MAGIC 0x52435052u /* "RCPR" */
#define PROBE_VERSION 3u
#define PROBE_RESULT_FD 3
#define PROBE_MESSAGE_LIMIT 512

typedef struct {
    uint32_t magic, version;
    uint32_t function;   /* FunctionId of the function under test */
    uint32_t caseCount;  /* cases that follow the header */
    uint32_t firstCase;  /* the probe skips cases before this one (a rerun after a crash) */
} ProbeRequestHeader;

/* Everything one call needs, and nothing more: the globals the function may read, then its arguments. */
typedef struct {
    Vector3f playerPos, playerDir, viewplaneDir;
    float distFromViewplane;
    Matrix3f clockwiseRotation, counterClockwiseRotation;
    short grid[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];
    Vector3f v1, v2;     /* vector arguments (rayVec, rayStart for the ray functions) */
    float s;             /* the scalar argument (calculateWallColumnHeight's rayLength) */
    Matrix3f m;          /* the matrix argument */
    Ray ray;             /* the ray of raycast, getUndistortedRayLength and getTextureColumnNumberForRay */
    int32_t repeat;      /* how many times to call (rotatePlayer's full turn); 0 means 1 */
    DrawCase draw;       /* the drawing functions' arguments and canvas (canvas.h) */
} ProbeCase;

/* The case as the probe of a function with these PASSES_ flags receives it: the globals, and zeros in place of
   every argument field the call is not given. */
static inline ProbeCase passedInput(const ProbeCase *input, int passes)
{
    ProbeCase sent;
    memset(&sent, 0, sizeof sent);
    sent.playerPos = input->playerPos;
    sent.playerDir = input->playerDir;
    sent.viewplaneDir = input->viewplaneDir;
    sent.distFromViewplane = input->distFromViewplane;
    memcpy(sent.clockwiseRotation, input->clockwiseRotation, sizeof(Matrix3f));
    memcpy(sent.counterClockwiseRotation, input->counterClockwiseRotation, sizeof(Matrix3f));
    memcpy(sent.grid, input->grid, sizeof sent.grid);
    if (passes & PASSES_V1)
        sent.v1 = input->v1;
    if (passes & PASSES_V2)
        sent.v2 = input->v2;
    if (passes & PASSES_S)
        sent.s = input->s;
    if (passes & PASSES_M)
        memcpy(sent.m, input->m, sizeof(Matrix3f));
    if (passes & PASSES_RAY)
        sent.ray = input->ray;
    if (passes & PASSES_REPEAT)
        sent.repeat = input->repeat;
    if (passes & PASSES_DRAW)
        sent.draw = input->draw;
    return sent;
}

/* Writes a request as the probe reads it: the header, then each case as passedInput gives it for the header's
   function. The runner sends exactly these bytes, and the tests search exactly these. Returns 0, or -1 when
   the file failed. */
static inline int writeProbeRequest(FILE *file, const ProbeRequestHeader *header, const ProbeCase *const *cases,
                                    int count)
{
    if (header->function >= FUNCTION_COUNT)
        return -1;
    int passes = CALL_SHAPES[STUDENT_FUNCTIONS[header->function].call].passes;
    int ok = fwrite(header, sizeof *header, 1, file) == 1;
    for (int i = 0; ok && i < count; i++) {
        ProbeCase sent = passedInput(cases[i], passes);
        ok = fwrite(&sent, sizeof sent, 1, file) == 1;
    }
    return ok ? 0 : -1;
}

/* What one call left behind: the globals and arguments after it, and its return value. */
typedef struct {
    Vector3f playerPos, playerDir, viewplaneDir;
    float distFromViewplane;
    Matrix3f clockwiseRotation, counterClockwiseRotation;
    Vector3f v2;         /* matrixVectorMultiply's *v after the call */
    Matrix3f m;          /* the matrix argument after the call */
    Vector3f vec;        /* a returned vector */
    float scalar;        /* a returned float (or int: getTextureColumnNumberForRay's column) */
    Ray ray;             /* raycast's returned ray */
    int32_t gridChanged; /* TRUE if WORLD_GRID differs from the case's grid after the call */
} ProbeResult;

typedef enum {
    RECORD_READY = 1,     /* loaded; the function is there; the sandbox is on */
    RECORD_LOAD_FAILED,   /* payload: a message (text, not trusted) */
    RECORD_RESULT,        /* payload: ProbeResult, then resultExtraBytes() more */
    RECORD_DONE           /* every case answered */
} RecordKind;

typedef struct {
    uint32_t magic;
    uint32_t kind;        /* RecordKind */
    uint32_t caseIndex;   /* for RECORD_RESULT */
    uint32_t length;      /* bytes of payload that follow */
} RecordHeader;

/* The bytes a result carries after its ProbeResult: rays[] for initializeRayDirections, the column
   (ColumnPixels) for the drawing functions, none for the others. */
static inline uint32_t resultExtraBytes(FunctionId function)
{
    AfterCall reads = readAfterCall(function);
    return reads == READS_RAYS     ? (uint32_t)(sizeof(Ray) * VIEWPLANE_LENGTH)
         : reads == READS_CANVAS   ? (uint32_t)sizeof(ColumnPixels)
                                   : 0;
}

#endif

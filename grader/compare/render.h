/*
 * render.h - playing a key script with some student files (or the
 * reference's) in the sandbox, and bringing back everything a comparison
 * needs: the pose after the script, every ray's direction, step vectors and
 * hit, and the two pictures.
 *
 * The render probe is the engine itself, with its student functions left
 * undefined so that they bind to whichever libraries it loads. It reports
 * each part as soon as it has it, so that code which crashes half-way still
 * leaves the parts before.
 */
#ifndef GRADER_RENDER_H
#define GRADER_RENDER_H

#include <stdint.h>
#include "player.h"
#include "raycaster.h"

#define RENDER_MAGIC 0x52435246u /* "RCRF" */
#define RENDER_PIXELS (WINDOW_WIDTH * WINDOW_HEIGHT)
#define STEP_KINDS 4              /* initial vertical, initial horizontal, vertical, horizontal */

typedef struct {
    uint32_t magic;
    uint32_t keysLength, mapLength; /* then the key script and the map text */
    uint32_t mapNameLength;         /* then the map's name, as its messages give it ("maps/x.txt:3:7: ..."),
                                       or none for the default map */
} RenderRequest;

typedef enum {
    RENDER_BEGIN = 1,   /* payload: none; caseIndex is the number of frames the script has */
    RENDER_FRAME,       /* payload: none; caseIndex is the frame played */
    RENDER_STATE,       /* RenderState */
    RENDER_DIRECTIONS,  /* Vector3f[VIEWPLANE_LENGTH] */
    RENDER_STEPS,       /* Vector3f[VIEWPLANE_LENGTH][STEP_KINDS] */
    RENDER_HITS,        /* Ray[VIEWPLANE_LENGTH] */
    RENDER_SCENE,       /* uint32_t[RENDER_PIXELS] */
    RENDER_MAP,         /* uint32_t[RENDER_PIXELS] */
    RENDER_DONE,
    RENDER_FAILED       /* payload: a message */
} RenderRecordKind;

typedef struct {
    Vector3f playerPos, playerDir, viewplaneDir;
    float distFromViewplane;
    Matrix3f clockwiseRotation, counterClockwiseRotation;
} RenderState;

typedef struct {
    int framesTotal, framesPlayed;
    int haveState, haveDirections, haveSteps, haveHits, haveScene, haveMap, finished;
    char failure[600];             /* why it stopped early, or "" */
    RenderState state;
    Vector3f directions[VIEWPLANE_LENGTH];
    Vector3f steps[VIEWPLANE_LENGTH][STEP_KINDS];
    Ray hits[VIEWPLANE_LENGTH];
    uint32_t scene[RENDER_PIXELS];
    uint32_t map[RENDER_PIXELS];
} RenderRun;

/*
 * Runs the render probe with the libraries, the key script and the map text
 * (NULL for the default map; an empty text is a map, and refused), named
 * mapName in a refusal (the file's path; NULL for "the map"). Fills *run with whatever it got; returns 0, or -1
 * with a message when the probe could not be started at all.
 */
int runRenderProbe(const char *probePath, const char *const *libraries, int libraryCount, const char *keys,
                   const char *mapText, const char *mapName, const char *workDir, RenderRun *run, char *error,
                   size_t errorSize);

#endif

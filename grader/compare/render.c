/*
 * render.c - starting the render probe and collecting what it reports.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "core/files.h"
#include "probe/protocol.h"
#include "compare/render.h"
#include "sandbox/sandbox.h"
#include "core/text_buffer.h"
#include "core/paths.h"
#include "core/limits.h"

static int writeRequest(const char *path, const char *keys, const char *map, const char *mapName)
{
    size_t keysLength = strlen(keys), mapLength = strlen(map), nameLength = strlen(mapName);
    RenderRequest request = {RENDER_MAGIC, (uint32_t)keysLength, (uint32_t)mapLength, (uint32_t)nameLength};
    Text data = {0};
    textAppendBytes(&data, (const char *)&request, sizeof request);
    textAppendBytes(&data, keys, keysLength);
    textAppendBytes(&data, map, mapLength);
    textAppendBytes(&data, mapName, nameLength);
    int status = writeFileAtomically(path, data.data, data.length);
    textFree(&data);
    return status;
}

/* The payload size each kind of record must have. */
static size_t expectedLength(uint32_t kind)
{
    switch (kind) {
    case RENDER_STATE: return sizeof(RenderState);
    case RENDER_DIRECTIONS: return sizeof(Vector3f) * VIEWPLANE_LENGTH;
    case RENDER_STEPS: return sizeof(Vector3f) * VIEWPLANE_LENGTH * STEP_KINDS;
    case RENDER_HITS: return sizeof(Ray) * VIEWPLANE_LENGTH;
    case RENDER_SCENE: case RENDER_MAP: return sizeof(uint32_t) * RENDER_PIXELS;
    default: return 0;
    }
}

static void *destination(RenderRun *run, uint32_t kind)
{
    switch (kind) {
    case RENDER_STATE: return &run->state;
    case RENDER_DIRECTIONS: return run->directions;
    case RENDER_STEPS: return run->steps;
    case RENDER_HITS: return run->hits;
    case RENDER_SCENE: return run->scene;
    case RENDER_MAP: return run->map;
    default: return NULL;
    }
}

static void markReceived(RenderRun *run, uint32_t kind)
{
    run->haveState |= kind == RENDER_STATE;
    run->haveDirections |= kind == RENDER_DIRECTIONS;
    run->haveSteps |= kind == RENDER_STEPS;
    run->haveHits |= kind == RENDER_HITS;
    run->haveScene |= kind == RENDER_SCENE;
    run->haveMap |= kind == RENDER_MAP;
}

/* Says what stopped a probe that ended without RENDER_DONE, and where. */
static void explainEnd(RenderRun *run, Child *child, ReadOutcome outcome)
{
    const char *during = run->haveMap ? "the end" : run->haveScene ? "drawing the map"
                       : run->haveHits ? "renderProjectedScene" : run->haveSteps ? "raycast"
                       : run->haveDirections ? "the step vector functions"
                       : run->haveState ? "initializeRayDirections" : NULL;
    char where[200];
    if (during)
        formatText(where, sizeof where, "in %s, after the key script", during);
    else if (run->framesPlayed == 0)
        formatText(where, sizeof where, "while setting up, before the first frame");
    else
        formatText(where, sizeof where, "while playing the key script (after frame %d of %d)", run->framesPlayed,
                   run->framesTotal);
    if (outcome == READ_TIMEOUT) {
        killChild(child);
        formatText(run->failure, sizeof run->failure, "the code stopped answering %s: an endless loop?", where);
        return;
    }
    int timedOut;
    waitForChild(child, monotonicSeconds() + REAP_SECONDS, NULL, &timedOut);
    char how[160];
    describeWaitStatus(child->status, how, sizeof how);
    formatText(run->failure, sizeof run->failure, "the code %s %s",
               WIFEXITED(child->status) ? "ended the program (exit?)" : how, where);
}

int runRenderProbe(const char *probePath, const char *const *libraries, int libraryCount, const char *keys,
                   const char *mapText, const char *mapName, const char *workDir, RenderRun *run, char *error,
                   size_t errorSize)
{
    memset(run, 0, sizeof *run);
    char request[PATH_LIMIT];
    formatPath(request, sizeof request, "%s/render-request.bin", workDir);
    const char *name = !mapText ? "" : mapName ? mapName : "the map";
    if (writeRequest(request, keys ? keys : "", mapText ? mapText : "", name) != 0) {
        formatText(error, errorSize, "cannot write %s: %s", request, strerror(errno));
        return -1;
    }
    int input = open(request, O_RDONLY | O_CLOEXEC);
    char *argv[16];
    int argc = 0;
    argv[argc++] = "render-probe";
    for (int i = 0; i < libraryCount && argc < 15; i++)
        argv[argc++] = (char *)libraries[i];
    argv[argc] = NULL;
    SpawnSpec spec;
    memset(&spec, 0, sizeof spec);
    spec.path = probePath;
    spec.argv = argv;
    spec.workDir = workDir;
    spec.stdinFd = input;
    spec.outputFd = -1;
    spec.wantResultPipe = 1;
    spec.limits.cpuSeconds = RENDER_SECONDS;
    spec.limits.memoryBytes = RENDER_MEMORY_BYTES;
    spec.limits.openFiles = RENDER_OPEN_FILES;
    spec.confinement = CONFINE_PROBE;
    Child child;
    int started = spawnChild(&spec, &child, error, errorSize);
    if (input >= 0)
        close(input);
    unlink(request);
    if (started != 0)
        return -1;
    double deadline = monotonicSeconds() + RENDER_SECONDS;
    for (;;) {
        RecordHeader header;
        double recordDeadline = monotonicSeconds() + RENDER_RECORD_SECONDS;
        ReadOutcome outcome = readFromChild(&child, &header, sizeof header,
                                            recordDeadline < deadline ? recordDeadline : deadline, NULL);
        if (outcome != READ_OK) {
            explainEnd(run, &child, outcome);
            break;
        }
        if (header.magic != RENDER_MAGIC) {
            formatText(run->failure, sizeof run->failure, "the result channel was corrupted: the code wrote to "
                       "file descriptor 3");
            break;
        }
        if (header.kind == RENDER_DONE) {
            run->finished = 1;
            break;
        }
        if (header.kind == RENDER_BEGIN && header.length == 0) {
            run->framesTotal = (int)header.caseIndex;
            continue;
        }
        if (header.kind == RENDER_FRAME && header.length == 0) {
            run->framesPlayed = (int)header.caseIndex;
            continue;
        }
        if (header.kind == RENDER_FAILED && header.length < sizeof run->failure) {
            char message[sizeof run->failure];
            memset(message, 0, sizeof message);
            if (readFromChild(&child, message, header.length, deadline, NULL) == READ_OK) {
                for (char *c = message; *c; c++)
                    if (*c < 0x20 || *c > 0x7e)
                        *c = '?';
                formatText(run->failure, sizeof run->failure, "%s", message);
            }
            break;
        }
        void *into = destination(run, header.kind);
        if (!into || header.length != expectedLength(header.kind) ||
            readFromChild(&child, into, header.length, deadline, NULL) != READ_OK) {
            formatText(run->failure, sizeof run->failure, "the result channel was corrupted or cut short");
            break;
        }
        markReceived(run, header.kind);
    }
    killChild(&child);
    return 0;
}

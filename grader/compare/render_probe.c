/*
 * render_probe.c - the engine as a probe: plays a key script with the
 * student functions of the libraries it is given, then reports the pose,
 * the rays and the pictures on file descriptor 3 (see render.h).
 *
 * Like the grader's probes it loads the libraries (checked to run nothing
 * while loading), locks itself down with seccomp, and only then calls
 * student code.
 */
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "probe/channel.h"
#include "world.h"
#include "probe/protocol.h"
#include "compare/render.h"
#include "renderer.h"
#include "sandbox/seccomp.h"
#include "session.h"

static void sendRecord(RenderRecordKind kind, uint32_t index, const void *payload, uint32_t length)
{
    RecordHeader header = {RENDER_MAGIC, kind, index, length};
    if (writeAllTo(PROBE_RESULT_FD, &header, sizeof header) != 0 || writeAllTo(PROBE_RESULT_FD, payload, length) != 0)
        _exit(3);
    fflush(NULL); /* the student's own prints, before anything else can go wrong */
}

static void fail(const char *what, const char *detail)
{
    char message[PROBE_MESSAGE_LIMIT];
    snprintf(message, sizeof message, "%s%s", what, detail ? detail : "");
    sendRecord(RENDER_FAILED, 0, message, (uint32_t)strlen(message));
    _exit(0);
}

static char *readExactly(size_t length)
{
    /* Not memory.h's: this is the sandboxed probe, whose NULL main reports to the grader over the channel. */
    char *data = calloc(length + 1, 1);

    if (data && readAllFrom(0, data, length) != 0) {
        free(data);
        return NULL;
    }
    return data;
}

static void sendState(void)
{
    RenderState state;
    state.playerPos = playerPos;
    state.playerDir = playerDir;
    state.viewplaneDir = viewplaneDir;
    state.distFromViewplane = distFromViewplane;
    memcpy(state.clockwiseRotation, clockwiseRotation, sizeof(Matrix3f));
    memcpy(state.counterClockwiseRotation, counterClockwiseRotation, sizeof(Matrix3f));
    sendRecord(RENDER_STATE, 0, &state, sizeof state);
}

/* The final frame, taken apart so that each stage's output is seen on its own. */
static void sendFinalFrame(void)
{
    static Vector3f directions[VIEWPLANE_LENGTH];
    static Vector3f steps[VIEWPLANE_LENGTH][STEP_KINDS];
    static uint32_t pixels[RENDER_PIXELS];
    sendState();
    initializeRayDirections();
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        directions[n] = rays[n].vec;
    sendRecord(RENDER_DIRECTIONS, 0, directions, sizeof directions);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        steps[n][0] = findInitialVerticalRayStepVector(directions[n], playerPos);
        steps[n][1] = findInitialHorizontalRayStepVector(directions[n], playerPos);
        steps[n][2] = findVerticalRayStepVector(directions[n]);
        steps[n][3] = findHorizontalRayStepVector(directions[n]);
    }
    sendRecord(RENDER_STEPS, 0, steps, sizeof steps);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        rays[n] = raycast(rays[n], playerPos);
    sendRecord(RENDER_HITS, 0, rays, sizeof rays);
    renderView(VIEW_SCENE, 1, pixels);
    sendRecord(RENDER_SCENE, 0, pixels, sizeof pixels);
    renderView(VIEW_MAP, 1, pixels);
    sendRecord(RENDER_MAP, 0, pixels, sizeof pixels);
}

int main(int argc, char **argv)
{
    RenderRequest request;
    char *header = readExactly(sizeof request);
    if (!header)
        fail("the render probe was started wrongly", NULL);
    memcpy(&request, header, sizeof request);
    if (request.magic != RENDER_MAGIC || request.keysLength > (1u << 20) || request.mapLength > (1u << 20) ||
        request.mapNameLength > 4096)
        fail("the render probe was started wrongly", NULL);
    char *keys = readExactly(request.keysLength), *map = readExactly(request.mapLength);
    char *mapName = readExactly(request.mapNameLength);
    char error[4400];
    if (!keys || !map || !mapName)
        fail("the render probe's request is short", NULL);
    long frames = validateKeyScript(keys, error, sizeof error);
    if (frames < 0)
        fail(error, NULL);
    if (request.mapNameLength && parseWorldMap(map, request.mapLength, mapName, error, sizeof error) != 0)
        fail(error, NULL);
    for (int i = 1; i < argc; i++)
        if (!dlopen(argv[i], RTLD_LAZY | RTLD_GLOBAL)) {
            const char *why = dlerror();
            fail("cannot load the compiled code: ", why ? why : "unknown error");
        }
    if (installLockdownFilter() != 0 && seccompAvailable())
        fail("cannot lock the sandbox down: ", strerror(errno));

    sendRecord(RENDER_BEGIN, (uint32_t)frames, NULL, 0);
    prepareTextures();
    setupRaycaster();
    setupPlayer();
    updateRaycaster();
    size_t cursor = 0;
    FrameControls frame;
    for (uint32_t played = 1; readKeyFrame(keys, &cursor, &frame, error, sizeof error) == 1; played++) {
        playFrame(frame);
        sendRecord(RENDER_FRAME, played, NULL, 0);
    }
    sendFinalFrame();
    sendRecord(RENDER_DONE, 0, NULL, 0);
    _exit(0);
}

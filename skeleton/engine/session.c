/*
 * session.c - a game session: the start, the frame loop and the views.
 */
#include <stdio.h>
#include <string.h>
#include "guard.h"
#include "map.h"
#include "player.h"
#include "raycaster.h"
#include "renderer.h"
#include "session.h"
#include "window.h"

static int castingRays = TRUE;

void setRayCasting(int on)
{
    castingRays = on;
}

/* The frame's rays: directions only, or cast to the walls (see setRayCasting). */
static void updateRays(void)
{
    if (castingRays)
        updateRaycaster();
    else
        initializeRayDirections();
}

void startSession(void)
{
    prepareTextures();
    noteStudentCall("setupRaycaster", -1);
    setupRaycaster();
    noteStudentCall(NULL, -1);
    setupPlayer();
    updateRays();
}

void playFrame(FrameControls controls)
{
    if (controls.toggleTextures)
        texturesOn = !texturesOn;
    if (controls.toggleFisheye)
        distortion = !distortion;
    movingForward = controls.forward;
    movingBack = controls.back;
    turningLeft = controls.turnLeft;
    turningRight = controls.turnRight;
    playerIsRunning = controls.running;
    updatePlayer();
    updateRays();
}

/* Takes a key; adds it to the frame. Returns FALSE for a character that is not a key. */
static int addKey(FrameControls *frame, char key)
{
    switch (key) {
    case 'W': frame->running = TRUE; /* fall through */
    case 'w': frame->forward = TRUE; return TRUE;
    case 'S': frame->running = TRUE; /* fall through */
    case 's': frame->back = TRUE; return TRUE;
    case 'A': frame->running = TRUE; /* fall through */
    case 'a': frame->turnLeft = TRUE; return TRUE;
    case 'D': frame->running = TRUE; /* fall through */
    case 'd': frame->turnRight = TRUE; return TRUE;
    case 't': frame->toggleTextures = TRUE; return TRUE;
    case 'f': frame->toggleFisheye = TRUE; return TRUE;
    case '.': return TRUE;
    default: return FALSE;
    }
}

static int refuseKey(const char *script, size_t at, char *error, size_t errorSize)
{
    unsigned char c = (unsigned char)script[at];
    if (c == '[')
        snprintf(error, errorSize, "--keys: '[' at position %zu is never closed", at + 1);
    else if (c == ']')
        snprintf(error, errorSize, "--keys: ']' at position %zu closes nothing", at + 1);
    else if (c >= 0x21 && c < 0x7f)
        snprintf(error, errorSize,
                 "--keys: '%c' at position %zu is not a key (keys: w s a d, W S A D running, . t f, [..])",
                 c, at + 1);
    else
        snprintf(error, errorSize, "--keys: byte 0x%02x at position %zu is not a key", c, at + 1);
    return -1;
}

int readKeyFrame(const char *script, size_t *cursor, FrameControls *frame, char *error,
                 size_t errorSize)
{
    memset(frame, 0, sizeof *frame);
    size_t at = *cursor;
    if (script[at] == '\0')
        return 0;
    if (script[at] != '[') {
        if (!addKey(frame, script[at]))
            return refuseKey(script, at, error, errorSize);
        *cursor = at + 1;
        return 1;
    }
    size_t open = at++;
    while (script[at] != ']') {
        if (script[at] == '\0')
            return refuseKey(script, open, error, errorSize);
        if (script[at] == '[') {
            snprintf(error, errorSize, "--keys: '[' at position %zu opens a group inside a group", at + 1);
            return -1;
        }
        if (!addKey(frame, script[at]))
            return refuseKey(script, at, error, errorSize);
        at++;
    }
    *cursor = at + 1;
    return 1;
}

long validateKeyScript(const char *script, char *error, size_t errorSize)
{
    size_t cursor = 0;
    long frames = 0;
    FrameControls frame;
    int read;
    while ((read = readKeyFrame(script, &cursor, &frame, error, errorSize)) == 1)
        frames++;
    return read < 0 ? -1 : frames;
}

int parseViewName(const char *name, ViewKind *view)
{
    static const ViewKind kinds[] = {VIEW_SCENE, VIEW_MAP, VIEW_BOTH};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        if (strcmp(name, viewName(kinds[i])) == 0) {
            *view = kinds[i];
            return 0;
        }
    }
    return -1;
}

const char *viewName(ViewKind view)
{
    return view == VIEW_SCENE ? "scene" : view == VIEW_MAP ? "map" : "both";
}

int viewWidth(ViewKind view)
{
    return view == VIEW_BOTH ? 2 * WINDOW_WIDTH : WINDOW_WIDTH;
}

int viewHeight(ViewKind view)
{
    (void)view;
    return WINDOW_HEIGHT;
}

/* Copies a WINDOW_WIDTH x WINDOW_HEIGHT picture into the view at column offset left. */
static void copyPanel(Uint32 *view, int viewWidthPixels, int left, const Uint32 *panel)
{
    for (int y = 0; y < WINDOW_HEIGHT; y++)
        memcpy(view + (size_t)y * viewWidthPixels + left, panel + (size_t)y * WINDOW_WIDTH,
               WINDOW_WIDTH * sizeof *panel);
}

/*
 * The scene is screenBuffer after renderProjectedScene, read directly rather
 * than from the window, so that a 2015 renderProjectedScene that never called
 * displayFullscreenTexture still shows. The map is renderOverheadMap's window.
 */
void renderView(ViewKind view, float rayScale, Uint32 *pixels)
{
    static Uint32 panel[WINDOW_WIDTH * WINDOW_HEIGHT];
    int width = viewWidth(view);
    setWindowTarget(panel, WINDOW_WIDTH, WINDOW_HEIGHT);
    if (view != VIEW_MAP) {
        for (int i = 0; i < WINDOW_WIDTH * WINDOW_HEIGHT; i++)
            screenBuffer[i] = RGBtoABGR(0, 0, 0);
        renderProjectedScene();
        copyPanel(pixels, width, 0, screenBuffer);
    }
    if (view != VIEW_SCENE) {
        clearRenderer();
        setOverheadRayScale(rayScale);
        renderOverheadMap();
        copyPanel(pixels, width, view == VIEW_BOTH ? WINDOW_WIDTH : 0, panel);
    }
    presentRenderer();
}

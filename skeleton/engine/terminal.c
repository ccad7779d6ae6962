/*
 * terminal.c - plays the ray caster in a terminal: the frame loop, which
 * sleeps until a key, a signal or the next frame is due, plays the frame and
 * draws it.
 *
 * Its two halves are beside it: terminal_input.c takes the terminal into raw
 * mode, gives it back on every way out and reads the keys; terminal_output.c
 * lays the view out in the window and draws it with half-block characters.
 */
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "373assignment.h"
#include "guard.h"
#include "session.h"
#include "terminal.h"
#include "terminal_input.h"
#include "terminal_output.h"

/* ---- The viewer ---- */

/* The game moves a fixed step a frame, so a fixed frame rate keeps its speed the same everywhere. */
#define FRAME_SECONDS (1.0 / 40)

typedef struct {
    double lastFrameAt;
    double meanInterval; /* 0 until measured */
} FrameRate;

typedef struct {
    ViewKind view;
    float rayScale;
    Keyboard keys;
    Screen screen;
    FrameRate rate;
    double nextFrameAt;
    int running;
    int moreFramesWanted; /* the last frame was not the end of a run of frames */
    int redrawWanted;
    const char *failure; /* why playing stopped, when it failed */
    char stopped[512];   /* the failure, when student code did not return (guard.h) */
} Viewer;

static ViewKind nextView(ViewKind view)
{
    return view == VIEW_SCENE ? VIEW_MAP : view == VIEW_MAP ? VIEW_BOTH : VIEW_SCENE;
}

static int controlsChangeTheGame(FrameControls controls)
{
    return controls.forward || controls.back || controls.turnLeft || controls.turnRight ||
           controls.toggleTextures || controls.toggleFisheye;
}

/* Lays the view out for the terminal's current size; a terminal too small to show the game pauses it.
   Returns 0, or -1 out of memory. */
static int fitToTerminal(Viewer *viewer)
{
    int failed = fitScreenToTerminal(&viewer->screen, viewer->view);
    viewer->keys.paused = viewer->screen.layout.tooSmall;
    if (viewer->keys.paused)
        forgetHeldKeys(&viewer->keys);
    return failed;
}

/* Acts on what the keys just read asked the viewer for: the next view (laid out anew, since each
   view has its own shape), a redraw. Returns 0, or -1 out of memory. */
static int takeKeyRequests(Viewer *viewer)
{
    int viewChanged = viewer->keys.viewPresses > 0;
    for (; viewer->keys.viewPresses > 0; viewer->keys.viewPresses--)
        viewer->view = nextView(viewer->view);
    if (viewer->keys.redrawWanted || viewChanged)
        viewer->redrawWanted = 1;
    viewer->keys.redrawWanted = 0;
    return viewChanged ? fitToTerminal(viewer) : 0;
}

/* ---- The frame loop ---- */

static double secondsNow(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + now.tv_nsec / 1e9;
}

/* Only a frame that follows one which wanted more frames measures the pace; one after a rest does not. */
static void countFrame(FrameRate *rate, double now, int continuesARun)
{
    double interval = now - rate->lastFrameAt;
    rate->lastFrameAt = now;
    if (!continuesARun || interval <= 0)
        return;
    rate->meanInterval =
        rate->meanInterval > 0 ? 0.9 * rate->meanInterval + 0.1 * interval : interval;
}

/* A frame is wanted for a change on screen or a key held; otherwise the loop sleeps. */
static int wantsFrame(const Viewer *viewer, double now)
{
    return viewer->redrawWanted || keysWantFrames(&viewer->keys, now);
}

static int frameIsDue(const Viewer *viewer, double now)
{
    return wantsFrame(viewer, now) && now >= viewer->nextFrameAt;
}

/* Keeps to the frame rate, but after a rest or a slow frame starts again from now rather than catching up. */
static void scheduleNextFrame(Viewer *viewer, double now)
{
    viewer->nextFrameAt += FRAME_SECONDS;
    if (viewer->nextFrameAt <= now)
        viewer->nextFrameAt = now + FRAME_SECONDS;
}

static int fail(Viewer *viewer, const char *why)
{
    viewer->failure = why;
    return -1;
}

/* One frame's student code: the game's step when the controls change it, and the drawing. */
typedef struct {
    Viewer *viewer;
    FrameControls controls;
    int play;
} FrameJob;

static void playAndComposeStep(void *job)
{
    FrameJob *frame = job;
    Viewer *viewer = frame->viewer;
    if (frame->play)
        playFrame(frame->controls);
    composeFrame(&viewer->screen, viewer->view, viewer->rayScale, viewer->running, viewer->rate.meanInterval);
}

static int playAndDrawFrame(Viewer *viewer, double now)
{
    FrameJob frame = {viewer, {0}, 0};
    if (!viewer->screen.layout.tooSmall) {
        frame.controls = controlsForFrame(&viewer->keys, now);
        viewer->running = frame.controls.running;
        frame.play = controlsChangeTheGame(frame.controls);
    }
    countFrame(&viewer->rate, now, viewer->moreFramesWanted);
    /* A frame that never ends ends the game: the terminal is given back, and the message says where it stuck. */
    char message[sizeof viewer->stopped - 40];
    if (runGuarded(playAndComposeStep, &frame, message, sizeof message) != 0) {
        snprintf(viewer->stopped, sizeof viewer->stopped, "a frame of the game: %s", message);
        return fail(viewer, viewer->stopped);
    }
    viewer->redrawWanted = 0;
    scheduleNextFrame(viewer, now);
    viewer->moreFramesWanted = wantsFrame(viewer, secondsNow());
    if (viewer->screen.out.outOfMemory)
        return fail(viewer, "out of memory");
    if (writeAll(STDOUT_FILENO, viewer->screen.out.bytes, viewer->screen.out.length) != 0)
        return fail(viewer, "cannot write to the terminal");
    return 0;
}

/* Acts on what the signal handlers noted: a continue after Ctrl-Z, a resize. */
static int handleArrivedSignals(Viewer *viewer)
{
    int resized;
    if (takeArrivedSignals(&resized) != 0)
        return fail(viewer, "cannot set up the terminal again after Ctrl-Z");
    if (resized) {
        if (fitToTerminal(viewer) != 0)
            return fail(viewer, "out of memory");
        viewer->redrawWanted = 1;
    }
    return 0;
}

static double earlier(double a, double b)
{
    return a < b ? a : b;
}

/* How long poll may sleep: until the next wanted frame or a stale ESC, or for ever (-1). */
static int millisecondsToWait(const Viewer *viewer, double now)
{
    double deadline = -1;
    if (wantsFrame(viewer, now))
        deadline = viewer->nextFrameAt;
    double escapeDeadline = staleSequenceDeadline(&viewer->keys);
    if (escapeDeadline >= 0)
        deadline = deadline < 0 ? escapeDeadline : earlier(deadline, escapeDeadline);
    if (deadline < 0)
        return -1;
    double wait = (deadline - now) * 1000.0;
    /* Rounded up, so the loop never wakes a moment early and spins. */
    return wait <= 0 ? 0 : (int)wait + 1;
}

/* Sleeps until a key, a signal or the next deadline. Returns 0, or -1 when playing must stop. */
static int waitForInput(Viewer *viewer, double now)
{
    struct pollfd watched[2] = {{STDIN_FILENO, POLLIN, 0}, {signalDescriptor(), POLLIN, 0}};
    int ready = poll(watched, 2, millisecondsToWait(viewer, now));
    if (ready < 0)
        return errno == EINTR ? 0 : fail(viewer, "cannot read the keyboard");
    now = secondsNow();
    if (watched[0].revents & POLLIN) {
        if (readKeys(&viewer->keys, now) != 0)
            return fail(viewer, "the terminal has gone");
    } else if (watched[0].revents & (POLLHUP | POLLERR | POLLNVAL)) {
        return fail(viewer, "the terminal has gone");
    }
    giveUpOnStaleSequence(&viewer->keys, now);
    if (takeKeyRequests(viewer) != 0)
        return fail(viewer, "out of memory");
    return 0;
}

static int playUntilQuit(Viewer *viewer)
{
    while (!viewer->keys.quitRequested) {
        if (handleArrivedSignals(viewer) != 0)
            return -1;
        double now = secondsNow();
        if (frameIsDue(viewer, now)) {
            if (playAndDrawFrame(viewer, now) != 0)
                return -1;
            continue;
        }
        if (!wantsFrame(viewer, now))
            viewer->moreFramesWanted = FALSE; /* the run of frames is over: what comes next is a rest */
        if (waitForInput(viewer, now) != 0)
            return -1;
    }
    return 0;
}

/* Sets up everything but the terminal. Returns 0, or -1 out of memory. */
static int prepareViewer(Viewer *viewer, ViewKind view, float rayScale)
{
    memset(viewer, 0, sizeof *viewer);
    viewer->view = view;
    viewer->rayScale = rayScale;
    viewer->redrawWanted = 1;
    forgetHeldKeys(&viewer->keys);
    return prepareScreen(&viewer->screen) == 0 && fitToTerminal(viewer) == 0 ? 0 : -1;
}

static void releaseViewer(Viewer *viewer)
{
    releaseScreen(&viewer->screen);
}

int runTerminalViewer(ViewKind view, float rayScale)
{
    Viewer viewer;
    if (prepareViewer(&viewer, view, rayScale) != 0) {
        releaseViewer(&viewer);
        fprintf(stderr, "raycaster: out of memory\n");
        return 1;
    }
    if (setUpTerminal() != 0) {
        releaseViewer(&viewer);
        return 1;
    }
    int played = playUntilQuit(&viewer);
    tearDownTerminal();
    releaseViewer(&viewer);
    if (played != 0) {
        fprintf(stderr, "raycaster: %s\n", viewer.failure);
        return 1;
    }
    return 0;
}

/*
 * main.c - the viewer's command line: play in a terminal, render a PNG, or time frames.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "map.h"
#include "world.h"
#include "player.h"
#include "raycaster.h"
#include "renderer.h"
#include "guard.h"
#include "png.h"
#include "session.h"
#include "terminal.h"

#define USAGE "usage: raycaster [--png FILE] [--view scene|map|both] [--keys KEYS] [--map FILE]\n" \
              "                 [--ray-scale K] [--no-cast] [--print-state] [--bench N] [--help]\n"

static const char HELP[] =
    "raycaster - the COMPSCI 373 ray caster: a 2D grid world drawn in 3D.\n"
    "\n" USAGE
    "\n"
    "With no --png or --bench it plays in this terminal (24-bit colour, half-block\n"
    "characters, scaled to the window):\n"
    "  arrows or w a s d   move and turn          shift+letter or r   run (r toggles)\n"
    "  m                   next view: scene, map, both\n"
    "  t                   textures on/off        f   fisheye correction on/off\n"
    "  q or Ctrl-C         quit (the terminal is always restored)\n"
    "\n"
    "Options:\n"
    "  --png FILE        play the key script, render the view, write it as a PNG, exit 0\n"
    "  --view V          scene (3D, 640x480), map (from above, 640x480) or both\n"
    "                    (side by side, 1280x480); default both\n"
    "  --keys KEYS       a key script, one character a frame, played before rendering:\n"
    "                      w s a d  forward, back, turn left, turn right\n"
    "                      W S A D  the same, running     .  a frame with no key\n"
    "                      t f      toggle textures / fisheye correction\n"
    "                      [wa]     keys held together for one frame\n"
    "                    e.g. --keys wwwwwaaaaa walks 5 frames, then turns left 15 degrees\n"
    "  --map FILE        load a map instead of the built-in one: 10 lines of 10 of\n"
    "                      . empty   P start   R G B W walls (or 0 1 2 3 4)\n"
    "                    ';' starts a comment line; the border must be walls; one P\n"
    "  --ray-scale K     draw each ray on the map K times its length (default 1);\n"
    "                    50 shows the unit rays of stage 4\n"
    "  --no-cast         spread the rays but do not cast them (stage 4's view, even once\n"
    "                    raycast works; try it with --ray-scale 50)\n"
    "  --print-state     after the key script, print the player's position and directions\n"
    "  --bench N         time N frames of the textured scene (cast and draw) and print fps\n"
    "  --help            this text\n"
    "\n"
    "Exit status: 0 done, 2 bad arguments, map, or no terminal, 1 an I/O failure.\n";

typedef struct {
    const char *pngPath;
    const char *keys;
    const char *mapPath;
    ViewKind view;
    float rayScale;
    long benchFrames;
    int printState;
    int noCast;
} Options;

static int usageError(const char *message, const char *detail)
{
    fprintf(stderr, "raycaster: %s%s\n%sTry 'raycaster --help' for more.\n", message, detail,
            USAGE);
    return 2;
}

/* Takes the text of a number; returns 0 and sets *value when it is all a number in range. */
static int parseNumber(const char *text, double low, double high, double *value)
{
    char *end;
    errno = 0;
    double parsed = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !(parsed >= low && parsed <= high))
        return -1;
    *value = parsed;
    return 0;
}

/* Fills *options from argv; returns 0, 1 after printing --help, or 2 after a usage error. */
static int parseOptions(int argc, char **argv, Options *options)
{
    options->view = VIEW_BOTH;
    options->rayScale = 1.0f;
    options->keys = "";
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            fputs(HELP, stdout);
            return 1;
        }
        if (strcmp(arg, "--print-state") == 0) {
            options->printState = 1;
            continue;
        }
        if (strcmp(arg, "--no-cast") == 0) {
            options->noCast = 1;
            continue;
        }
        static const char *const WITH_VALUE[] = {"--png", "--view", "--keys", "--map",
                                                 "--ray-scale", "--bench"};
        int known = 0;
        for (size_t k = 0; k < sizeof WITH_VALUE / sizeof WITH_VALUE[0]; k++)
            known |= strcmp(arg, WITH_VALUE[k]) == 0;
        if (!known)
            return usageError("unknown argument ", arg);
        if (i + 1 >= argc)
            return usageError(arg, " needs a value");
        const char *value = argv[++i];
        double number;
        if (strcmp(arg, "--png") == 0) {
            options->pngPath = value;
        } else if (strcmp(arg, "--keys") == 0) {
            options->keys = value;
        } else if (strcmp(arg, "--map") == 0) {
            options->mapPath = value;
        } else if (strcmp(arg, "--view") == 0) {
            if (parseViewName(value, &options->view) != 0)
                return usageError("--view takes scene, map or both, not ", value);
        } else if (strcmp(arg, "--ray-scale") == 0) {
            if (parseNumber(value, 1e-3, 1e6, &number) != 0)
                return usageError("--ray-scale takes a number from 0.001 to 1000000, not ", value);
            options->rayScale = (float)number;
        } else {
            if (parseNumber(value, 1, 1e9, &number) != 0 || number != (long)number)
                return usageError("--bench takes a whole number of frames from 1, not ", value);
            options->benchFrames = (long)number;
        }
    }
    if (options->benchFrames && options->pngPath)
        return usageError("--bench and --png do not go together", "");
    return 0;
}

static double secondsNow(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return now.tv_sec + now.tv_nsec / 1e9;
}

/* The steps a run is made of, each run through runGuarded so that student code that never returns is stopped. */
static void startStep(void *unused)
{
    (void)unused;
    startSession();
}

static void frameStep(void *controls)
{
    playFrame(*(const FrameControls *)controls);
}

static void benchFrameStep(void *controls)
{
    playFrame(*(const FrameControls *)controls);
    renderProjectedScene();
}

typedef struct {
    ViewKind view;
    float rayScale;
    uint32_t *pixels;
} RenderJob;

static void renderStep(void *job)
{
    const RenderJob *render = job;
    renderView(render->view, render->rayScale, render->pixels);
}

/*
 * Takes the key script. Starts the session and plays the script, each frame
 * guarded. Returns 0, or -1 after saying which frame was stopped (the frames
 * after it are not played).
 */
static int playGuarded(const char *keys)
{
    char message[512];
    if (runGuarded(startStep, NULL, message, sizeof message) != 0) {
        fprintf(stderr, "raycaster: setting up: %s\n", message);
        return -1;
    }
    size_t cursor = 0;
    FrameControls frame;
    char ignored[8];
    for (long number = 1; readKeyFrame(keys, &cursor, &frame, ignored, sizeof ignored) == 1; number++) {
        if (runGuarded(frameStep, &frame, message, sizeof message) != 0) {
            fprintf(stderr, "raycaster: frame %ld of the key script: %s\n", number, message);
            return -1;
        }
    }
    return 0;
}

/* Times frames of the textured scene: each turns the player a step, casts and draws. */
static int runBenchmark(long frames)
{
    FrameControls turn = {0};
    turn.turnLeft = 1;
    texturesOn = TRUE;
    char message[512];
    double start = secondsNow();
    for (long i = 0; i < frames; i++) {
        if (runGuarded(benchFrameStep, &turn, message, sizeof message) != 0) {
            fprintf(stderr, "raycaster: frame %ld of the benchmark: %s\n", i + 1, message);
            return 1;
        }
    }
    double elapsed = secondsNow() - start;
    printf("bench: %ld frames of the textured %dx%d scene in %.3f s: %.0f fps\n", frames,
           WINDOW_WIDTH, WINDOW_HEIGHT, elapsed, elapsed > 0 ? frames / elapsed : 0.0);
    return 0;
}

/* Renders the view and writes the PNG. Returns 0; 1 when the drawing was stopped or the file cannot be written. */
static int writeFrame(const Options *options)
{
    int width = viewWidth(options->view), height = viewHeight(options->view);
    uint32_t *pixels = malloc((size_t)width * height * sizeof *pixels);
    if (!pixels) {
        fprintf(stderr, "raycaster: out of memory\n");
        return 1;
    }
    RenderJob job = {options->view, options->rayScale, pixels};
    char message[512];
    int stopped = runGuarded(renderStep, &job, message, sizeof message) != 0;
    if (stopped)
        fprintf(stderr, "raycaster: drawing the %s view: %s\n", viewName(options->view), message);
    int failed = pngWrite(options->pngPath, pixels, width, height);
    int savedErrno = errno;
    free(pixels);
    if (failed) {
        fprintf(stderr, "raycaster: cannot write %s: %s\n", options->pngPath, strerror(savedErrno));
        return 1;
    }
    if (stopped)
        fprintf(stderr, "raycaster: wrote %s all the same, with the frame as far as it got\n", options->pngPath);
    return stopped;
}

static void printState(void)
{
    printf("playerPos %.4f %.4f\nplayerDir %.6f %.6f\nviewplaneDir %.6f %.6f\n", playerPos.x,
           playerPos.y, playerDir.x, playerDir.y, viewplaneDir.x, viewplaneDir.y);
}

int main(int argc, char **argv)
{
    Options options = {0};
    int parsed = parseOptions(argc, argv, &options);
    if (parsed)
        return parsed == 1 ? 0 : 2;

    char error[256];
    if (validateKeyScript(options.keys, error, sizeof error) < 0) {
        fprintf(stderr, "raycaster: %s\n", error);
        return 2;
    }
    if (options.mapPath && loadWorldMap(options.mapPath, error, sizeof error) != 0) {
        fprintf(stderr, "raycaster: %s\n", error);
        return 2;
    }
    int interactive = !options.pngPath && !options.benchFrames && !options.printState;
    if (interactive && (!isatty(STDOUT_FILENO) || !isatty(STDIN_FILENO))) {
        fprintf(stderr, "raycaster: not a terminal; to play, run it in a terminal, or use --png "
                        "FILE to render an image (see --help)\n");
        return 2;
    }

    setRayCasting(!options.noCast);
    int stopped = playGuarded(options.keys) != 0;
    if (options.printState)
        printState();
    if (stopped && options.pngPath) {
        /* The picture shows the frame as far as it got: the rays cast before the stop, the rest as they were. */
        if (writeFrame(&options) == 0)
            fprintf(stderr, "raycaster: wrote %s all the same, with the frame as far as it got\n", options.pngPath);
    }
    if (stopped)
        return 1;
    if (options.benchFrames)
        return runBenchmark(options.benchFrames);
    if (options.pngPath)
        return writeFrame(&options);
    if (interactive)
        return runTerminalViewer(options.view, options.rayScale);
    return 0;
}

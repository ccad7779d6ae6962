/*
 * terminal.c - plays the ray caster in a terminal.
 *
 * The view is drawn with 24-bit colour escapes and the upper half block
 * U+2580: a character cell is about twice as tall as it is wide, so it holds
 * two roughly square pixels, the top one in the foreground colour and the
 * bottom one in the background colour. Each frame is built in one buffer and
 * written at once over the previous one, with the cursor sent home rather than
 * the screen cleared, so nothing flickers.
 *
 * The keyboard is read in raw mode. A terminal reports key presses and their
 * auto-repeats but never releases, so a movement key counts as held for a
 * short while after its last press. Whatever way the program leaves - q,
 * Ctrl-C, a kill, a crash, a hang-up - the terminal is put back as it was;
 * Ctrl-Z gives it back to the shell and takes it again on fg.
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>
#include "player.h"
#include "renderer.h"
#include "session.h"
#include "terminal.h"

/* The game moves a fixed step a frame, so a fixed frame rate keeps its speed the same everywhere. */
#define FRAME_SECONDS (1.0 / 40)
/* Longer than the gap between a terminal's auto-repeats (about 30 ms), shorter than a deliberate tap. */
#define KEY_HOLD_SECONDS 0.12
/* How long an ESC waits for the rest of a sequence before it counts as the Escape key alone. */
#define ESCAPE_WAIT_SECONDS 0.05
#define MIN_COLUMNS 20
#define MIN_ROWS 6
/* A control sequence longer than this is garbage; it must stay under half the key buffer. */
#define MAX_SEQUENCE_LENGTH 32

#define ESC 0x1b
#define UPPER_HALF_BLOCK "\xe2\x96\x80"
#define UNKNOWN_COLOUR 0xFFFFFFFFu /* never an RGB value, which has only 24 bits */

static const char KEY_HELP[] =
    "arrows/wasd move+turn  shift/r run  m view  t textures  f fisheye  q quit";

/* Alternate screen, cursor hidden, no line wrap (the last cell of a row must not scroll), cleared once. */
static const char ENTER_SCREEN[] = "\x1b[?1049h\x1b[?25l\x1b[?7l\x1b[0m\x1b[2J";
/* CAN first: it cancels an escape sequence that a signal may have cut in half. */
static const char LEAVE_SCREEN[] = "\x18\x1b[0m\x1b[?7h\x1b[?25h\x1b[?1049l";

/* ---- Terminal state shared with the signal handlers ---- */

static struct termios originalTermios;
static volatile sig_atomic_t terminalIsRaw;
static volatile sig_atomic_t resizeArrived, continueArrived;
/* The handlers write a byte here so that poll wakes up even if a signal lands just before it. */
static int wakePipe[2] = {-1, -1};

static const int ENDING_SIGNALS[] = {SIGINT,  SIGTERM, SIGHUP, SIGQUIT, SIGSEGV,
                                     SIGBUS,  SIGFPE,  SIGILL, SIGABRT};
#define ENDING_SIGNAL_COUNT (sizeof ENDING_SIGNALS / sizeof ENDING_SIGNALS[0])
static struct sigaction previousEndingActions[ENDING_SIGNAL_COUNT];
static struct sigaction previousStopAction, previousContinueAction, previousResizeAction;

/* A stack overflow's SIGSEGV can only be handled on a stack of its own. */
static char signalStack[1 << 16];
static stack_t previousSignalStack;

/* ---- Viewer state ---- */

enum { KEY_IGNORED = -1, KEY_UP = 256, KEY_DOWN, KEY_RIGHT, KEY_LEFT };
enum { HOLD_FORWARD, HOLD_BACK, HOLD_LEFT, HOLD_RIGHT, HOLD_COUNT };

typedef struct {
    int code;    /* a byte, a KEY_ arrow, or KEY_IGNORED */
    int shifted; /* an arrow with shift held */
} Key;

/* Bytes read but not yet decoded: the start of an unfinished escape sequence. */
typedef struct {
    unsigned char bytes[2 * MAX_SEQUENCE_LENGTH];
    size_t length;
    double waitingSince;
} KeyReader;

typedef struct {
    double lastPress[HOLD_COUNT];
    double lastRunningPress;
    int runningToggled;
    int textureToggles, fisheyeToggles; /* presses not yet handed to playFrame */
} Keyboard;

typedef struct {
    int columns, rows;
    int tooSmall;
    int width, height; /* the scaled picture, in pixels */
    int left, top;     /* its place in the columns x 2 * (rows - 1) pixel grid */
} Layout;

typedef struct {
    char *bytes;
    size_t length, capacity;
    int outOfMemory;
} Output;

typedef struct {
    uint32_t foreground, background;
} Pen;

typedef struct {
    double lastFrameAt;
    double meanInterval; /* 0 until measured */
} FrameRate;

typedef struct {
    ViewKind view;
    float rayScale;
    Layout layout;
    KeyReader reader;
    Keyboard keys;
    uint32_t *viewPixels; /* room for the largest view */
    uint32_t *picture;    /* the view scaled to the layout, as 0xRRGGBB */
    size_t pictureCapacity;
    Output out;
    FrameRate rate;
    double nextFrameAt;
    int running;
    int moreFramesWanted; /* the last frame was not the end of a run of frames */
    int redrawWanted;
    int quitRequested;
    const char *failure; /* why playing stopped, when it failed */
} Viewer;

/* ---- Restoring the terminal (async-signal-safe) ---- */

/* Writes all of bytes to fd with write() alone. Returns 0, or -1 on an error. */
static int writeAll(int fd, const char *bytes, size_t length)
{
    while (length > 0) {
        ssize_t written = write(fd, bytes, length);
        if (written < 0) {
            if (errno == EINTR)
                continue;
            if (errno == EAGAIN) {
                /* Someone made the terminal non-blocking: wait until it takes more. */
                struct pollfd out = {fd, POLLOUT, 0};
                poll(&out, 1, 100);
                continue;
            }
            return -1;
        }
        bytes += written;
        length -= (size_t)written;
    }
    return 0;
}

/* Leaves the alternate screen and puts the original termios back, once. Safe in a signal handler. */
static void putTerminalBack(void)
{
    if (!terminalIsRaw)
        return;
    terminalIsRaw = 0;
    writeAll(STDOUT_FILENO, LEAVE_SCREEN, sizeof LEAVE_SCREEN - 1);
    tcsetattr(STDIN_FILENO, TCSAFLUSH, &originalTermios);
}

static void wakeMainLoop(void)
{
    int savedErrno = errno;
    if (wakePipe[1] >= 0) {
        ssize_t ignored = write(wakePipe[1], "!", 1);
        (void)ignored;
    }
    errno = savedErrno;
}

/* ---- Signal handlers ---- */

/*
 * Restores the terminal, then dies of the same signal by its default action so
 * that the parent sees the real cause (the shell's "Segmentation fault", 130
 * for Ctrl-C). SA_RESETHAND has already made the action the default; the
 * signal is blocked while its handler runs, so unblocking it after raise()
 * delivers it here and now.
 */
static void endBySignal(int signalNumber)
{
    putTerminalBack();
    sigset_t justThis;
    sigemptyset(&justThis);
    sigaddset(&justThis, signalNumber);
    raise(signalNumber);
    sigprocmask(SIG_UNBLOCK, &justThis, NULL);
}

/*
 * Ctrl-Z: gives the shell its terminal back and stops as the default action
 * would, so the shell reports the job as stopped. Execution carries on here
 * when the job is continued - or at once, when the kernel discards the stop
 * because no shell is there to continue us (an orphaned process group) - and
 * either way the main loop is told to take the terminal again and redraw.
 */
static void stopForTheShell(int signalNumber)
{
    int savedErrno = errno;
    putTerminalBack();
    struct sigaction defaultAction, ours;
    memset(&defaultAction, 0, sizeof defaultAction);
    defaultAction.sa_handler = SIG_DFL;
    sigemptyset(&defaultAction.sa_mask);
    sigaction(signalNumber, &defaultAction, &ours);
    sigset_t justThis;
    sigemptyset(&justThis);
    sigaddset(&justThis, signalNumber);
    raise(signalNumber);
    sigprocmask(SIG_UNBLOCK, &justThis, NULL);
    sigaction(signalNumber, &ours, NULL);
    continueArrived = 1;
    wakeMainLoop();
    errno = savedErrno;
}

static void noteContinue(int signalNumber)
{
    (void)signalNumber;
    continueArrived = 1;
    wakeMainLoop();
}

static void noteResize(int signalNumber)
{
    (void)signalNumber;
    resizeArrived = 1;
    wakeMainLoop();
}

/* Fills set with the signals whose handlers touch the terminal. */
static void collectTerminalSignals(sigset_t *set)
{
    sigemptyset(set);
    for (size_t i = 0; i < ENDING_SIGNAL_COUNT; i++)
        sigaddset(set, ENDING_SIGNALS[i]);
    sigaddset(set, SIGTSTP);
}

/* Blocks the signals whose handlers touch the terminal; *previous receives the old mask. */
static void holdTerminalSignals(sigset_t *previous)
{
    sigset_t set;
    collectTerminalSignals(&set);
    sigprocmask(SIG_BLOCK, &set, previous);
}

/* While one handler works on the terminal the others wait, so they never interleave. */
static void installHandler(int signalNumber, void (*handler)(int), int flags,
                           struct sigaction *previous)
{
    struct sigaction action;
    memset(&action, 0, sizeof action);
    action.sa_handler = handler;
    action.sa_flags = flags;
    collectTerminalSignals(&action.sa_mask);
    sigaction(signalNumber, &action, previous);
}

static void installSignalHandlers(void)
{
    stack_t stack;
    memset(&stack, 0, sizeof stack);
    stack.ss_sp = signalStack;
    stack.ss_size = sizeof signalStack;
    sigaltstack(&stack, &previousSignalStack);
    for (size_t i = 0; i < ENDING_SIGNAL_COUNT; i++)
        installHandler(ENDING_SIGNALS[i], endBySignal, SA_RESETHAND | SA_ONSTACK,
                       &previousEndingActions[i]);
    installHandler(SIGTSTP, stopForTheShell, SA_RESTART, &previousStopAction);
    installHandler(SIGCONT, noteContinue, SA_RESTART, &previousContinueAction);
    installHandler(SIGWINCH, noteResize, SA_RESTART, &previousResizeAction);
}

static void removeSignalHandlers(void)
{
    for (size_t i = 0; i < ENDING_SIGNAL_COUNT; i++)
        sigaction(ENDING_SIGNALS[i], &previousEndingActions[i], NULL);
    sigaction(SIGTSTP, &previousStopAction, NULL);
    sigaction(SIGCONT, &previousContinueAction, NULL);
    sigaction(SIGWINCH, &previousResizeAction, NULL);
    sigaltstack(&previousSignalStack, NULL);
}

/* ---- Setting the terminal up and down ---- */

/* Raw input (no echo, no line editing) but ISIG kept, so Ctrl-C, Ctrl-Z and Ctrl-\ still signal. */
static int enterRawMode(void)
{
    struct termios raw = originalTermios;
    raw.c_lflag &= ~(tcflag_t)(ECHO | ICANON | IEXTEN);
    raw.c_iflag &= ~(tcflag_t)(IXON | ICRNL | INLCR | IGNCR | ISTRIP);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    sigset_t previousMask;
    holdTerminalSignals(&previousMask);
    /* Marked raw first: a failure halfway is then still undone by putTerminalBack. */
    terminalIsRaw = 1;
    int failed = tcsetattr(STDIN_FILENO, TCSAFLUSH, &raw) != 0 ||
                 writeAll(STDOUT_FILENO, ENTER_SCREEN, sizeof ENTER_SCREEN - 1) != 0;
    if (failed)
        putTerminalBack();
    sigprocmask(SIG_SETMASK, &previousMask, NULL);
    return failed ? -1 : 0;
}

static void leaveRawMode(void)
{
    sigset_t previousMask;
    holdTerminalSignals(&previousMask);
    putTerminalBack();
    sigprocmask(SIG_SETMASK, &previousMask, NULL);
}

static int makeNonBlocking(int fd)
{
    int flags = fcntl(fd, F_GETFL);
    return flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0 ? -1 : 0;
}

static int openWakePipe(void)
{
    if (pipe(wakePipe) != 0)
        return -1;
    if (makeNonBlocking(wakePipe[0]) != 0 || makeNonBlocking(wakePipe[1]) != 0)
        return -1;
    fcntl(wakePipe[0], F_SETFD, FD_CLOEXEC);
    fcntl(wakePipe[1], F_SETFD, FD_CLOEXEC);
    return 0;
}

static void closeWakePipe(void)
{
    for (int end = 0; end < 2; end++) {
        if (wakePipe[end] >= 0)
            close(wakePipe[end]);
        wakePipe[end] = -1;
    }
}

static void drainWakePipe(void)
{
    char bytes[64];
    while (read(wakePipe[0], bytes, sizeof bytes) > 0)
        continue;
}

/* Returns 0 with the terminal raw and on the alternate screen, or -1 after a one-line message. */
static int setUpTerminal(void)
{
    static int registeredAtExit;
    if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &originalTermios) != 0) {
        fprintf(stderr, "raycaster: cannot play: standard input is not a terminal\n");
        return -1;
    }
    if (openWakePipe() != 0) {
        fprintf(stderr, "raycaster: cannot play: %s\n", strerror(errno));
        closeWakePipe();
        return -1;
    }
    if (!registeredAtExit)
        registeredAtExit = atexit(putTerminalBack) == 0;
    installSignalHandlers();
    if (enterRawMode() != 0) {
        int savedErrno = errno;
        removeSignalHandlers();
        closeWakePipe();
        fprintf(stderr, "raycaster: cannot set up the terminal: %s\n", strerror(savedErrno));
        return -1;
    }
    return 0;
}

static void tearDownTerminal(void)
{
    leaveRawMode();
    removeSignalHandlers();
    closeWakePipe();
}

/* ---- Decoding keys ---- */

static int arrowForLetter(unsigned char letter)
{
    switch (letter) {
    case 'A': return KEY_UP;
    case 'B': return KEY_DOWN;
    case 'C': return KEY_RIGHT;
    case 'D': return KEY_LEFT;
    default: return KEY_IGNORED;
    }
}

/* ESC O A..D: the arrows in the terminal's "application cursor" mode. */
static size_t decodeSingleShift(const unsigned char *bytes, size_t length, Key *key)
{
    if (length < 3)
        return 0;
    key->code = arrowForLetter(bytes[2]);
    return 3;
}

/*
 * ESC [ parameters final, with parameter bytes 0x30-0x3F, intermediates
 * 0x20-0x2F and a final byte 0x40-0x7E. The arrows are ESC [ A..D, or
 * ESC [ 1 ; m A..D with a modifier m where bit 0 of m - 1 is shift. Any other
 * complete sequence is skipped whole; a malformed one up to the stray byte.
 */
static size_t decodeControlSequence(const unsigned char *bytes, size_t length, Key *key)
{
    int lastParameter = 0, sawSeparator = 0;
    for (size_t at = 2; at < length; at++) {
        unsigned char c = bytes[at];
        if (c >= 0x40 && c <= 0x7e) {
            key->code = arrowForLetter(c);
            key->shifted = sawSeparator && lastParameter > 1 && ((lastParameter - 1) & 1);
            return at + 1;
        }
        if (c < 0x20 || c > 0x3f || at >= MAX_SEQUENCE_LENGTH)
            return at;
        if (c == ';') {
            sawSeparator = 1;
            lastParameter = 0;
        } else if (c >= '0' && c <= '9' && lastParameter < 1000) {
            lastParameter = lastParameter * 10 + (c - '0');
        }
    }
    return 0;
}

/*
 * Reads one key from the start of bytes (length >= 1) into *key. Returns how
 * many bytes it used, or 0 when they end inside an escape sequence that more
 * bytes may complete.
 */
static size_t decodeKey(const unsigned char *bytes, size_t length, Key *key)
{
    key->code = KEY_IGNORED;
    key->shifted = 0;
    if (bytes[0] != ESC) {
        key->code = bytes[0];
        return 1;
    }
    if (length < 2)
        return 0;
    if (bytes[1] == '[')
        return decodeControlSequence(bytes, length, key);
    if (bytes[1] == 'O')
        return decodeSingleShift(bytes, length, key);
    /* Escape alone, or Alt with a key: drop the ESC and read what follows on its own. */
    return 1;
}

/* ---- Keys to controls ---- */

static ViewKind nextView(ViewKind view)
{
    return view == VIEW_SCENE ? VIEW_MAP : view == VIEW_MAP ? VIEW_BOTH : VIEW_SCENE;
}

static int isHeld(double lastPress, double now)
{
    return now - lastPress < KEY_HOLD_SECONDS;
}

static void forgetHeldKeys(Keyboard *keys)
{
    for (int i = 0; i < HOLD_COUNT; i++)
        keys->lastPress[i] = -1e9;
    keys->lastRunningPress = -1e9;
    keys->textureToggles = keys->fisheyeToggles = 0;
}

/* W A S D are w a s d while running; caps lock makes the other letters upper case too. */
static int lowerCaseLetter(int code, int *running)
{
    if (code == 'W' || code == 'A' || code == 'S' || code == 'D')
        *running = 1;
    return code >= 'A' && code <= 'Z' ? code - 'A' + 'a' : code;
}

/* Marks a movement key pressed now; returns FALSE when code is not one. */
static int pressMovementKey(Keyboard *keys, int code, double now)
{
    int which;
    switch (code) {
    case 'w': case KEY_UP: which = HOLD_FORWARD; break;
    case 's': case KEY_DOWN: which = HOLD_BACK; break;
    case 'a': case KEY_LEFT: which = HOLD_LEFT; break;
    case 'd': case KEY_RIGHT: which = HOLD_RIGHT; break;
    default: return FALSE;
    }
    keys->lastPress[which] = now;
    return TRUE;
}

static void handleKey(Viewer *viewer, Key key, double now)
{
    int running = key.shifted;
    int code = lowerCaseLetter(key.code, &running);
    if (code == 'q') {
        viewer->quitRequested = 1;
        return;
    }
    /* A terminal too small to show the game pauses it. */
    if (viewer->layout.tooSmall)
        return;
    if (pressMovementKey(&viewer->keys, code, now)) {
        if (running)
            viewer->keys.lastRunningPress = now;
        return;
    }
    switch (code) {
    case 'r':
        viewer->keys.runningToggled = !viewer->keys.runningToggled;
        viewer->redrawWanted = 1;
        break;
    case 't': viewer->keys.textureToggles++; break;
    case 'f': viewer->keys.fisheyeToggles++; break;
    case 'm':
        viewer->view = nextView(viewer->view);
        viewer->redrawWanted = 1;
        break;
    default: break;
    }
}

/* Takes one waiting toggle press, if there is one: playFrame applies one a frame. */
static char takeToggle(int *waiting)
{
    if (*waiting <= 0)
        return FALSE;
    (*waiting)--;
    return TRUE;
}

static FrameControls controlsForFrame(Keyboard *keys, double now)
{
    FrameControls controls;
    memset(&controls, 0, sizeof controls);
    controls.forward = (char)isHeld(keys->lastPress[HOLD_FORWARD], now);
    controls.back = (char)isHeld(keys->lastPress[HOLD_BACK], now);
    controls.turnLeft = (char)isHeld(keys->lastPress[HOLD_LEFT], now);
    controls.turnRight = (char)isHeld(keys->lastPress[HOLD_RIGHT], now);
    controls.running = (char)(keys->runningToggled || isHeld(keys->lastRunningPress, now));
    controls.toggleTextures = takeToggle(&keys->textureToggles);
    controls.toggleFisheye = takeToggle(&keys->fisheyeToggles);
    return controls;
}

static int controlsChangeTheGame(FrameControls controls)
{
    return controls.forward || controls.back || controls.turnLeft || controls.turnRight ||
           controls.toggleTextures || controls.toggleFisheye;
}

/* A movement key still held, or a toggle press not yet played. */
static int keysWantFrames(const Keyboard *keys, double now)
{
    for (int i = 0; i < HOLD_COUNT; i++)
        if (isHeld(keys->lastPress[i], now))
            return TRUE;
    return keys->textureToggles > 0 || keys->fisheyeToggles > 0;
}

/* ---- Reading the keyboard ---- */

/* Decodes and handles the keys read so far; with giveUp, a sequence still unfinished is dropped too. */
static void takeKeys(Viewer *viewer, double now, int giveUp)
{
    KeyReader *reader = &viewer->reader;
    size_t used = 0;
    while (used < reader->length && !viewer->quitRequested) {
        Key key;
        size_t length = decodeKey(reader->bytes + used, reader->length - used, &key);
        if (length == 0) {
            if (!giveUp)
                break;
            length = 1; /* the ESC on its own */
        }
        handleKey(viewer, key, now);
        used += length;
    }
    if (used > 0) {
        memmove(reader->bytes, reader->bytes + used, reader->length - used);
        reader->length -= used;
        reader->waitingSince = now;
    }
}

/* Reads what the keyboard has sent. Returns 0, or -1 when the terminal is gone. */
static int readKeys(Viewer *viewer, double now)
{
    KeyReader *reader = &viewer->reader;
    size_t before = reader->length;
    ssize_t got = read(STDIN_FILENO, reader->bytes + before, sizeof reader->bytes - before);
    if (got < 0)
        return errno == EINTR || errno == EAGAIN ? 0 : -1;
    if (got == 0)
        return -1;
    reader->length += (size_t)got;
    if (before == 0)
        reader->waitingSince = now;
    takeKeys(viewer, now, FALSE);
    return 0;
}

static void giveUpOnStaleSequence(Viewer *viewer, double now)
{
    KeyReader *reader = &viewer->reader;
    if (reader->length > 0 && now - reader->waitingSince >= ESCAPE_WAIT_SECONDS)
        takeKeys(viewer, now, TRUE);
}

/* ---- Layout ---- */

static void readTerminalSize(int *columns, int *rows)
{
    struct winsize size;
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0 && size.ws_row > 0) {
        *columns = size.ws_col;
        *rows = size.ws_row;
        return;
    }
    /* The classic size, for a terminal that will not say. */
    *columns = 80;
    *rows = 24;
}

static int scaleRounded(int value, int numerator, int denominator)
{
    return (int)(((long)value * numerator + denominator / 2) / denominator);
}

/* The largest picture with the view's aspect ratio in the area above the status line, centred. */
static Layout layoutFor(int columns, int rows, ViewKind view)
{
    Layout layout;
    memset(&layout, 0, sizeof layout);
    layout.columns = columns;
    layout.rows = rows;
    layout.tooSmall = columns < MIN_COLUMNS || rows < MIN_ROWS;
    if (layout.tooSmall)
        return layout;
    int areaWidth = columns, areaHeight = 2 * (rows - 1);
    int sourceWidth = viewWidth(view), sourceHeight = viewHeight(view);
    layout.width = areaWidth;
    layout.height = scaleRounded(areaWidth, sourceHeight, sourceWidth);
    if (layout.height > areaHeight) {
        layout.height = areaHeight;
        layout.width = scaleRounded(areaHeight, sourceWidth, sourceHeight);
    }
    layout.width = layout.width < 1 ? 1 : layout.width > areaWidth ? areaWidth : layout.width;
    layout.height = layout.height < 1 ? 1 : layout.height;
    layout.left = (areaWidth - layout.width) / 2;
    layout.top = (areaHeight - layout.height) / 2;
    return layout;
}

/* Lays the view out for the terminal's current size. Returns 0, or -1 out of memory. */
static int fitToTerminal(Viewer *viewer)
{
    int columns, rows;
    readTerminalSize(&columns, &rows);
    viewer->layout = layoutFor(columns, rows, viewer->view);
    if (viewer->layout.tooSmall)
        forgetHeldKeys(&viewer->keys);
    size_t needed = (size_t)viewer->layout.width * (size_t)viewer->layout.height;
    if (needed > viewer->pictureCapacity) {
        uint32_t *grown = realloc(viewer->picture, needed * sizeof *grown);
        if (!grown)
            return -1;
        viewer->picture = grown;
        viewer->pictureCapacity = needed;
    }
    return 0;
}

/* ---- Scaling the view ---- */

static int spanStart(int index, int sourceLength, int length)
{
    return (int)((long)index * sourceLength / length);
}

/* Where output pixel index stops covering the source; at least one pixel after its start. */
static int spanEnd(int index, int sourceLength, int length)
{
    int start = spanStart(index, sourceLength, length);
    int end = spanStart(index + 1, sourceLength, length);
    return end > start ? end : start + 1;
}

/* The mean colour of source pixels [x0, x1) x [y0, y1), as 0xRRGGBB. */
static uint32_t averageColour(const uint32_t *source, int sourceWidth, int x0, int y0, int x1,
                              int y1)
{
    uint32_t red = 0, green = 0, blue = 0;
    for (int y = y0; y < y1; y++) {
        const uint32_t *row = source + (size_t)y * sourceWidth;
        for (int x = x0; x < x1; x++) {
            red += row[x] & 0xFF;
            green += (row[x] >> 8) & 0xFF;
            blue += (row[x] >> 16) & 0xFF;
        }
    }
    uint32_t count = (uint32_t)((x1 - x0) * (y1 - y0));
    return ((red / count) << 16) | ((green / count) << 8) | (blue / count);
}

/*
 * Box-averages the view into the picture. The view is several times larger
 * than any terminal picture, and nearest sampling would drop most of the map's
 * one-pixel grid lines and rays and make them flicker as the player moves;
 * averaging keeps them as steady faint lines, for one read of each pixel.
 */
static void scaleView(Viewer *viewer)
{
    int sourceWidth = viewWidth(viewer->view), sourceHeight = viewHeight(viewer->view);
    const Layout *layout = &viewer->layout;
    for (int y = 0; y < layout->height; y++) {
        int y0 = spanStart(y, sourceHeight, layout->height);
        int y1 = spanEnd(y, sourceHeight, layout->height);
        uint32_t *row = viewer->picture + (size_t)y * layout->width;
        for (int x = 0; x < layout->width; x++)
            row[x] = averageColour(viewer->viewPixels, sourceWidth,
                                   spanStart(x, sourceWidth, layout->width), y0,
                                   spanEnd(x, sourceWidth, layout->width), y1);
    }
}

/* Pixel (x, y) of the screen's pixel grid: the picture where it lies, black around it. */
static uint32_t screenPixel(const Viewer *viewer, int x, int y)
{
    const Layout *layout = &viewer->layout;
    x -= layout->left;
    y -= layout->top;
    if (x < 0 || y < 0 || x >= layout->width || y >= layout->height)
        return 0;
    return viewer->picture[(size_t)y * layout->width + x];
}

/* ---- The output buffer ---- */

static int growOutput(Output *out, size_t needed)
{
    size_t capacity = out->capacity ? out->capacity : 1 << 16;
    while (capacity < needed)
        capacity *= 2;
    char *grown = realloc(out->bytes, capacity);
    if (!grown) {
        out->outOfMemory = 1;
        return FALSE;
    }
    out->bytes = grown;
    out->capacity = capacity;
    return TRUE;
}

static void appendBytes(Output *out, const char *bytes, size_t count)
{
    if (out->length + count > out->capacity && !growOutput(out, out->length + count))
        return;
    memcpy(out->bytes + out->length, bytes, count);
    out->length += count;
}

static void appendText(Output *out, const char *text)
{
    appendBytes(out, text, strlen(text));
}

static void appendNumber(Output *out, unsigned value)
{
    char digits[12];
    int count = 0;
    do {
        digits[count++] = (char)('0' + value % 10);
        value /= 10;
    } while (value > 0);
    while (count > 0)
        appendBytes(out, &digits[--count], 1);
}

/* Text cut or padded with spaces to exactly width columns (the text is ASCII). */
static void appendFitted(Output *out, const char *text, int width)
{
    size_t length = strlen(text);
    size_t fitted = length < (size_t)width ? length : (size_t)width;
    appendBytes(out, text, fitted);
    for (size_t i = fitted; i < (size_t)width; i++)
        appendBytes(out, " ", 1);
}

static void appendCursorMove(Output *out, int row, int column)
{
    appendText(out, "\x1b[");
    appendNumber(out, (unsigned)row);
    appendBytes(out, ";", 1);
    appendNumber(out, (unsigned)column);
    appendBytes(out, "H", 1);
}

static void appendColourParameters(Output *out, const char *kind, uint32_t rgb)
{
    appendText(out, kind);
    appendNumber(out, (rgb >> 16) & 0xFF);
    appendBytes(out, ";", 1);
    appendNumber(out, (rgb >> 8) & 0xFF);
    appendBytes(out, ";", 1);
    appendNumber(out, rgb & 0xFF);
}

/* Sends only the colours that differ from the pen's, in one escape sequence. */
static void setPen(Output *out, Pen *pen, uint32_t foreground, uint32_t background)
{
    int newForeground = foreground != pen->foreground;
    int newBackground = background != pen->background;
    if (!newForeground && !newBackground)
        return;
    appendText(out, "\x1b[");
    if (newForeground)
        appendColourParameters(out, "38;2;", foreground);
    if (newForeground && newBackground)
        appendBytes(out, ";", 1);
    if (newBackground)
        appendColourParameters(out, "48;2;", background);
    appendBytes(out, "m", 1);
    pen->foreground = foreground;
    pen->background = background;
}

/* A cell whose two pixels match is a space, which needs only the background colour. */
static void appendCell(Output *out, Pen *pen, uint32_t top, uint32_t bottom)
{
    if (top == bottom) {
        setPen(out, pen, pen->foreground, bottom);
        appendBytes(out, " ", 1);
    } else {
        setPen(out, pen, top, bottom);
        appendText(out, UPPER_HALF_BLOCK);
    }
}

/* ---- Composing a frame ---- */

static void appendPicture(Viewer *viewer)
{
    Output *out = &viewer->out;
    Pen pen = {UNKNOWN_COLOUR, UNKNOWN_COLOUR};
    for (int row = 0; row < viewer->layout.rows - 1; row++) {
        appendCursorMove(out, row + 1, 1);
        for (int column = 0; column < viewer->layout.columns; column++)
            appendCell(out, &pen, screenPixel(viewer, column, 2 * row),
                       screenPixel(viewer, column, 2 * row + 1));
    }
}

static void formatFrameRate(const FrameRate *rate, char *text, size_t size)
{
    if (rate->meanInterval > 0)
        snprintf(text, size, "%.0f fps", 1.0 / rate->meanInterval);
    else
        snprintf(text, size, "-- fps");
}

static void appendStatusLine(Viewer *viewer)
{
    char frameRate[32], status[512];
    formatFrameRate(&viewer->rate, frameRate, sizeof frameRate);
    snprintf(status, sizeof status,
             " %s | textures %s | fisheye correction %s | %s | x %.1f y %.1f | %s | %s",
             viewName(viewer->view), texturesOn ? "on" : "off", distortion ? "off" : "on",
             viewer->running ? "running" : "walking", playerPos.x, playerPos.y, frameRate,
             KEY_HELP);
    Output *out = &viewer->out;
    appendCursorMove(out, viewer->layout.rows, 1);
    appendText(out, "\x1b[0;7m");
    appendFitted(out, status, viewer->layout.columns);
    appendText(out, "\x1b[0m");
}

/* A one-off message, so clearing the screen for it cannot flicker. */
static void appendTooSmallMessage(Viewer *viewer)
{
    char message[128];
    snprintf(message, sizeof message, "terminal too small: need %dx%d, have %dx%d", MIN_COLUMNS,
             MIN_ROWS, viewer->layout.columns, viewer->layout.rows);
    appendText(&viewer->out, "\x1b[0m\x1b[2J\x1b[H");
    appendFitted(&viewer->out, message, viewer->layout.columns);
}

static void composeFrame(Viewer *viewer)
{
    viewer->out.length = 0;
    if (viewer->layout.tooSmall) {
        appendTooSmallMessage(viewer);
        return;
    }
    renderView(viewer->view, viewer->rayScale, viewer->viewPixels);
    scaleView(viewer);
    appendPicture(viewer);
    appendStatusLine(viewer);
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

static int playAndDrawFrame(Viewer *viewer, double now)
{
    if (!viewer->layout.tooSmall) {
        FrameControls controls = controlsForFrame(&viewer->keys, now);
        viewer->running = controls.running;
        if (controlsChangeTheGame(controls))
            playFrame(controls);
    }
    countFrame(&viewer->rate, now, viewer->moreFramesWanted);
    composeFrame(viewer);
    viewer->redrawWanted = 0;
    scheduleNextFrame(viewer, now);
    viewer->moreFramesWanted = wantsFrame(viewer, secondsNow());
    if (viewer->out.outOfMemory)
        return fail(viewer, "out of memory");
    if (writeAll(STDOUT_FILENO, viewer->out.bytes, viewer->out.length) != 0)
        return fail(viewer, "cannot write to the terminal");
    return 0;
}

/* Acts on what the signal handlers noted: a continue after Ctrl-Z, a resize. */
static int handleArrivedSignals(Viewer *viewer)
{
    drainWakePipe();
    if (continueArrived) {
        continueArrived = 0;
        if (!terminalIsRaw && enterRawMode() != 0)
            return fail(viewer, "cannot set up the terminal again after Ctrl-Z");
        /* The window may have changed size while the job was stopped. */
        resizeArrived = 1;
    }
    if (resizeArrived) {
        resizeArrived = 0;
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
    if (viewer->reader.length > 0) {
        double escapeDeadline = viewer->reader.waitingSince + ESCAPE_WAIT_SECONDS;
        deadline = deadline < 0 ? escapeDeadline : earlier(deadline, escapeDeadline);
    }
    if (deadline < 0)
        return -1;
    double wait = (deadline - now) * 1000.0;
    /* Rounded up, so the loop never wakes a moment early and spins. */
    return wait <= 0 ? 0 : (int)wait + 1;
}

/* Sleeps until a key, a signal or the next deadline. Returns 0, or -1 when playing must stop. */
static int waitForInput(Viewer *viewer, double now)
{
    struct pollfd watched[2] = {{STDIN_FILENO, POLLIN, 0}, {wakePipe[0], POLLIN, 0}};
    int ready = poll(watched, 2, millisecondsToWait(viewer, now));
    if (ready < 0)
        return errno == EINTR ? 0 : fail(viewer, "cannot read the keyboard");
    now = secondsNow();
    if (watched[0].revents & POLLIN) {
        if (readKeys(viewer, now) != 0)
            return fail(viewer, "the terminal has gone");
    } else if (watched[0].revents & (POLLHUP | POLLERR | POLLNVAL)) {
        return fail(viewer, "the terminal has gone");
    }
    giveUpOnStaleSequence(viewer, now);
    return 0;
}

static int playUntilQuit(Viewer *viewer)
{
    while (!viewer->quitRequested) {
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
    size_t largest = 0;
    for (ViewKind kind = VIEW_SCENE; kind <= VIEW_BOTH; kind++) {
        size_t size = (size_t)viewWidth(kind) * (size_t)viewHeight(kind);
        largest = size > largest ? size : largest;
    }
    viewer->viewPixels = malloc(largest * sizeof *viewer->viewPixels);
    return viewer->viewPixels && fitToTerminal(viewer) == 0 ? 0 : -1;
}

static void releaseViewer(Viewer *viewer)
{
    free(viewer->viewPixels);
    free(viewer->picture);
    free(viewer->out.bytes);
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
    resizeArrived = continueArrived = 0;
    int played = playUntilQuit(&viewer);
    tearDownTerminal();
    releaseViewer(&viewer);
    if (played != 0) {
        fprintf(stderr, "raycaster: %s\n", viewer.failure);
        return 1;
    }
    return 0;
}

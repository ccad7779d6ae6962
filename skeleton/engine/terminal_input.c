/*
 * terminal_input.c - the terminal viewer's input side, described in
 * terminal_input.h: raw mode, the signals, and the keys.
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
#include <termios.h>
#include <unistd.h>
#include "373assignment.h"
#include "session.h"
#include "terminal_input.h"

/* Longer than the gap between a terminal's auto-repeats (about 30 ms), shorter than a deliberate tap. */
#define KEY_HOLD_SECONDS 0.12
/* How long an ESC waits for the rest of a sequence before it counts as the Escape key alone. */
#define ESCAPE_WAIT_SECONDS 0.05

#define ESC 0x1b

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

/* ---- Restoring the terminal (async-signal-safe) ---- */

int writeAll(int fd, const char *bytes, size_t length)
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

int setUpTerminal(void)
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
    resizeArrived = continueArrived = 0;
    return 0;
}

void tearDownTerminal(void)
{
    leaveRawMode();
    removeSignalHandlers();
    closeWakePipe();
}

int signalDescriptor(void)
{
    return wakePipe[0];
}

int takeArrivedSignals(int *resized)
{
    drainWakePipe();
    *resized = 0;
    if (continueArrived) {
        continueArrived = 0;
        if (!terminalIsRaw && enterRawMode() != 0)
            return -1;
        /* The window may have changed size while the job was stopped. */
        resizeArrived = 1;
    }
    if (resizeArrived) {
        resizeArrived = 0;
        *resized = 1;
    }
    return 0;
}

/* ---- Decoding keys ---- */

enum { KEY_IGNORED = -1, KEY_UP = 256, KEY_DOWN, KEY_RIGHT, KEY_LEFT };

typedef struct {
    int code;    /* a byte, a KEY_ arrow, or KEY_IGNORED */
    int shifted; /* an arrow with shift held */
} Key;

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

static int isHeld(double lastPress, double now)
{
    return now - lastPress < KEY_HOLD_SECONDS;
}

void forgetHeldKeys(Keyboard *keys)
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

static void handleKey(Keyboard *keys, Key key, double now)
{
    int running = key.shifted;
    int code = lowerCaseLetter(key.code, &running);
    if (code == 'q') {
        keys->quitRequested = 1;
        return;
    }
    if (keys->paused)
        return;
    if (pressMovementKey(keys, code, now)) {
        if (running)
            keys->lastRunningPress = now;
        return;
    }
    switch (code) {
    case 'r':
        keys->runningToggled = !keys->runningToggled;
        keys->redrawWanted = 1;
        break;
    case 't': keys->textureToggles++; break;
    case 'f': keys->fisheyeToggles++; break;
    case 'm':
        keys->viewPresses++;
        keys->redrawWanted = 1;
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

FrameControls controlsForFrame(Keyboard *keys, double now)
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

int keysWantFrames(const Keyboard *keys, double now)
{
    for (int i = 0; i < HOLD_COUNT; i++)
        if (isHeld(keys->lastPress[i], now))
            return TRUE;
    return keys->textureToggles > 0 || keys->fisheyeToggles > 0;
}

/* ---- Reading the keyboard ---- */

/* Decodes and handles the keys read so far; with giveUp, a sequence still unfinished is dropped too. */
static void takeKeys(Keyboard *keys, double now, int giveUp)
{
    KeyReader *reader = &keys->reader;
    size_t used = 0;
    while (used < reader->length && !keys->quitRequested) {
        Key key;
        size_t length = decodeKey(reader->bytes + used, reader->length - used, &key);
        if (length == 0) {
            if (!giveUp)
                break;
            length = 1; /* the ESC on its own */
        }
        handleKey(keys, key, now);
        used += length;
    }
    if (used > 0) {
        memmove(reader->bytes, reader->bytes + used, reader->length - used);
        reader->length -= used;
        reader->waitingSince = now;
    }
}

int readKeys(Keyboard *keys, double now)
{
    KeyReader *reader = &keys->reader;
    size_t before = reader->length;
    ssize_t got = read(STDIN_FILENO, reader->bytes + before, sizeof reader->bytes - before);
    if (got < 0)
        return errno == EINTR || errno == EAGAIN ? 0 : -1;
    if (got == 0)
        return -1;
    reader->length += (size_t)got;
    if (before == 0)
        reader->waitingSince = now;
    takeKeys(keys, now, FALSE);
    return 0;
}

void giveUpOnStaleSequence(Keyboard *keys, double now)
{
    KeyReader *reader = &keys->reader;
    if (reader->length > 0 && now - reader->waitingSince >= ESCAPE_WAIT_SECONDS)
        takeKeys(keys, now, TRUE);
}

double staleSequenceDeadline(const Keyboard *keys)
{
    return keys->reader.length > 0 ? keys->reader.waitingSince + ESCAPE_WAIT_SECONDS : -1;
}


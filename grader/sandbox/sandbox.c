/*
 * sandbox.c - starting, watching and stopping untrusted children.
 *
 * Between fork and exec the child only makes async-signal-safe calls: it sets
 * its limits, becomes a session leader, arranges its descriptors and (for a
 * probe) installs the loader filter. If exec fails it reports errno through
 * a close-on-exec pipe, so the parent can tell "could not start" from "ran
 * and failed".
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include "sandbox/sandbox.h"
#include "sandbox/landlock.h"
#include "sandbox/seccomp.h"
#include "core/memory.h"
#include "core/limits.h"

double monotonicSeconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return now.tv_sec + now.tv_nsec / 1e9;
}

void captureInit(Capture *capture, size_t limit)
{
    capture->text = allocate(limit + 1);
    capture->length = 0;
    capture->limit = limit;
    capture->total = 0;
    capture->text[0] = '\0';

}

void captureFree(Capture *capture)
{
    free(capture->text);
    capture->text = NULL;
    capture->length = capture->limit = capture->total = 0;
}

static void captureAppend(Capture *capture, const char *bytes, size_t count)
{
    if (!capture)
        return;
    capture->total += count;
    size_t room = capture->limit - capture->length;
    size_t kept = count < room ? count : room;
    if (kept) {
        memcpy(capture->text + capture->length, bytes, kept);
        capture->length += kept;
        capture->text[capture->length] = '\0';
    }
}

static void setLimit(int resource, rlim_t value)
{
    struct rlimit limit = {value, value};
    setrlimit(resource, &limit);
}

/* Closes every descriptor from `from` up: the child must not inherit the grader's files. */
static void closeDescriptorsFrom(int from)
{
#if defined(SYS_close_range)
    if (syscall(SYS_close_range, (unsigned)from, ~0u, 0u) == 0)
        return;
#endif
    long max = sysconf(_SC_OPEN_MAX);
    if (max < 0 || max > 65536)
        max = 65536;
    for (int fd = from; fd < max; fd++)
        close(fd);
}

static void applyLimits(const Limits *limits)
{
    if (limits->cpuSeconds > 0) {
        rlim_t seconds = (rlim_t)limits->cpuSeconds + (limits->cpuSeconds > (rlim_t)limits->cpuSeconds);
        /* SIGXCPU at the soft limit can be ignored; the hard limit a second later kills. */
        struct rlimit cpu = {seconds, seconds + 1};
        setrlimit(RLIMIT_CPU, &cpu);
    }
    if (limits->memoryBytes)
        setLimit(RLIMIT_AS, limits->memoryBytes);
    setLimit(RLIMIT_FSIZE, limits->fileBytes);
    if (limits->openFiles)
        setLimit(RLIMIT_NOFILE, (rlim_t)limits->openFiles);
    setLimit(RLIMIT_CORE, CORE_DUMP_BYTES);
}

/* Runs in the child; never returns. */
static void becomeChild(const SpawnSpec *spec, int inputFd, int outputFd, int resultFd, int reportFd)
{
    static char *const emptyEnvironment[] = {NULL};
    setsid();
#ifdef __linux__
    /* If the grader dies, so does every child it started. */
    prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0);
#endif
    for (int sig = 1; sig < 32; sig++)
        if (sig != SIGKILL && sig != SIGSTOP)
            signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);

    /* Lift every descriptor out of the way first, so that no dup2 clobbers another. */
    int lifted[4] = {inputFd, outputFd, resultFd, reportFd};
    for (int i = 0; i < 4; i++)
        if (lifted[i] >= 0 && (lifted[i] = fcntl(lifted[i], F_DUPFD_CLOEXEC, 10)) < 0)
            _exit(126);
    int report = 4;
    if (dup2(lifted[0], 0) < 0 || dup2(lifted[1], 1) < 0 || dup2(lifted[1], 2) < 0 ||
        (lifted[2] >= 0 && dup2(lifted[2], 3) < 0) || dup2(lifted[3], report) < 0)
        _exit(126);
    fcntl(report, F_SETFD, FD_CLOEXEC);
    closeDescriptorsFrom(5);

    if (spec->workDir && chdir(spec->workDir) != 0) {
        int failure = errno;
        (void)!write(report, &failure, sizeof failure);
        _exit(126);
    }
    applyLimits(&spec->limits);
    if (spec->confinement == CONFINE_FILES &&
        restrictFileAccess(spec->readablePaths, spec->writablePath) != 0 && landlockAvailable()) {
        int failure = errno;
        (void)!write(report, &failure, sizeof failure);
        _exit(126);
    }
    if (spec->confinement == CONFINE_PROBE && installLoaderFilter() != 0 && seccompAvailable()) {
        int failure = errno;
        (void)!write(report, &failure, sizeof failure);
        _exit(126);
    }
    execve(spec->path, spec->argv, spec->envp ? spec->envp : emptyEnvironment);
    int failure = errno;
    (void)!write(report, &failure, sizeof failure);
    _exit(127);
}

int spawnChild(const SpawnSpec *spec, Child *child, char *error, size_t errorSize)
{
    int output[2] = {-1, -1}, result[2] = {-1, -1}, report[2] = {-1, -1};
    int input = spec->stdinFd;
    int ownInput = 0;
    memset(child, 0, sizeof *child);
    child->resultFd = child->outputFd = -1;
    if (input < 0) {
        input = open("/dev/null", O_RDONLY | O_CLOEXEC);
        ownInput = 1;
    }
    int ownOutput = spec->outputFd < 0;
    if (!ownOutput)
        output[1] = spec->outputFd;
    if (input < 0 || (ownOutput && pipe2(output, O_CLOEXEC) != 0) || pipe2(report, O_CLOEXEC) != 0 ||
        (spec->wantResultPipe && pipe2(result, O_CLOEXEC) != 0)) {
        snprintf(error, errorSize, "cannot make pipes: %s", strerror(errno));
        goto fail;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(error, errorSize, "cannot fork: %s", strerror(errno));
        goto fail;
    }
    if (pid == 0)
        becomeChild(spec, input, output[1], result[1], report[1]);

    if (ownOutput)
        close(output[1]);
    close(report[1]);
    if (result[1] >= 0)
        close(result[1]);
    if (ownInput)
        close(input);
    child->pid = pid;
    child->outputFd = output[0];
    child->resultFd = result[0];

    int failure = 0;
    ssize_t got;
    do
        got = read(report[0], &failure, sizeof failure);
    while (got < 0 && errno == EINTR);
    close(report[0]);
    if (got == (ssize_t)sizeof failure) {
        killChild(child);
        snprintf(error, errorSize, "cannot start %s: %s", spec->path, strerror(failure));
        return -1;
    }
    return 0;

fail:
    if (!ownOutput)
        output[1] = -1; /* the caller's */
    for (int i = 0; i < 2; i++) {
        if (output[i] >= 0)
            close(output[i]);
        if (result[i] >= 0)
            close(result[i]);
        if (report[i] >= 0)
            close(report[i]);
    }
    if (ownInput && input >= 0)
        close(input);
    return -1;
}

/* Reads what output is waiting, keeping a capped copy. Returns FALSE at end of output. */
static int drainOutput(Child *child, Capture *capture)
{
    char buffer[8192];
    ssize_t got = read(child->outputFd, buffer, sizeof buffer);
    if (got > 0) {
        captureAppend(capture, buffer, (size_t)got);
        return 1;
    }
    if (got < 0 && (errno == EINTR || errno == EAGAIN))
        return 1;
    close(child->outputFd);
    child->outputFd = -1;
    return 0;
}

static int millisecondsUntil(double deadline)
{
    double left = deadline - monotonicSeconds();
    if (left <= 0)
        return 0;
    return left > 3600 ? 3600000 : (int)(left * 1000) + 1;
}

double childCpuSeconds(const Child *child)
{
    if (child->reaped)
        return child->cpuSeconds;
#ifdef __linux__
    char path[64], text[1024];
    snprintf(path, sizeof path, "/proc/%d/stat", (int)child->pid);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    ssize_t length = read(fd, text, sizeof text - 1);
    close(fd);
    if (length <= 0)
        return -1;
    text[length] = '\0';
    /* Fields 14 and 15, user and system time in ticks, come after the ")" that ends the name. */
    char *at = strrchr(text, ')');
    unsigned long user, system;
    if (!at || sscanf(at + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &user, &system) != 2)
        return -1;
    return (double)(user + system) / (double)sysconf(_SC_CLK_TCK);
#else
    (void)child;
    return -1;
#endif
}

/*
 * The read behind both entry points. With a cpuBudget, the time limit is the
 * child's CPU time, not the clock's: a child that has not used its budget
 * when the clock runs out is waiting for a processor (the machine is busy),
 * not looping, and is given more time, up to wallCap seconds in all.
 */
static ReadOutcome readUntil(Child *child, void *buffer, size_t size, double deadline, double cpuBudget,
                             double wallCap, Capture *capture)
{
    char *into = buffer;
    size_t have = 0;
    double start = monotonicSeconds(), cpuAtStart = cpuBudget > 0 ? childCpuSeconds(child) : -1;
    while (have < size) {
        if (child->resultFd < 0)
            return READ_CLOSED;
        struct pollfd watch[2] = {{child->resultFd, POLLIN, 0}, {child->outputFd, POLLIN, 0}};
        int count = child->outputFd >= 0 ? 2 : 1;
        int wait = millisecondsUntil(deadline);
        if (wait == 0) {
            double used = cpuAtStart >= 0 ? childCpuSeconds(child) - cpuAtStart : -1;
            if (used >= 0 && used < cpuBudget && monotonicSeconds() - start < wallCap) {
                double left = cpuBudget - used;
                deadline = monotonicSeconds() + (left > 0.05 ? left : 0.05);
                if (deadline > start + wallCap)
                    deadline = start + wallCap;
                continue;
            }
            return READ_TIMEOUT;
        }
        int ready = poll(watch, (nfds_t)count, wait);
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready < 0)
            return READ_CLOSED;
        if (count == 2 && watch[1].revents)
            drainOutput(child, capture);
        if (watch[0].revents) {
            ssize_t got = read(child->resultFd, into + have, size - have);
            if (got < 0 && (errno == EINTR || errno == EAGAIN))
                continue;
            if (got <= 0)
                return READ_CLOSED;
            have += (size_t)got;
        }
    }
    return READ_OK;
}

ReadOutcome readFromChild(Child *child, void *buffer, size_t size, double deadline, Capture *capture)
{
    return readUntil(child, buffer, size, deadline, 0, 0, capture);
}

ReadOutcome readFromChildWithinCpu(Child *child, void *buffer, size_t size, double cpuSeconds, double wallCap,
                                   Capture *capture)
{
    /* A wall cap shorter than the CPU budget ends the wait first. */
    double first = cpuSeconds < wallCap ? cpuSeconds : wallCap;
    return readUntil(child, buffer, size, monotonicSeconds() + (first > 0 ? first : 0), cpuSeconds, wallCap, capture);
}

static void closeChildPipes(Child *child)
{
    if (child->resultFd >= 0)
        close(child->resultFd);
    if (child->outputFd >= 0)
        close(child->outputFd);
    child->resultFd = child->outputFd = -1;
}

/* waitpid that also keeps the child's processor time, which the stage's budget is counted in. */
static pid_t reapChild(Child *child, int flags)
{
    struct rusage usage;
    pid_t done = wait4(child->pid, &child->status, flags, &usage);
    if (done == child->pid)
        child->cpuSeconds = (double)usage.ru_utime.tv_sec + usage.ru_utime.tv_usec / 1e6 +
                            (double)usage.ru_stime.tv_sec + usage.ru_stime.tv_usec / 1e6;
    return done;
}

int childHasExited(Child *child)
{
    if (!child->reaped && reapChild(child, WNOHANG) == child->pid) {
        child->reaped = 1;
        kill(-child->pid, SIGKILL); /* anything it left behind in its group */
        closeChildPipes(child);
    }
    return child->reaped;
}

int killChild(Child *child)
{
    if (!child->reaped && child->pid > 0) {
        /* The child is a session leader, so its process group holds whatever it started. */
        kill(-child->pid, SIGKILL);
        kill(child->pid, SIGKILL);
        while (reapChild(child, 0) < 0 && errno == EINTR)
            ;
        child->reaped = 1;
    }
    closeChildPipes(child);
    return child->status;
}

int waitForChild(Child *child, double deadline, Capture *capture, int *timedOut)
{
    *timedOut = 0;
    while (!child->reaped) {
        pid_t done = reapChild(child, WNOHANG);
        if (done == child->pid) {
            child->reaped = 1;
            break;
        }
        int wait = millisecondsUntil(deadline);
        if (wait == 0) {
            *timedOut = 1;
            return killChild(child);
        }
        if (child->outputFd >= 0) {
            struct pollfd watch = {child->outputFd, POLLIN, 0};
            if (poll(&watch, 1, wait < 50 ? wait : 50) > 0)
                drainOutput(child, capture);
        } else {
            struct timespec pause = {0, 2000000};
            nanosleep(&pause, NULL);
        }
    }
    /* Whatever it printed just before exiting is still in the pipe. */
    while (child->outputFd >= 0) {
        struct pollfd watch = {child->outputFd, POLLIN, 0};
        if (poll(&watch, 1, 0) <= 0 || !drainOutput(child, capture))
            break;
    }
    /* A grandchild could still hold the pipe open; it goes with the group. */
    kill(-child->pid, SIGKILL);
    closeChildPipes(child);
    return child->status;
}

typedef struct {
    int number;
    const char *name;
    const char *meaning;
} SignalName;

static const SignalName SIGNAL_NAMES[] = {
    {SIGSEGV, "SIGSEGV", "segmentation fault: a bad pointer or array index"},
    {SIGBUS, "SIGBUS", "bus error: a bad pointer"},
    {SIGFPE, "SIGFPE", "arithmetic error, such as an integer division by zero"},
    {SIGILL, "SIGILL", "illegal instruction"},
    {SIGABRT, "SIGABRT", "abort, often a failed assert"},
    {SIGKILL, "SIGKILL", "killed: over a time or memory limit"},
    {SIGXCPU, "SIGXCPU", "over the CPU time limit"},
    {SIGXFSZ, "SIGXFSZ", "tried to write a file"},
    {SIGSYS, "SIGSYS", "a forbidden system call"},
    {SIGTERM, "SIGTERM", "terminated"},
    {SIGPIPE, "SIGPIPE", "wrote to a closed pipe"},
};

void describeWaitStatus(int status, char *text, size_t size)
{
    if (WIFEXITED(status)) {
        snprintf(text, size, "exited with status %d", WEXITSTATUS(status));
    } else if (WIFSIGNALED(status)) {
        int sig = WTERMSIG(status);
        for (size_t i = 0; i < sizeof SIGNAL_NAMES / sizeof SIGNAL_NAMES[0]; i++) {
            if (SIGNAL_NAMES[i].number == sig) {
                snprintf(text, size, "killed by %s (%s)", SIGNAL_NAMES[i].name, SIGNAL_NAMES[i].meaning);
                return;
            }
        }
        snprintf(text, size, "killed by signal %d", sig);
    } else {
        snprintf(text, size, "stopped (status 0x%x)", (unsigned)status);
    }
}

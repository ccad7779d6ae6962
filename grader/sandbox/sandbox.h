/*
 * sandbox.h - running a program we do not trust: the compiler on student
 * source, or a probe that holds student code.
 *
 * A child gets its own session (so it cannot signal the grader's process
 * group), resource limits, a clean environment and no file descriptors but
 * the ones named here. A probe is also confined by seccomp before it execs
 * (see seccomp.h), and locks itself down further before student code runs.
 * The parent reads the child's results and output with deadlines, so a child
 * that hangs, floods or dies never stalls the grader.
 */
#ifndef GRADER_SANDBOX_H
#define GRADER_SANDBOX_H

#include <stddef.h>
#include <sys/types.h>

typedef struct {
    double cpuSeconds;    /* RLIMIT_CPU, rounded up; 0 leaves it */
    size_t memoryBytes;   /* RLIMIT_AS; 0 leaves it */
    size_t fileBytes;     /* RLIMIT_FSIZE: the largest file the child may write */
    int openFiles;        /* RLIMIT_NOFILE; 0 leaves it */
} Limits;

typedef enum {
    CONFINE_LIMITS_ONLY,  /* rlimits and a session of its own */
    CONFINE_FILES,        /* also reads only readablePaths, writes only writablePath: the compiler */
    CONFINE_PROBE         /* rlimits, no new privileges and the loader seccomp filter: a probe */
} Confinement;

typedef struct {
    const char *path;        /* the program; argv[0] is separate */
    char *const *argv;
    char *const *envp;       /* the whole environment; NULL gives an empty one */
    const char *workDir;     /* NULL: the grader's own */
    int stdinFd;             /* becomes the child's fd 0; -1 gives /dev/null */
    int outputFd;            /* becomes its fd 1 and 2; -1 gives a pipe to the parent */
    int wantResultPipe;      /* the child's fd 3 is a pipe to the parent */
    Limits limits;
    Confinement confinement;
    const char *const *readablePaths; /* CONFINE_FILES: NULL-terminated */
    const char *writablePath;         /* CONFINE_FILES */
} SpawnSpec;

/* What a child printed: the first `limit` bytes kept, the rest counted. */
typedef struct {
    char *text;
    size_t length;
    size_t limit;
    size_t total;
} Capture;

typedef struct {
    pid_t pid;               /* also its process group and session */
    int resultFd;            /* read end of its fd 3, or -1 */
    int outputFd;            /* read end of its stdout and stderr, -1 once drained */
    int reaped;
    int status;              /* wait status once reaped */
    double cpuSeconds;       /* its processor time (user and system), once reaped */
} Child;

typedef enum { READ_OK, READ_CLOSED, READ_TIMEOUT } ReadOutcome;

/* Starts the child. Returns 0, or -1 with a one-line message in error. */
int spawnChild(const SpawnSpec *spec, Child *child, char *error, size_t errorSize);

/*
 * Reads exactly size bytes of the child's results into buffer, draining its
 * output into capture (which may be NULL) meanwhile. Gives up at deadline, a
 * time on monotonicSeconds()'s clock. READ_CLOSED: the child closed its end
 * or exited first.
 */
ReadOutcome readFromChild(Child *child, void *buffer, size_t size, double deadline, Capture *capture);

/*
 * The same, limited by the child's CPU time rather than the clock: it may use
 * cpuSeconds of processor time (a child starved of the processor by a busy
 * machine gets longer), and no more than wallCap seconds in all.
 */
ReadOutcome readFromChildWithinCpu(Child *child, void *buffer, size_t size, double cpuSeconds, double wallCap,
                                   Capture *capture);

/* The CPU time (user and system) the child has used so far, or -1 where it cannot be read. */
double childCpuSeconds(const Child *child);

/*
 * Waits for the child to exit, draining its output, until deadline; then kills
 * it. Sets *timedOut. Returns the wait status.
 */
int waitForChild(Child *child, double deadline, Capture *capture, int *timedOut);

/* Reaps the child if it has exited; returns TRUE once it has. Does not block. */
int childHasExited(Child *child);

/* Kills the child's process group, reaps it, closes its pipes; returns the wait status. */
int killChild(Child *child);

/* Describes a wait status in a few words: "exited with status 3", "killed by SIGSEGV (segmentation fault)". */
void describeWaitStatus(int status, char *text, size_t size);

double monotonicSeconds(void);

void captureInit(Capture *capture, size_t limit);
void captureFree(Capture *capture);

#endif

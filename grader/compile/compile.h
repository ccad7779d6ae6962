/*
 * compile.h - turning a submission's files into libraries a probe can load.
 *
 * Each of the four student files is compiled on its own (so one that does
 * not compile costs only its own stages), position-independent and without
 * optimisation (so every call between functions stays a call, which is what
 * lets a probe swap in the reference for all but the function under test),
 * and linked into its own shared library with nothing of its own to run at
 * load time. The compiler runs in the sandbox, able to read only the system
 * headers and the kit's, and to write only the work folder. One file's runs
 * (its tries and its link) share one budget on the clock, and the whole
 * build another, so a submission's build ends within BUILD_SECONDS.
 */
#ifndef GRADER_COMPILE_H
#define GRADER_COMPILE_H

#include "compile/objectfile.h"
#include "core/functions.h"
#include "core/paths.h"

#define BUILD_REASON_LIMIT 600

typedef struct {
    const char *kitDir;            /* the official headers and unedited student files (skeleton/) */
    const char *skeletonLibDir;    /* the unedited files prebuilt as NAME.so, or NULL to build them */
    const char *compiler;          /* default "cc", found on PATH */
    int jobs;                      /* compilers at once; default 2 */
    int withRenderer;              /* renderer.c too (only the comparison draws the scene) */
    long sourceLimit;              /* largest source file accepted, default SOURCE_FILE_BYTES */
    double fileSeconds;            /* every compiler run of one file together, default FILE_BUILD_SECONDS */
    double buildSeconds;           /* the whole build, default BUILD_SECONDS (core/limits.h) */
} BuildOptions;

typedef enum {
    FILE_COMPILED,      /* compiled and loadable */
    FILE_NOT_SUBMITTED, /* absent: the unedited skeleton's file stands in */
    FILE_FAILED,        /* did not compile or link */
    FILE_REFUSED,       /* not compiled or not loaded, for the reason given */
    FILE_SKIPPED        /* not needed for this run */
} FileOutcome;

typedef struct {
    FileOutcome outcome;
    char reason[BUILD_REASON_LIMIT];     /* one line, for FAILED and REFUSED */
    char *diagnostics;                   /* the compiler's messages (errors and warnings), or NULL */
    int warnings, errors;
    char libraryPath[PATH_LIMIT];  /* the library to load; empty if none */
    SymbolTable symbols;                 /* of the student's object */
    unsigned long renamed;               /* bit per FunctionId recompiled under another name: its type differs */
    char renamedNames[BUILD_REASON_LIMIT]; /* every such name, provided ones too, for the report */
    unsigned long madeStatic;            /* bit per FunctionId the file declares static */
    char staticNames[BUILD_REASON_LIMIT];
    int definesMain;
    char providedNames[BUILD_REASON_LIMIT]; /* the kit's own functions it defines too (2015 files do) */
    char undefinedNames[BUILD_REASON_LIMIT]; /* names it uses that nothing defines */
    double seconds;
} FileBuild;

typedef struct {
    char workDir[PATH_LIMIT];
    FileBuild files[STUDENT_FILE_COUNT];
    char functionProblem[FUNCTION_COUNT][BUILD_REASON_LIMIT]; /* "" when callable */
    double compileSeconds;               /* wall time of the whole build */
    double compilePhaseSeconds, linkPhaseSeconds; /* its two phases */
} Build;

void defaultBuildOptions(BuildOptions *options);

/* Builds the submission in dir. Returns 0 (whatever the files did), or -1 with a message
   when the grader itself could not work (no compiler, no work folder). */
int buildSubmission(const char *dir, const BuildOptions *options, Build *build, char *error,
                    size_t errorSize);

/* The libraries to load, in file order; returns how many. */
int buildLibraries(const Build *build, const char **paths, int capacity);

/* Removes the work folder and frees everything. */
void freeBuild(Build *build);

#endif

/*
 * builder.h - what the parts of one submission's build share (compile/ only).
 *
 * compile.c runs the jobs: for each student file, a sandboxed compile, then,
 * once every file has compiled, a sandboxed link. The other files each do
 * one part of a job:
 *   compiler.c     finding the compiler, what it may read, running it, reading its log
 *   includes.c     refusing a file that included something outside the kit and the system headers
 *   source_copy.c  copying a student's file into the work folder (2015 static declarations made extern)
 *   renames.c      kit names a file declares with other types or static: renamed, then compiled again
 *   symbols.c      what each object defines and uses: stand-ins, and which functions a probe can call
 */
#ifndef GRADER_BUILDER_H
#define GRADER_BUILDER_H

#include <stddef.h>
#include "compile/compile.h"
#include "sandbox/sandbox.h"

#define MAX_RENAMES 24
#define MAX_ATTEMPTS 3

typedef enum { STEP_COMPILE, STEP_LINK, STEP_DONE } Step;

typedef struct {
    StudentFileId file;
    Step step;
    int attempts;
    char renames[MAX_RENAMES][64];
    char renamedForStatic[MAX_RENAMES]; /* TRUE: it clashed by being static, not by its type */
    int renameCount;
    Child child;
    int running;
    double deadline;
    double started;
    int outOfTime;                      /* which budget ends this job's current run first */
} Job;

/* The two budgets a run may end in; startCompiler returns OUT_OF_TIME when either is spent. */
enum { TIME_FILE = 1, TIME_BUILD = 2 };
#define OUT_OF_TIME (-2)

typedef struct {
    const BuildOptions *options;
    Build *build;
    char compiler[PATH_LIMIT];
    const char *readable[24];
    char resolved[24][PATH_LIMIT]; /* readable[], each resolved once (checking includes resolves a lot) */
    int resolvedCount;
    char environment[4][PATH_LIMIT + 32]; /* NAME=, a path, and for PATH the system folders after it */
    char *envp[5];
    double deadline;                      /* when the whole build's budget ends */
    char hidden[4][PATH_LIMIT + 1];       /* the kit's and the work folder's paths, as given and resolved, with a
                                             '/' after each: left out of what a report shows */
} Builder;

/* compiler.c */
int findProgram(const char *name, char *path, size_t size);
void prepareCompiler(Builder *builder);
/* Returns 0, -1 when the compiler could not start, or OUT_OF_TIME when the job's budget is spent. */
int startCompiler(Builder *builder, Job *job, char **argv, const char *logName);
int readableByCompiler(const Builder *builder, const char *path);
char *readLog(const char *path);
char *hideGraderPaths(const Builder *builder, const char *text);
int countOccurrences(const char *text, const char *needle);
void baseName(StudentFileId file, char *out, size_t size);
void appendName(char *list, size_t size, const char *name);

/* includes.c */
int findForbiddenInclude(const Builder *builder, const char *dependencies, char *offender, size_t size);

/* source_copy.c */
int copySource(const char *dir, StudentFileId file, const Builder *builder, char *reason, size_t size);

/* renames.c */
int writeRenamingPrelude(const Builder *builder, const Job *job, char *path, size_t size);
int noteConflictingTypes(Job *job, const char *messages);
void recordRenames(const Job *job, FileBuild *result);

/* symbols.c */
int writeStandIns(Builder *builder, Job *job, char *path, size_t size);
void noteProvidedCopies(FileBuild *result);
void findFunctions(Build *build);

#endif

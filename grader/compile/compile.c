/*
 * compile.c - building a submission: copy, compile, check, link, check again.
 *
 * Each file goes through a small pipeline of sandboxed compiler runs (a job),
 * and several files go through at once: a file's step starts when its
 * previous step has exited. Linking waits until every file has compiled,
 * because a file's stand-ins depend on what the others define. The steps'
 * parts live beside this file (builder.h lists them).
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "compile/builder.h"
#include "core/limits.h"
#include "core/text_buffer.h"
#include "core/memory.h"

void defaultBuildOptions(BuildOptions *options)
{
    memset(options, 0, sizeof *options);
    options->compiler = "cc";
    options->jobs = 2;
    options->sourceLimit = SOURCE_FILE_BYTES;
    options->fileSeconds = FILE_BUILD_SECONDS;
    options->buildSeconds = BUILD_SECONDS;
}

/* Takes a job whose run could not start or was stopped for time; refuses its file, saying which budget
   was spent. */
static void refuseForTime(Builder *builder, Job *job)
{
    FileBuild *result = &builder->build->files[job->file];
    const char *name = STUDENT_FILE_NAMES[job->file];
    result->outcome = FILE_REFUSED;
    if (job->outOfTime == TIME_BUILD)
        formatText(result->reason, sizeof result->reason,
                   "%s was not built: the submission's compile budget (%.0f s for every file together) ran out",
                   name, builder->options->buildSeconds);
    else
        formatText(result->reason, sizeof result->reason,
                   "%s used up its compile budget: every try at compiling it and its link may take %.0f s together",
                   name, builder->options->fileSeconds);
    job->step = STEP_DONE;
}

static int startCompile(Builder *builder, Job *job)
{
    char base[32], source[40], object[40], dependencies[40], log[40], prelude[PATH_LIMIT];
    baseName(job->file, base, sizeof base);
    formatText(source, sizeof source, "%s.c", base);
    formatText(object, sizeof object, "%s.o", base);
    formatText(dependencies, sizeof dependencies, "%s.d", base);
    formatText(log, sizeof log, "%s.compile.log", base);
    char *argv[32];
    int argc = 0;
    argv[argc++] = (char *)builder->compiler;
    /* A function in a section of its own, so that every call, to a static helper too, leaves a relocation
       that tells the call graph (grading/together.h). */
    static const char *const flags[] = {"-std=gnu99", "-fPIC", "-O0", "-ffunction-sections",
                                        "-fsemantic-interposition", "-fno-common", "-Wall", "-Wextra",
                                        "-fdiagnostics-color=never", "-MD"};
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
        argv[argc++] = (char *)flags[i];
    argv[argc++] = "-MF";
    argv[argc++] = dependencies;
    argv[argc++] = "-I";
    argv[argc++] = (char *)builder->options->kitDir;
    /* Stand-ins for SDL's headers, which files written against the 2015 kit include. */
    char sdlStandIns[PATH_LIMIT];
    joinPath(sdlStandIns, sizeof sdlStandIns, builder->options->kitDir, "engine/sdl");
    argv[argc++] = "-I";
    argv[argc++] = sdlStandIns;
    if (job->renameCount) {
        if (writeRenamingPrelude(builder, job, prelude, sizeof prelude) != 0)
            return -1;
        argv[argc++] = "-include";
        argv[argc++] = prelude;
    }
    argv[argc++] = "-c";
    argv[argc++] = source;
    argv[argc++] = "-o";
    argv[argc++] = object;
    argv[argc] = NULL;
    job->attempts++;
    return startCompiler(builder, job, argv, log);
}

static int startLink(Builder *builder, Job *job)
{
    char base[32], object[40], library[40], log[40];
    baseName(job->file, base, sizeof base);
    formatText(object, sizeof object, "%s.o", base);
    formatText(library, sizeof library, "%s.so", base);
    formatText(log, sizeof log, "%s.link.log", base);
    /* No start files and no libraries of its own: nothing in it runs while it loads.
       libgcc's helpers are static and run nothing either. */
    char standIns[PATH_LIMIT];
    int withStandIns = writeStandIns(builder, job, standIns, sizeof standIns) > 0;
    char *argv[] = {(char *)builder->compiler, "-shared", "-nostdlib", "-fPIC", "-Wl,-z,noexecstack", "-o",
                    library, object, withStandIns ? standIns : "-lgcc", "-lgcc", NULL};
    return startCompiler(builder, job, argv, log);
}

static void finishCompile(Builder *builder, Job *job, int timedOut)
{
    FileBuild *result = &builder->build->files[job->file];
    char base[32], path[PATH_LIMIT], name[64];
    baseName(job->file, base, sizeof base);
    formatText(name, sizeof name, "%s.compile.log", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    free(result->diagnostics);
    char *log = readLog(path);
    result->diagnostics = log ? hideGraderPaths(builder, log) : NULL;
    free(log);

    formatText(name, sizeof name, "%s.d", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    char offender[PATH_LIMIT];
    if (findForbiddenInclude(builder, path, offender, sizeof offender)) {
        free(result->diagnostics);
        result->diagnostics = NULL; /* they could quote the file */
        result->outcome = FILE_REFUSED;
        char *shown = hideGraderPaths(builder, offender);
        formatText(result->reason, sizeof result->reason,
                   "%s includes %.200s, which is outside the kit and the C library", STUDENT_FILE_NAMES[job->file],
                   shown);
        free(shown);
        job->step = STEP_DONE;
        return;
    }
    const char *messages = result->diagnostics ? result->diagnostics : "";
    result->warnings = countOccurrences(messages, ": warning:");
    result->errors = countOccurrences(messages, ": error:") + countOccurrences(messages, ": fatal error:");
    recordRenames(job, result);
    if (timedOut) {
        refuseForTime(builder, job);
        return;
    }
    int compiled = WIFEXITED(job->child.status) && WEXITSTATUS(job->child.status) == 0;
    /* Another try, under the file's budget: whatever the file declares on each, its tries end with it. */
    if (!compiled && job->attempts < MAX_ATTEMPTS && noteConflictingTypes(job, messages) > 0) {
        int started = startCompile(builder, job);
        if (started == 0)
            return;
        if (started == OUT_OF_TIME) {
            refuseForTime(builder, job);
            return;
        }
    }
    if (!compiled && result->errors == 0) {
        /* No error of the file's own: a limit stopped the compiler ("virtual memory exhausted", a signal). */
        result->outcome = FILE_REFUSED;
        formatText(result->reason, sizeof result->reason,
                   "%s did not compile: the compiler stopped without naming an error in it (it may have run out "
                   "of its %d MiB of memory or %d MiB of output)",
                   STUDENT_FILE_NAMES[job->file], (int)(COMPILER_MEMORY_BYTES / MIB), (int)(COMPILER_FILE_BYTES / MIB));
        job->step = STEP_DONE;
        return;
    }
    if (!compiled) {
        result->outcome = FILE_FAILED;
        formatText(result->reason, sizeof result->reason, "%s did not compile (%d error%s)",
                   STUDENT_FILE_NAMES[job->file], result->errors, result->errors == 1 ? "" : "s");
        job->step = STEP_DONE;
        return;
    }
    formatText(name, sizeof name, "%s.o", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    char error[256];
    int read = readObjectSymbols(path, &result->symbols, error, sizeof error);
    if (read == OBJECT_TOO_LARGE) {
        result->outcome = FILE_REFUSED;
        formatText(result->reason, sizeof result->reason, "%s was not linked: %s", STUDENT_FILE_NAMES[job->file],
                   error);
        job->step = STEP_DONE;
        return;
    }
    if (read != 0) {
        result->outcome = FILE_FAILED;
        formatText(result->reason, sizeof result->reason, "%s: the compiled object is unreadable",
                 STUDENT_FILE_NAMES[job->file]);
        job->step = STEP_DONE;
        return;
    }
    const ObjectSymbol *main = findSymbol(&result->symbols, "main");
    result->definesMain = main && main->defined;
    noteProvidedCopies(result);
    job->step = STEP_LINK; /* once every file has compiled: see runJobs */
}

static void finishLink(Builder *builder, Job *job, int timedOut)
{
    FileBuild *result = &builder->build->files[job->file];
    char base[32], name[64], library[PATH_LIMIT], why[BUILD_REASON_LIMIT];
    baseName(job->file, base, sizeof base);
    formatText(name, sizeof name, "%s.so", base);
    joinPath(library, sizeof library, builder->build->workDir, name);
    job->step = STEP_DONE;
    if (timedOut) {
        refuseForTime(builder, job);
        return;
    }
    int linked = WIFEXITED(job->child.status) && WEXITSTATUS(job->child.status) == 0;
    if (!linked) {
        formatText(name, sizeof name, "%s.link.log", base);
        char log[PATH_LIMIT];
        joinPath(log, sizeof log, builder->build->workDir, name);
        char *read = readLog(log), *messages = read ? hideGraderPaths(builder, read) : NULL;
        free(read);
        result->outcome = FILE_FAILED;
        formatText(result->reason, sizeof result->reason, "%s compiled but did not link: %.300s",
                 STUDENT_FILE_NAMES[job->file], messages ? messages : "(no message)");
        free(messages);
        return;
    }
    int inert = checkLibraryIsInert(library, why, sizeof why);
    if (inert != 0) {
        result->outcome = FILE_REFUSED;
        formatText(result->reason, sizeof result->reason, "%s was not run: %.400s%s", STUDENT_FILE_NAMES[job->file],
                 why, inert > 0 ? "; the grader runs no code while loading a file" : "");
        return;
    }
    result->outcome = FILE_COMPILED;
    formatPath(result->libraryPath, sizeof result->libraryPath, "%s", library);
}

/* Reaps a finished step and starts the next; returns TRUE when the job is done (or waits to link). */
static int advanceJob(Builder *builder, Job *job)
{
    if (!job->running)
        return 1;
    int timedOut = 0;
    if (!childHasExited(&job->child)) {
        if (monotonicSeconds() < job->deadline)
            return 0;
        killChild(&job->child);
        timedOut = 1;
    }
    job->running = 0;
    builder->build->files[job->file].seconds += monotonicSeconds() - job->started;
    if (job->step == STEP_COMPILE)
        finishCompile(builder, job, timedOut);
    else
        finishLink(builder, job, timedOut);
    return !job->running;
}

static void useSkeletonFor(Builder *builder, StudentFileId file)
{
    FileBuild *result = &builder->build->files[file];
    char base[32], name[40];
    baseName(file, base, sizeof base);
    formatText(name, sizeof name, "%s.so", base);
    result->outcome = FILE_NOT_SUBMITTED;
    joinPath(result->libraryPath, sizeof result->libraryPath, builder->options->skeletonLibDir, name);
}

/* Decides which files need compiling; fills jobs[], returns how many. */
static int planJobs(Builder *builder, const char *dir, Job *jobs)
{
    int count = 0;
    for (int file = 0; file < STUDENT_FILE_COUNT; file++) {
        FileBuild *result = &builder->build->files[file];
        if (file == FILE_RENDERER && !builder->options->withRenderer) {
            result->outcome = FILE_SKIPPED;
            continue;
        }
        int copied = copySource(dir, (StudentFileId)file, builder, result->reason, sizeof result->reason);
        if (copied == 1 && builder->options->skeletonLibDir) {
            useSkeletonFor(builder, (StudentFileId)file);
            continue;
        }
        if (copied == 1) {
            /* No prebuilt skeleton: build the unedited file as if it had been submitted. */
            copied = copySource(builder->options->kitDir, (StudentFileId)file, builder, result->reason,
                                sizeof result->reason);
            if (copied == 0)
                result->outcome = FILE_NOT_SUBMITTED;
        }
        if (copied != 0) {
            result->outcome = FILE_REFUSED;
            continue;
        }
        memset(&jobs[count], 0, sizeof jobs[count]);
        jobs[count].file = (StudentFileId)file;
        jobs[count].step = STEP_COMPILE;
        count++;
    }
    return count;
}

typedef int (*StartStep)(Builder *builder, Job *job);

/* Runs one step of every job in `wanted`, a few at a time, until all have finished. */
static void runStep(Builder *builder, Job *jobs, int count, Step wanted, StartStep start)
{
    int next = 0, active = 0;
    int limit = builder->options->jobs > 0 ? builder->options->jobs : 1;
    for (;;) {
        while (active < limit && next < count) {
            Job *job = &jobs[next++];
            if (job->step != wanted)
                continue;
            int started = start(builder, job);
            if (started == OUT_OF_TIME) {
                refuseForTime(builder, job);
                continue;
            }
            if (started != 0) {
                FileBuild *result = &builder->build->files[job->file];
                result->outcome = FILE_FAILED;
                formatText(result->reason, sizeof result->reason, "%s: could not start the compiler",
                           STUDENT_FILE_NAMES[job->file]);
                job->step = STEP_DONE;
                continue;
            }
            active++;
        }
        for (int i = 0; i < next; i++)
            if (jobs[i].running && advanceJob(builder, &jobs[i]))
                active--;
        if (active == 0 && next == count)
            break;
        struct timespec pause = {0, 1000000};
        nanosleep(&pause, NULL);
    }
}

static void runJobs(Builder *builder, Job *jobs, int count)
{
    double start = monotonicSeconds();
    runStep(builder, jobs, count, STEP_COMPILE, startCompile);
    double compiled = monotonicSeconds();
    /* Linking waits for every file: stand-ins depend on what the others define. */
    runStep(builder, jobs, count, STEP_LINK, startLink);
    builder->build->compilePhaseSeconds = compiled - start;
    builder->build->linkPhaseSeconds = monotonicSeconds() - compiled;
}

int buildSubmission(const char *dir, const BuildOptions *options, Build *build, char *error,
                    size_t errorSize)
{
    memset(build, 0, sizeof *build);
    /* Each student file's path below dir must fit, or the file would seem not to be there. */
    size_t longest = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        longest = strlen(STUDENT_FILE_NAMES[f]) > longest ? strlen(STUDENT_FILE_NAMES[f]) : longest;
    if (checkPathRoom(dir, 1 + longest, error, errorSize) != 0)
        return -1;
    Builder builder;
    memset(&builder, 0, sizeof builder);
    builder.options = options;
    builder.build = build;
    builder.deadline = monotonicSeconds() + options->buildSeconds;
    if (findProgram(options->compiler ? options->compiler : "cc", builder.compiler,
                    sizeof builder.compiler) != 0) {
        formatText(error, errorSize, "cannot find the C compiler '%s' on PATH", options->compiler);
        return -1;
    }
    const char *tmp = getenv("TMPDIR");
    formatPath(build->workDir, sizeof build->workDir, "%s/raycaster-grade-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(build->workDir)) {
        formatText(error, errorSize, "cannot make a work folder in %s: %s", tmp && *tmp ? tmp : "/tmp",
                 strerror(errno));
        build->workDir[0] = '\0';
        return -1;
    }
    prepareCompiler(&builder);

    double start = monotonicSeconds();
    Job jobs[STUDENT_FILE_COUNT];
    int count = planJobs(&builder, dir, jobs);
    runJobs(&builder, jobs, count);
    findFunctions(build);
    build->compileSeconds = monotonicSeconds() - start;
    return 0;
}

int buildLibraries(const Build *build, const char **paths, int capacity)
{
    int count = 0;
    for (int file = 0; file < STUDENT_FILE_COUNT && count < capacity; file++)
        if (build->files[file].libraryPath[0])
            paths[count++] = build->files[file].libraryPath;
    return count;
}

/* The work folder is flat and holds only what the build wrote: remove its files, then it. */
static void removeWorkFolder(const char *dir)
{
    DIR *folder = opendir(dir);
    struct dirent *entry;
    while (folder && (entry = readdir(folder)) != NULL) {
        if (strcmp(entry->d_name, ".") == 0 || strcmp(entry->d_name, "..") == 0)
            continue;
        char path[PATH_LIMIT];
        if (joinPath(path, sizeof path, dir, entry->d_name) >= 0)
            unlink(path);
    }
    if (folder)
        closedir(folder);
    rmdir(dir);
}

void freeBuild(Build *build)
{
    for (int file = 0; file < STUDENT_FILE_COUNT; file++) {
        free(build->files[file].diagnostics);
        build->files[file].diagnostics = NULL;
        freeSymbolTable(&build->files[file].symbols);
    }
    if (build->workDir[0])
        removeWorkFolder(build->workDir);
    build->workDir[0] = '\0';
}

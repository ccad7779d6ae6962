/*
 * compile.c - building a submission: copy, compile, check, link, check again.
 *
 * Each file goes through a small pipeline of sandboxed compiler runs, and
 * several files go through at once: a file's step starts when its previous
 * step has exited. Compiler messages go to a file in the work folder, so a
 * chatty compiler never blocks on a full pipe.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "compile/compile.h"
#include "core/text_buffer.h"
#include "sandbox/landlock.h"
#include "linkage.h"
#include "sandbox/sandbox.h"
#include "core/memory.h"

#define DIAGNOSTICS_LIMIT (48 * 1024)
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
} Job;

typedef struct {
    const BuildOptions *options;
    Build *build;
    char compiler[PATH_LIMIT];
    const char *readable[24];
    char resolved[24][PATH_LIMIT]; /* readable[], each resolved once (checking includes resolves a lot) */
    int resolvedCount;
    char environment[4][PATH_LIMIT + 32]; /* NAME=, a path, and for PATH the system folders after it */
    char *envp[5];
} Builder;

void defaultBuildOptions(BuildOptions *options)
{
    memset(options, 0, sizeof *options);
    options->compiler = "cc";
    options->jobs = 2;
    options->sourceLimit = 1 << 20;
    options->compileSeconds = 30;
}

/* Takes a program name; finds it on PATH (or takes it as a path) and writes its full path. */
static int findProgram(const char *name, char *path, size_t size)
{
    if (strchr(name, '/'))
        return realpath(name, path) && access(path, X_OK) == 0 ? 0 : -1;
    const char *search = getenv("PATH");
    if (!search || !*search)
        search = "/usr/local/bin:/usr/bin:/bin";
    while (*search) {
        size_t length = strcspn(search, ":");
        char candidate[PATH_LIMIT];
        formatPath(candidate, sizeof candidate, "%.*s/%s", (int)length, search, name);
        char resolved[PATH_LIMIT];
        if (length && access(candidate, X_OK) == 0 && realpath(candidate, resolved) &&
            strlen(resolved) < size) {
            strcpy(path, resolved);
            return 0;
        }
        search += length + (search[length] == ':');
    }
    return -1;
}

/* Takes "linalg.c"; writes "linalg" (the name every artefact of that file shares). */
static void baseName(StudentFileId file, char *out, size_t size)
{
    formatText(out, size, "%.*s", (int)(strlen(STUDENT_FILE_NAMES[file]) - 2), STUDENT_FILE_NAMES[file]);
}

/*
 * What the compiler may read: its own programs and libraries, the system
 * headers, and the kit's headers. Not /etc, /home, /root or the grader's own
 * folders, where the reference solution and other students' work live.
 */
static void listReadablePaths(Builder *builder)
{
    static const char *const system[] = {"/usr/bin", "/usr/lib", "/usr/lib64", "/usr/libexec",
                                         "/usr/include", "/usr/local/include", "/usr/local/lib",
                                         "/bin", "/lib", "/lib64", "/etc/ld.so.cache",
                                         "/etc/alternatives", "/dev/null", "/dev/urandom", NULL};
    int count = 0;
    for (int i = 0; system[i]; i++)
        builder->readable[count++] = system[i];
    builder->readable[count++] = builder->options->kitDir;
    builder->readable[count] = NULL;
    builder->resolvedCount = 0;
    for (int i = 0; i < count; i++)
        if (realpath(builder->readable[i], builder->resolved[builder->resolvedCount]))
            builder->resolvedCount++;
    if (realpath(builder->build->workDir, builder->resolved[builder->resolvedCount]))
        builder->resolvedCount++;
}

static int underDirectory(const char *path, const char *resolvedDir)
{
    size_t length = strlen(resolvedDir);
    return strncmp(path, resolvedDir, length) == 0 && (path[length] == '/' || path[length] == '\0');
}

/* TRUE if the compiler may legitimately have read this (resolved) path. */
static int readableByCompiler(const Builder *builder, const char *path)
{
    for (int i = 0; i < builder->resolvedCount; i++)
        if (underDirectory(path, builder->resolved[i]))
            return 1;
    return 0;
}

/*
 * Reads the dependency file the compiler wrote and finds the first file it
 * included from outside the kit and the system headers. Returns TRUE and
 * writes it to offender when there is one.
 */
static int findForbiddenInclude(const Builder *builder, const char *dependencies, char *offender,
                                size_t size)
{
    FILE *file = fopen(dependencies, "r");
    if (!file)
        return 0;
    char token[PATH_LIMIT];
    size_t length = 0;
    int seenTarget = 0, found = 0, c;
    while (!found && (c = fgetc(file)) != EOF) {
        int ends = c == ' ' || c == '\t' || c == '\n';
        if (c == '\\') {
            int next = fgetc(file);
            if (next == '\n')
                ends = 1;
            else if (next != EOF && length + 1 < sizeof token)
                token[length++] = (char)next;
            if (!ends)
                continue;
        } else if (!ends && length + 1 < sizeof token) {
            token[length++] = (char)c;
            continue;
        }
        token[length] = '\0';
        if (length && !seenTarget) {
            seenTarget = token[length - 1] == ':';
        } else if (length && strcmp(token, ":") != 0) {
            /* The compiler ran in the work folder: its relative paths are relative to that, not to us. */
            char absolute[PATH_LIMIT], resolved[PATH_LIMIT];
            if (token[0] == '/')
                formatPath(absolute, sizeof absolute, "%s", token);
            else
                joinPath(absolute, sizeof absolute, builder->build->workDir, token);
            if (realpath(absolute, resolved) && !readableByCompiler(builder, resolved)) {
                formatPath(offender, size, "%s", token);
                found = 1;
            }
        }
        length = 0;
    }
    fclose(file);
    return found;
}

/* Reads at most DIAGNOSTICS_LIMIT bytes of a log; returns NULL if it is empty. */
static char *readLog(const char *path)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return NULL;
    char *text = allocate(DIAGNOSTICS_LIMIT + 64);
    size_t length = fread(text, 1, DIAGNOSTICS_LIMIT, file);
    int more = fgetc(file) != EOF;
    fclose(file);
    if (length == 0) {
        free(text);
        return NULL;
    }
    if (more)
        length += (size_t)sprintf(text + length, "\n[... compiler output truncated ...]\n");
    text[length] = '\0';
    return text;
}

static int countOccurrences(const char *text, const char *needle)
{
    int count = 0;
    for (const char *at = text; at && (at = strstr(at, needle)); at += strlen(needle))
        count++;
    return count;
}

/*
 * Rewrites the copy of a student file so that the kit's functions it declares
 * static (as the 2015 headers had them) are extern, callable by the probes
 * (skeleton/tools/linkage.h). Lines and columns stay where they were, so
 * compiler messages still point into the student's file. Returns 0 or -1.
 */
static int giveCopyExternalLinkage(const char *path)
{
    FILE *file = fopen(path, "r+b");
    if (!file)
        return -1;
    char *text = NULL;
    long length = fseek(file, 0, SEEK_END) == 0 ? ftell(file) : -1;
    /* The copy is no larger than the source limit copySource checked. */
    if (length >= 0 && fseek(file, 0, SEEK_SET) == 0 && (text = allocate((size_t)length + 1)) != NULL &&
        fread(text, 1, (size_t)length, file) == (size_t)length) {

        text[length] = '\0';
        if (giveKitNamesExternalLinkage(text, (size_t)length) > 0 &&
            (fseek(file, 0, SEEK_SET) != 0 || fwrite(text, 1, (size_t)length, file) != (size_t)length))
            length = -1;
    } else {
        length = -1;
    }
    free(text);
    return fclose(file) != 0 || length < 0 ? -1 : 0;
}

/*
 * Copies the student's file into the work folder. Returns 0 when copied, 1 when
 * it is not there, -1 when it is refused (reason written).
 */
static int copySource(const char *dir, StudentFileId file, const Builder *builder, char *reason,
                      size_t size)
{
    const char *name = STUDENT_FILE_NAMES[file];
    char from[PATH_LIMIT], to[PATH_LIMIT];
    if (joinPath(from, sizeof from, dir, name) != 0 || joinPath(to, sizeof to, builder->build->workDir, name) != 0) {
        checkPathRoom(from[0] ? builder->build->workDir : dir, strlen(name) + 1, reason, size);
        return -1;
    }
    struct stat status;
    if (lstat(from, &status) != 0)
        return 1;
    if (S_ISLNK(status.st_mode)) {
        formatText(reason, size, "%s is a symbolic link; submit the file itself", name);
        return -1;
    }
    if (!S_ISREG(status.st_mode)) {
        formatText(reason, size, "%s is not a regular file", name);
        return -1;
    }
    if (status.st_size > builder->options->sourceLimit) {
        formatText(reason, size, "%s is %lld bytes; the limit is %ld, so it was not compiled", name,
                 (long long)status.st_size, builder->options->sourceLimit);
        return -1;
    }
    int in = open(from, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    int out = in < 0 ? -1 : open(to, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    char buffer[65536];
    long total = 0;
    ssize_t got = 0;
    while (out >= 0 && (got = read(in, buffer, sizeof buffer)) > 0 && total <= builder->options->sourceLimit) {
        total += got;
        if (write(out, buffer, (size_t)got) != got) {
            got = -1;
            break;
        }
    }
    int failed = in < 0 || out < 0 || got < 0 || close(out) != 0;
    if (in >= 0)
        close(in);
    if (failed || total > builder->options->sourceLimit) {
        formatText(reason, size, "%s could not be read%s%s", name, failed ? ": " : " (it grew while copied)",
                 failed ? strerror(errno) : "");
        return -1;
    }
    /* Without Landlock the assembler's file directives are the one way round the include check. */
    if (!landlockAvailable()) {
        FILE *source = fopen(to, "rb");
        size_t length = source ? fread(buffer, 1, sizeof buffer - 1, source) : 0;
        if (source)
            fclose(source);
        buffer[length] = '\0';
        if (strstr(buffer, "incbin") || strstr(buffer, ".include")) {
            formatText(reason, size, "%s uses an assembler file directive, which the grader does not allow", name);
            return -1;
        }
    }
    if (giveCopyExternalLinkage(to) != 0) {
        formatText(reason, size, "%s could not be prepared for compiling: %s", name, strerror(errno));
        return -1;
    }
    return 0;
}

static int startCompiler(Builder *builder, Job *job, char **argv, const char *logName)
{
    char log[PATH_LIMIT], error[256];
    joinPath(log, sizeof log, builder->build->workDir, logName);
    int output = open(log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (output < 0)
        return -1;
    SpawnSpec spec;
    memset(&spec, 0, sizeof spec);
    spec.path = builder->compiler;
    spec.argv = argv;
    spec.envp = builder->envp;
    spec.workDir = builder->build->workDir;
    spec.stdinFd = -1;
    spec.outputFd = output;
    spec.limits.cpuSeconds = builder->options->compileSeconds;
    spec.limits.memoryBytes = (size_t)2 << 30;
    spec.limits.fileBytes = (size_t)64 << 20;
    spec.limits.openFiles = 256;
    spec.confinement = CONFINE_FILES;
    spec.readablePaths = builder->readable;
    spec.writablePath = builder->build->workDir;
    int started = spawnChild(&spec, &job->child, error, sizeof error);
    close(output);
    if (started != 0)
        return -1;
    job->running = 1;
    job->started = monotonicSeconds();
    job->deadline = job->started + builder->options->compileSeconds;
    return 0;
}

/* Writes a header that includes the kit's headers and renames the functions whose types clash. */
static int writeRenamingPrelude(const Builder *builder, const Job *job, char *path, size_t size)
{
    char base[32];
    baseName(job->file, base, sizeof base);
    formatPath(path, size, "%s/%s-prelude.h", builder->build->workDir, base);
    FILE *file = fopen(path, "w");
    if (!file)
        return -1;
    fputs("/* Written by the grader: the kit's declarations first, then the student's own\n"
          "   versions of these names kept apart, because their types differ from the kit's. */\n"
          "#include \"373gfx.h\"\n#include \"373assignment.h\"\n#include \"linalg.h\"\n#include \"player.h\"\n"
          "#include \"raycaster.h\"\n#include \"renderer.h\"\n#include \"map.h\"\n", file);
    for (int i = 0; i < job->renameCount; i++)
        fprintf(file, "#define %s %s__with_other_signature\n", job->renames[i], job->renames[i]);
    return fclose(file);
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
    static const char *const flags[] = {"-std=gnu99", "-fPIC", "-O0", "-fsemantic-interposition",
                                        "-fno-common", "-Wall", "-Wextra",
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

/* TRUE when a name could be a C identifier (only those can be given a stand-in). */
static int isIdentifier(const char *name)
{
    if (!*name || (*name >= '0' && *name <= '9'))
        return 0;
    for (const char *c = name; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_'))
            return 0;
    return 1;
}

static int definedByAnotherFile(const Build *build, StudentFileId self, const char *name)
{
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        const ObjectSymbol *symbol = f == (int)self ? NULL : findSymbol(&build->files[f].symbols, name);
        if (symbol && symbol->defined && symbol->binding != SYMBOL_LOCAL)
            return 1;
    }
    return 0;
}

/*
 * A name the file uses that nothing defines (not the kit, not the C library,
 * not the student's other files) would stop the whole library from loading.
 * Each gets a stand-in of zeroed memory, so that only the functions using it
 * fail (a call to it faults). Writes the stand-ins' source; returns how many.
 */
static int writeStandIns(Builder *builder, Job *job, char *path, size_t size)
{
    FileBuild *result = &builder->build->files[job->file];
    FILE *file = NULL;
    int count = 0;
    char base[32];
    baseName(job->file, base, sizeof base);
    formatPath(path, size, "%s/%s-stand-ins.c", builder->build->workDir, base);
    for (size_t i = 0; i < result->symbols.count; i++) {
        const ObjectSymbol *symbol = &result->symbols.symbols[i];
        const char *name = symbol->name;
        if (symbol->defined || !isIdentifier(name) || findStudentFunction(name) >= 0 || isProvidedName(name) ||
            dlsym(RTLD_DEFAULT, name) || definedByAnotherFile(builder->build, job->file, name) ||
            strncmp(name, "_GLOBAL_OFFSET_TABLE_", 21) == 0)
            continue;
        if (!file && !(file = fopen(path, "w")))
            return 0;
        fprintf(file, "char %s[256] __attribute__((aligned(16)));\n", name);
        size_t used = strlen(result->undefinedNames);
        formatText(result->undefinedNames + used, sizeof result->undefinedNames - used, "%s%s", used ? ", " : "",
                   name);
        count++;
    }
    if (file && fclose(file) != 0)
        return 0;
    return count;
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

/*
 * Finds, in compiler messages, names from the kit's headers that the
 * student's file declares differently: with other types, or static. Adds
 * new ones to the job; returns how many it added.
 */
static int noteConflictingTypes(Job *job, const char *messages)
{
    static const char *const markers[] = {"conflicting types for '", "static declaration of '"};
    int added = 0;
    for (int kind = 0; kind < 2; kind++) {
        for (const char *at = messages; at && (at = strstr(at, markers[kind]));) {
            at += strlen(markers[kind]);
            size_t length = strcspn(at, "'");
            char name[64];
            if (length == 0 || length >= sizeof name)
                continue;
            memcpy(name, at, length);
            name[length] = '\0';
            if (findStudentFunction(name) < 0 && !isProvidedName(name))
                continue;
            int known = 0;
            for (int i = 0; i < job->renameCount; i++)
                known |= strcmp(job->renames[i], name) == 0;
            if (!known && job->renameCount < MAX_RENAMES) {
                job->renamedForStatic[job->renameCount] = (char)kind;
                strcpy(job->renames[job->renameCount++], name);
                added++;
            }
        }
    }
    return added;
}

static void appendName(char *list, size_t size, const char *name)
{
    size_t used = strlen(list);
    formatText(list + used, size - used, "%s%s", used ? ", " : "", name);
}

static void recordRenames(const Job *job, FileBuild *result)
{
    result->renamed = result->madeStatic = 0;
    result->renamedNames[0] = result->staticNames[0] = '\0';
    for (int i = 0; i < job->renameCount; i++) {
        int function = findStudentFunction(job->renames[i]);
        int isStatic = job->renamedForStatic[i];
        if (function >= 0)
            *(isStatic ? &result->madeStatic : &result->renamed) |= 1ul << function;
        if (isStatic)
            appendName(result->staticNames, sizeof result->staticNames, job->renames[i]);
        else
            appendName(result->renamedNames, sizeof result->renamedNames, job->renames[i]);
    }
}

/* Lists the kit's provided functions the file defines itself: files written against the 2015 kit carry them
   (and its globals, which a file may define as well, as every 2015 file did). */
static void noteProvidedCopies(FileBuild *result)
{
    result->providedNames[0] = '\0';
    for (size_t i = 0; i < result->symbols.count; i++) {
        const ObjectSymbol *symbol = &result->symbols.symbols[i];
        if (symbol->defined && symbol->binding != SYMBOL_LOCAL && symbol->kind == SYMBOL_FUNCTION &&
            isProvidedName(symbol->name) && findSymbol(&result->symbols, symbol->name) == symbol)
            appendName(result->providedNames, sizeof result->providedNames, symbol->name);
    }
}

static void finishCompile(Builder *builder, Job *job, int timedOut)
{
    FileBuild *result = &builder->build->files[job->file];
    char base[32], path[PATH_LIMIT], name[64];
    baseName(job->file, base, sizeof base);
    formatText(name, sizeof name, "%s.compile.log", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    free(result->diagnostics);
    result->diagnostics = readLog(path);

    formatText(name, sizeof name, "%s.d", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    char offender[PATH_LIMIT];
    if (findForbiddenInclude(builder, path, offender, sizeof offender)) {
        free(result->diagnostics);
        result->diagnostics = NULL; /* they could quote the file */
        result->outcome = FILE_REFUSED;
        formatText(result->reason, sizeof result->reason,
                 "%s includes %.200s, which is outside the kit and the C library", STUDENT_FILE_NAMES[job->file],
                 offender);
        job->step = STEP_DONE;
        return;
    }
    const char *messages = result->diagnostics ? result->diagnostics : "";
    result->warnings = countOccurrences(messages, ": warning:");
    result->errors = countOccurrences(messages, ": error:") + countOccurrences(messages, ": fatal error:");
    int compiled = !timedOut && WIFEXITED(job->child.status) && WEXITSTATUS(job->child.status) == 0;
    if (!compiled && !timedOut && job->attempts < MAX_ATTEMPTS && noteConflictingTypes(job, messages) > 0) {
        if (startCompile(builder, job) == 0)
            return;
    }
    recordRenames(job, result);
    if (!compiled) {
        result->outcome = FILE_FAILED;
        if (timedOut)
            formatText(result->reason, sizeof result->reason, "%s: the compiler did not finish within %.0f s",
                     STUDENT_FILE_NAMES[job->file], builder->options->compileSeconds);
        else
            formatText(result->reason, sizeof result->reason, "%s did not compile (%d error%s)",
                     STUDENT_FILE_NAMES[job->file], result->errors, result->errors == 1 ? "" : "s");
        job->step = STEP_DONE;
        return;
    }
    formatText(name, sizeof name, "%s.o", base);
    joinPath(path, sizeof path, builder->build->workDir, name);
    char error[256];
    if (readObjectSymbols(path, &result->symbols, error, sizeof error) != 0) {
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
    int linked = !timedOut && WIFEXITED(job->child.status) && WEXITSTATUS(job->child.status) == 0;
    if (!linked) {
        formatText(name, sizeof name, "%s.link.log", base);
        char log[PATH_LIMIT];
        joinPath(log, sizeof log, builder->build->workDir, name);
        char *messages = readLog(log);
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
            if (start(builder, job) != 0) {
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

/* Decides, for every function, whether a probe can call the student's version, and if not why. */
static void findFunctions(Build *build)
{
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        const StudentFunction *function = &STUDENT_FUNCTIONS[f];
        const FileBuild *home = &build->files[function->file];
        const char *fileName = STUDENT_FILE_NAMES[function->file];
        char *problem = build->functionProblem[f];
        problem[0] = '\0';
        if (home->outcome == FILE_NOT_SUBMITTED)
            continue;
        if (home->outcome == FILE_FAILED || home->outcome == FILE_REFUSED) {
            formatText(problem, BUILD_REASON_LIMIT, "%s", home->reason);
            continue;
        }
        if (home->madeStatic & (1ul << f)) {
            formatText(problem, BUILD_REASON_LIMIT,
                       "%s is declared static, so nothing outside its file can call it: remove 'static'",
                       function->name);
            continue;
        }
        if (home->renamed & (1ul << f)) {
            formatText(problem, BUILD_REASON_LIMIT,
                     "%s has a different signature from the kit's, which is %s; the grader cannot call it",
                     function->name, function->signature);
            continue;
        }
        int found = 0, isStatic = 0;
        for (int file = 0; file < STUDENT_FILE_COUNT && !found; file++) {
            const FileBuild *candidate = &build->files[file];
            if (candidate->outcome != FILE_COMPILED)
                continue;
            const ObjectSymbol *symbol = findSymbol(&candidate->symbols, function->name);
            if (symbol && symbol->defined && symbol->binding != SYMBOL_LOCAL)
                found = 1;
            else if (symbol && symbol->defined)
                isStatic = 1;
        }
        if (found)
            continue;
        if (isStatic)
            formatText(problem, BUILD_REASON_LIMIT,
                     "%s is declared static, so nothing outside its file can call it: remove 'static'",
                     function->name);
        else
            formatText(problem, BUILD_REASON_LIMIT, "%s is not defined in %s", function->name, fileName);
    }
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
    listReadablePaths(&builder);
    char compilerDir[PATH_LIMIT];
    formatPath(compilerDir, sizeof compilerDir, "%s", builder.compiler);
    *strrchr(compilerDir, '/') = '\0';
    formatText(builder.environment[0], sizeof builder.environment[0], "PATH=%s:/usr/bin:/bin", compilerDir);
    formatText(builder.environment[1], sizeof builder.environment[1], "LC_ALL=C");
    formatText(builder.environment[2], sizeof builder.environment[2], "TMPDIR=%s", build->workDir);
    formatText(builder.environment[3], sizeof builder.environment[3], "HOME=%s", build->workDir);
    for (int i = 0; i < 4; i++)
        builder.envp[i] = builder.environment[i];
    builder.envp[4] = NULL;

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

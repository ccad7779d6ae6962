/*
 * compiler.c - the compiler a build runs, what it may read, and its messages.
 *
 * The compiler is found once on PATH and runs in the sandbox with a small
 * environment, able to read its own programs, the system headers and the
 * kit's headers, and to write only the work folder. Its messages go to a
 * log file in the work folder (so a chatty compiler never blocks on a full
 * pipe), read back at most DIAGNOSTICS_LIMIT bytes.
 */
#define _GNU_SOURCE
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "compile/builder.h"
#include "core/limits.h"
#include "core/memory.h"
#include "core/text_buffer.h"

#define DIAGNOSTICS_LIMIT DIAGNOSTICS_BYTES

/* Takes a program name; finds it on PATH (or takes it as a path) and writes its full path. */
int findProgram(const char *name, char *path, size_t size)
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
void baseName(StudentFileId file, char *out, size_t size)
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
int readableByCompiler(const Builder *builder, const char *path)
{
    for (int i = 0; i < builder->resolvedCount; i++)
        if (underDirectory(path, builder->resolved[i]))
            return 1;
    return 0;
}

/* Takes a builder whose work folder exists; lists what the compiler may read and writes its environment. */
void prepareCompiler(Builder *builder)
{
    listReadablePaths(builder);
    const char *shown[2] = {builder->options->kitDir, builder->build->workDir};
    for (int i = 0; i < 2; i++) {
        char resolved[PATH_LIMIT];
        formatPath(builder->hidden[2 * i], sizeof builder->hidden[0], "%s/", shown[i]);
        if (realpath(shown[i], resolved))
            formatPath(builder->hidden[2 * i + 1], sizeof builder->hidden[0], "%s/", resolved);
    }
    char compilerDir[PATH_LIMIT];
    formatPath(compilerDir, sizeof compilerDir, "%s", builder->compiler);
    *strrchr(compilerDir, '/') = '\0';
    formatText(builder->environment[0], sizeof builder->environment[0], "PATH=%s:/usr/bin:/bin", compilerDir);
    formatText(builder->environment[1], sizeof builder->environment[1], "LC_ALL=C");
    formatText(builder->environment[2], sizeof builder->environment[2], "TMPDIR=%s", builder->build->workDir);
    formatText(builder->environment[3], sizeof builder->environment[3], "HOME=%s", builder->build->workDir);
    for (int i = 0; i < 4; i++)
        builder->envp[i] = builder->environment[i];
    builder->envp[4] = NULL;
}

/* Takes a job about to run; returns the seconds it may run (what is left of its file's budget and of the
   build's), and notes in job->outOfTime which of them ends first. */
static double secondsLeft(const Builder *builder, Job *job)
{
    double fileLeft = builder->options->fileSeconds - builder->build->files[job->file].seconds;
    double buildLeft = builder->deadline - monotonicSeconds();
    job->outOfTime = fileLeft <= buildLeft ? TIME_FILE : TIME_BUILD;
    return fileLeft <= buildLeft ? fileLeft : buildLeft;
}

int startCompiler(Builder *builder, Job *job, char **argv, const char *logName)
{
    double seconds = secondsLeft(builder, job);
    if (seconds <= 0)
        return OUT_OF_TIME;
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
    spec.limits.cpuSeconds = seconds;
    spec.limits.memoryBytes = COMPILER_MEMORY_BYTES;
    spec.limits.fileBytes = COMPILER_FILE_BYTES;
    spec.limits.openFiles = COMPILER_OPEN_FILES;
    spec.confinement = CONFINE_FILES;
    spec.readablePaths = builder->readable;
    spec.writablePath = builder->build->workDir;
    int started = spawnChild(&spec, &job->child, error, sizeof error);
    close(output);
    if (started != 0)
        return -1;
    job->running = 1;
    job->started = monotonicSeconds();
    job->deadline = job->started + seconds;
    return 0;
}

/* Reads at most DIAGNOSTICS_LIMIT bytes of a log; returns NULL if it is empty. */
char *readLog(const char *path)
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

int countOccurrences(const char *text, const char *needle)
{
    int count = 0;
    for (const char *at = text; at && (at = strstr(at, needle)); at += strlen(needle))
        count++;
    return count;
}

/*
 * Takes compiler messages (or a line quoting them); returns a copy to free in
 * which paths are relative to the submission or the kit, never where the
 * grader is installed (".../build/../skeleton/linalg.h" is "linalg.h"), and a
 * file the sandbox kept the compiler from reading reads as missing, as a file
 * that is not there does.
 */
char *hideGraderPaths(const Builder *builder, const char *text)
{
    static const char unreadable[] = ": Permission denied", missing[] = ": No such file or directory";
    Text shown = {0};
    textAppend(&shown, "");
    for (const char *at = text; *at;) {
        size_t skip = 0;
        for (int i = 0; i < 4 && !skip; i++)
            if (builder->hidden[i][0] && strncmp(at, builder->hidden[i], strlen(builder->hidden[i])) == 0)
                skip = strlen(builder->hidden[i]);
        if (skip) {
            at += skip;
        } else if (strncmp(at, unreadable, sizeof unreadable - 1) == 0) {
            textAppend(&shown, missing);
            at += sizeof unreadable - 1;
        } else {
            textAppendBytes(&shown, at++, 1);
        }
    }
    return shown.data;
}

void appendName(char *list, size_t size, const char *name)
{
    size_t used = strlen(list);
    formatText(list + used, size - used, "%s%s", used ? ", " : "", name);
}

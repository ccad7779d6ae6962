/*
 * compare.c - the student kit's comparison (make compare): the student's
 * build plays the key scripts whose reference runs ship with the kit, and
 * each run is compared with the stored one as the grader's --compare does.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "compile/compile.h"
#include "compare/diff.h"
#include "core/options.h"
#include "core/paths.h"
#include "compare/stored.h"
#include "compile/stubs.h"
#include "core/text_buffer.h"

static RenderRun studentRun, referenceRun;

static const Program COMPARE_PROGRAM = {
    .name = "compare",
    .afterError = " (usage: make compare)\n",
    .about = "usage: make compare\n"
             "\n"
             "Plays the kit's key scripts with your files and with the reference (stored in the kit),\n"
             "and writes for each into compare/NAME/: both frames of both views, diff pictures\n"
             "(magenta: pixels that differ; the band over the scene: red columns' rays differ) and\n"
             "rays.csv, then says which stage's function most likely makes the difference.\n"
             "The 3D scene is compared once renderer.c is no longer the skeleton's (Part 2 started).\n",
};

int main(int argc, char **argv)
{
    const Option table[] = {
        {OPTION_HEADING, .help = "Options:"},
        {OPTION_HELP, "--help", .alias = "-h", .help = "this help"},
    };
    const CommandLine line = {&COMPARE_PROGRAM, table, sizeof table / sizeof table[0], NULL, NULL};
    int read = readCommandLine(&line, argc, argv);
    if (read != OPTIONS_READ)
        return read == OPTIONS_HELP_SHOWN ? 0 : 2;
    char kit[PATH_LIMIT], probe[PATH_LIMIT], error[1024];
    if (programDirectory(argv[0], kit, sizeof kit) != 0) {
        fprintf(stderr, "compare: cannot find the kit's folder\n");
        return 1;
    }
    /* The program is selfcheck/bin/compare; the kit is two folders up. */
    char *slash = strrchr(kit, '/');
    if (slash)
        *slash = '\0';
    slash = strrchr(kit, '/');
    if (slash)
        *slash = '\0';
    formatPath(probe, sizeof probe, "%s/selfcheck/render-probe", kit);
    BuildOptions options;
    defaultBuildOptions(&options);
    options.kitDir = kit;
    options.withRenderer = 1;
    Build build;
    if (buildSubmission(kit, &options, &build, error, sizeof error) != 0) {
        fprintf(stderr, "compare: %s\n", error);
        return 1;
    }
    const char *libraries[STUDENT_FILE_COUNT];
    int count = 0, broken = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        if (build.files[f].outcome != FILE_COMPILED) {
            fprintf(stderr, "compare: %s (make check shows the compiler's messages)\n", build.files[f].reason);
            broken = 1;
        }
        libraries[count++] = build.files[f].libraryPath;
    }
    /* The kit keeps the skeleton's renderer.c, to tell whether Part 2 has been started. */
    char renderer[PATH_LIMIT], skeletonRenderer[PATH_LIMIT];
    formatPath(renderer, sizeof renderer, "%s/renderer.c", kit);
    formatPath(skeletonRenderer, sizeof skeletonRenderer, "%s/selfcheck/skeleton/renderer.c", kit);
    int withScene = fileDiffersFromSkeleton(renderer, skeletonRenderer);
    int status = broken ? 1 : 0;
    for (int s = 0; s < STORED_SCRIPT_COUNT && status == 0; s++) {
        char stored[PATH_LIMIT], out[PATH_LIMIT];
        char *keys = NULL;
        formatPath(stored, sizeof stored, "%s/selfcheck/compare/%s", kit, STORED_SCRIPTS[s].name);
        formatPath(out, sizeof out, "%s/compare/%s", kit, STORED_SCRIPTS[s].name);
        Text summary = {0};
        Comparison comparison;
        if (readStoredRun(stored, &referenceRun, &keys, error, sizeof error) != 0 ||
            runRenderProbe(probe, libraries, count, keys, NULL, NULL, build.workDir, &studentRun, error,
                           sizeof error) != 0 ||
            writeComparison(&studentRun, &referenceRun, out, withScene, &comparison, &summary, error, sizeof error) != 0) {
            fprintf(stderr, "compare: %s\n", error);
            status = 1;
        } else {
            printf("%s (%s): compare/%s/\n%s\n", STORED_SCRIPTS[s].name, STORED_SCRIPTS[s].what,
                   STORED_SCRIPTS[s].name, summary.data);
        }
        textFree(&summary);
        free(keys);
    }
    freeBuild(&build);
    return status;
}

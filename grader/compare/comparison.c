/*
 * comparison.c - build/grade --compare: the student's files and the reference,
 * built into the same engine, play the same key script in the sandbox; the
 * two runs are compared in pictures and numbers (diff.h).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "compare/comparison.h"
#include "compare/diff.h"
#include "core/files.h"
#include "compare/stored.h"
#include "compile/stubs.h"
#include "core/text_buffer.h"
#include "core/paths.h"

static RenderRun studentRun, referenceRun; /* 2.5 MB each: not for the stack */

/* The part a student file belongs to: renderer.c is Part 2, the others Part 1. */
static int partOfFile(int file)
{
    return file == FILE_RENDERER ? PART_2 : PART_1;
}

/*
 * The libraries to play with: for the files of the parts compared, the
 * student's, with the skeleton's wherever theirs cannot be used; for the
 * others the reference's, so that only the parts compared can differ. A
 * renderer.c still holding the skeleton's stubs draws nothing worth
 * comparing, so with --part all the reference's draws in its place.
 */
static int studentLibraries(const Build *build, const CompareOptions *options, const char *skeletonDir,
                            const char *referenceDir, const char *kitDir, char paths[][PATH_LIMIT], const char **list,
                            Text *notes)
{
    int count = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        const FileBuild *file = &build->files[f];
        char base[32], submitted[PATH_LIMIT], skeleton[PATH_LIMIT];
        formatText(base, sizeof base, "%.*s", (int)strlen(STUDENT_FILE_NAMES[f]) - 2, STUDENT_FILE_NAMES[f]);
        joinPath(submitted, sizeof submitted, options->dir, STUDENT_FILE_NAMES[f]);
        joinPath(skeleton, sizeof skeleton, kitDir, STUDENT_FILE_NAMES[f]);
        int compared = (partOfFile(f) & options->parts) != 0;
        int stubs = f == FILE_RENDERER && file->outcome == FILE_COMPILED && options->parts == PARTS_ALL &&
                    !fileDiffersFromSkeleton(submitted, skeleton);
        if (!compared || (f == FILE_RENDERER && file->outcome == FILE_NOT_SUBMITTED) || stubs) {
            formatText(paths[count], sizeof paths[count], "%s/%s.so", referenceDir, base);
            if (!compared && f == FILE_RENDERER)
                textAppend(notes, "  renderer.c: the reference's draws your rays (--part 1 compares Part 1; "
                                  "--part all draws them with your renderer.c)\n");
            else if (!compared && f == 0)
                textAppend(notes, "  linalg.c, player.c and raycaster.c: the reference's cast the rays (--part 2 "
                                  "compares the renderer alone)\n");
            else if (compared)
                textPrintf(notes, "  renderer.c %s: the reference's renderer draws your rays\n",
                           stubs ? "still holds the skeleton's stubs (Part 2 not started)" : "was not submitted");
        } else if (file->outcome == FILE_COMPILED || file->outcome == FILE_NOT_SUBMITTED) {
            formatText(paths[count], sizeof paths[count], "%s", file->libraryPath);
            if (file->outcome == FILE_NOT_SUBMITTED)
                textPrintf(notes, "  %s was not submitted: the unedited skeleton's stands in\n", STUDENT_FILE_NAMES[f]);
        } else {
            formatText(paths[count], sizeof paths[count], "%s/%s.so", skeletonDir, base);
            textPrintf(notes, "  %s: %s; the unedited skeleton's stands in\n", STUDENT_FILE_NAMES[f], file->reason);
        }
        list[count] = paths[count];
        count++;
    }
    return count;
}

int runComparison(const CompareOptions *options, const BuildOptions *buildOptions, char *error, size_t errorSize)
{
    char *mapText = NULL;
    if (options->mapPath && !(mapText = readWholeFile(options->mapPath, 1 << 20, NULL))) {
        fprintf(stderr, "grade: --map %s: cannot read it: %s\n", options->mapPath, strerror(errno));
        return 2;
    }
    char probe[PATH_LIMIT], referenceDir[PATH_LIMIT], skeletonDir[PATH_LIMIT];
    formatPath(probe, sizeof probe, "%s/grader/render-probe", options->programDir);
    formatPath(referenceDir, sizeof referenceDir, "%s/grader/reference-libs", options->programDir);
    formatPath(skeletonDir, sizeof skeletonDir, "%s/grader/skeleton", options->programDir);

    BuildOptions withRenderer = *buildOptions;
    withRenderer.withRenderer = 1;
    Build build;
    if (buildSubmission(options->dir, &withRenderer, &build, error, errorSize) != 0) {
        free(mapText);
        return -1;
    }
    char studentPaths[STUDENT_FILE_COUNT][PATH_LIMIT], referencePaths[STUDENT_FILE_COUNT][PATH_LIMIT];
    const char *studentList[STUDENT_FILE_COUNT], *referenceList[STUDENT_FILE_COUNT];
    Text notes = {0}, summary = {0};
    int studentCount = studentLibraries(&build, options, skeletonDir, referenceDir, buildOptions->kitDir, studentPaths,
                                        studentList, &notes);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        formatPath(referencePaths[f], sizeof referencePaths[f], "%s/%.*s.so", referenceDir,
                   (int)strlen(STUDENT_FILE_NAMES[f]) - 2, STUDENT_FILE_NAMES[f]);
        referenceList[f] = referencePaths[f];
    }
    int status = runRenderProbe(probe, referenceList, STUDENT_FILE_COUNT, options->keys, mapText, options->mapPath,
                                build.workDir, &referenceRun, error, errorSize);
    if (status == 0 && !referenceRun.finished) {
        /* The reference only fails on the request itself: a bad key script or map. */
        fprintf(stderr, "grade: %s\n", referenceRun.failure);
        status = 2;
    }
    if (status == 0)
        status = runRenderProbe(probe, studentList, studentCount, options->keys, mapText, options->mapPath,
                                build.workDir, &studentRun, error, errorSize);
    if (status == 0) {
        textPrintf(&summary, "Comparison of %s with the reference (key script \"%s\", %d frames, %s)\n", options->dir,
                   options->keys ? options->keys : "", referenceRun.framesTotal,
                   options->mapPath ? options->mapPath : "the default map");
        if (notes.data)
            textAppend(&summary, notes.data);
        Comparison comparison;
        status = writeComparison(&studentRun, &referenceRun, options->outDir, 1, &comparison, &summary, error,
                                 errorSize);
    }
    if (status == 0) {
        textPrintf(&summary, "Written to %s: student-scene.png reference-scene.png diff-scene.png (the band on top: "
                             "red columns' rays differ), student-map.png reference-map.png diff-map.png, rays.csv\n",
                   options->outDir);
        char path[PATH_LIMIT];
        formatPath(path, sizeof path, "%s/summary.txt", options->outDir);
        if (writeFileAtomically(path, summary.data, summary.length) != 0) {
            formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
            status = -1;
        } else {
            fputs(summary.data, stdout);
        }
    }
    textFree(&notes);
    textFree(&summary);
    freeBuild(&build);
    free(mapText);
    return status;
}

int writeCompareFixtures(const char *folder, const char *programDir, const BuildOptions *build, char *error,
                         size_t errorSize)
{
    char probe[PATH_LIMIT], libraries[STUDENT_FILE_COUNT][PATH_LIMIT], work[] = "/tmp/raycaster-fixtures-XXXXXX";
    const char *list[STUDENT_FILE_COUNT];
    (void)build;
    formatPath(probe, sizeof probe, "%s/grader/render-probe", programDir);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        formatPath(libraries[f], sizeof libraries[f], "%s/grader/reference-libs/%.*s.so", programDir,
                   (int)strlen(STUDENT_FILE_NAMES[f]) - 2, STUDENT_FILE_NAMES[f]);
        list[f] = libraries[f];
    }
    if (!mkdtemp(work)) {
        formatText(error, errorSize, "cannot make a work folder: %s", strerror(errno));
        return -1;
    }
    int status = 0;
    for (int s = 0; s < STORED_SCRIPT_COUNT && status == 0; s++) {
        char out[PATH_LIMIT];
        joinPath(out, sizeof out, folder, STORED_SCRIPTS[s].name);
        status = runRenderProbe(probe, list, STUDENT_FILE_COUNT, STORED_SCRIPTS[s].keys, NULL, NULL, work,
                                &referenceRun, error, errorSize);
        if (status == 0 && !referenceRun.finished) {
            formatText(error, errorSize, "the reference did not finish %s: %s", STORED_SCRIPTS[s].name,
                       referenceRun.failure);
            status = -1;
        }
        if (status == 0)
            status = writeStoredRun(out, STORED_SCRIPTS[s].keys, &referenceRun, error, errorSize);
    }
    rmdir(work);
    if (status == 0)
        printf("wrote the reference's runs of %d key scripts into %s\n", STORED_SCRIPT_COUNT, folder);
    return status;
}

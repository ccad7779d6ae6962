/*
 * check.c - the student kit's self-check: ./check (and make check).
 *
 * It builds the student's files exactly as the grader does, in the same
 * sandbox, and runs the public checks that ship with the kit. Unlike the
 * grader, it holds no reference: every stage runs on the student's own
 * earlier stages, so when one of those fails it says "fix that first"
 * rather than listing the failures it causes.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "paths.h"
#include "reports.h"
#include "stubs.h"
#include "vectors.h"

#define USAGE "usage: ./check [--part 1|2|all] [--stage ID] [--format text|json] [--quiet-output] [--help]\n"

static const char HELP[] =
    "check - the public checks of your ray caster, stage by stage.\n\n" USAGE
    "\n"
    "It compiles your linalg.c, player.c, raycaster.c and renderer.c (each on its own, as the\n"
    "grader does), runs them in a sandbox on the public cases, and tells you for\n"
    "each check what was given, what was expected, what your code returned, and a\n"
    "hint where the mistake is a known one. The grader's own cases are different\n"
    "(hidden, from a seed), so a solution that only fits these cases will not pass.\n"
    "\n"
    "  --part P          1 (linalg setup rotation rayinit steps raycast), 2 (renderer.c:\n"
    "                    height untextured textured texcol) or all; by default Part 1, and\n"
    "                    Part 2 as well once your renderer.c is no longer the skeleton's\n"
    "  --stage ID        one stage (of either part)\n"
    "  --format F        text (default) or json\n"
    "  --quiet-output    do not show what your code printed while it was checked\n"
    "\n"
    "It always exits 0 once it has checked, whatever the marks; 2 for a bad argument.\n";

int main(int argc, char **argv)
{
    int stage = -1, json = 0, showOutput = 1, parts = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(HELP, stdout);
            return 0;
        } else if (strcmp(argv[i], "--quiet-output") == 0) {
            showOutput = 0;
        } else if (strcmp(argv[i], "--stage") == 0 && i + 1 < argc) {
            if ((stage = findStage(argv[++i])) < 0) {
                char ids[200];
                stageIdsOfParts(PARTS_ALL, ids, sizeof ids);
                fprintf(stderr, "check: --stage takes one of %s, not %s\n%s", ids, argv[i], USAGE);
                return 2;
            }
        } else if (strcmp(argv[i], "--part") == 0 && i + 1 < argc) {
            if ((parts = parsePart(argv[++i])) < 0) {
                fprintf(stderr, "check: --part takes 1, 2 or all, not %s\n%s", argv[i], USAGE);
                return 2;
            }
        } else if (strcmp(argv[i], "--format") == 0 && i + 1 < argc) {
            const char *format = argv[++i];
            if (strcmp(format, "json") != 0 && strcmp(format, "text") != 0) {
                fprintf(stderr, "check: --format takes text or json, not %s\n%s", format, USAGE);
                return 2;
            }
            json = strcmp(format, "json") == 0;
        } else {
            fprintf(stderr, "check: %s '%s'\n%s", i + 1 >= argc && argv[i][0] == '-' ? "a value is missing after"
                                                                                     : "unknown argument", argv[i], USAGE);
            return 2;
        }
    }
    char kit[1024], vectors[1200], probe[1200];
    if (programDirectory(argv[0], kit, sizeof kit) != 0) {
        fprintf(stderr, "check: cannot find the kit's folder\n");
        return 1;
    }
    formatText(vectors, sizeof vectors, "%s/selfcheck/public-vectors.txt", kit);
    formatText(probe, sizeof probe, "%s/selfcheck/probe", kit);
    if (access(probe, X_OK) != 0) {
        fprintf(stderr, "check: %s is missing: run make check\n", probe);
        return 1;
    }
    /* Part 2 joins in by itself once renderer.c is started; --part or a stage of it asks for it anyway. */
    char renderer[1200], skeletonRenderer[1200];
    formatText(renderer, sizeof renderer, "%s/renderer.c", kit);
    formatText(skeletonRenderer, sizeof skeletonRenderer, "%s/selfcheck/skeleton/renderer.c", kit);
    int started = fileDiffersFromSkeleton(renderer, skeletonRenderer), partAsked = parts || stage >= 0;
    if (stage >= 0 && !parts)
        parts = stagePart(stage);
    if (!parts)
        parts = started ? PARTS_ALL : PART_1;
    if (stage >= 0 && !stageInParts(stage, parts)) {
        fprintf(stderr, "check: --stage %s is not a stage of --part %s\n%s", STAGES[stage].id,
                parts == PART_1 ? "1" : "2", USAGE);
        return 2;
    }
    Arena arena = {0};
    CheckSet all, set;
    initCheckSet(&all, &arena);
    initCheckSet(&set, &arena);
    char error[1024];
    if (readPublicVectors(vectors, &all, error, sizeof error) != 0) {
        fprintf(stderr, "check: %s\n", error);
        return 1;
    }
    keepChecksOfParts(&all, parts, &set);
    MarkScheme scheme;
    defaultMarkScheme(&scheme);
    GradeOptions options;
    memset(&options, 0, sizeof options);
    defaultBuildOptions(&options.build);
    options.build.kitDir = kit;
    options.probePath = probe;
    options.scheme = &scheme;
    options.onlyStage = stage;
    options.parts = parts;
    options.build.withRenderer = (parts & PART_2) != 0;
    GradeResult result;
    if (gradeSubmission(kit, &set, &options, 0, &result, &arena, error, sizeof error) != 0) {
        fprintf(stderr, "check: %s\n", error);
        return 1;
    }
    result.submission = json ? "." : "your files";
    Text out = {0};
    TextReportOptions text = {isatty(STDOUT_FILENO) && !getenv("NO_COLOR"), showOutput, 1,
                              "make compare, then open compare/walk-and-turn/diff-scene.png (red columns: rays "
                              "that differ), diff-map.png and rays.csv (every ray beside the reference's)"};
    if (json)
        writeJsonReport(&result, &out);
    else
        writeTextReport(&result, &text, &out);
    if (!json && !partAsked && !started)
        textAppend(&out, "\nPart 2 (renderer.c) is not checked yet: your renderer.c is still the skeleton's. "
                         "./check --part 2 checks it anyway.\n");
    fwrite(out.data, 1, out.length, stdout);
    textFree(&out);
    freeGradeResult(&result);
    arenaFree(&arena);
    return 0;
}

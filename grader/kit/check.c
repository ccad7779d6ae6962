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
#include "core/paths.h"
#include "reports/reports.h"
#include "compile/stubs.h"
#include "kit/vectors.h"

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

/* One line on stderr for a bad argument, and the exit status of one. */
static int badArgument(const char *message, const char *detail)
{
    fprintf(stderr, "check: %s%s (./check --help lists the options)\n", message, detail);
    return 2;
}

int main(int argc, char **argv)
{
    int stage = -1, json = 0, showOutput = 1, parts = 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            fputs(HELP, stdout);
            return 0;
        }
        if (strcmp(arg, "--quiet-output") == 0) {
            showOutput = 0;
            continue;
        }
        if (strcmp(arg, "--stage") != 0 && strcmp(arg, "--format") != 0 && strcmp(arg, "--part") != 0)
            return badArgument(arg[0] == '-' ? "unknown option " : "unexpected argument ", arg);
        if (i + 1 >= argc)
            return badArgument(arg, " needs a value");
        const char *value = argv[++i];
        if (strcmp(arg, "--stage") == 0 && (stage = findStage(value)) < 0) {
            char ids[200], message[300];
            stageIdsOfParts(PARTS_ALL, ids, sizeof ids);
            formatText(message, sizeof message, "--stage takes one of %s, not ", ids);
            return badArgument(message, value);
        }
        if (strcmp(arg, "--part") == 0 && (parts = parsePart(value)) < 0)
            return badArgument("--part takes 1, 2 or all, not ", value);
        if (strcmp(arg, "--format") == 0) {
            if (strcmp(value, "json") != 0 && strcmp(value, "text") != 0)
                return badArgument("--format takes text or json, not ", value);
            json = strcmp(value, "json") == 0;
        }
    }
    char kit[PATH_LIMIT], vectors[PATH_LIMIT], probe[PATH_LIMIT];
    if (programDirectory(argv[0], kit, sizeof kit) != 0) {
        fprintf(stderr, "check: cannot find the kit's folder\n");
        return 1;
    }
    formatPath(vectors, sizeof vectors, "%s/selfcheck/public-vectors.txt", kit);
    formatPath(probe, sizeof probe, "%s/selfcheck/probe", kit);
    if (access(probe, X_OK) != 0) {
        fprintf(stderr, "check: %s is missing: run make check\n", probe);
        return 1;
    }
    /* Part 2 joins in by itself once renderer.c is started; --part or a stage of it asks for it anyway. */
    char renderer[PATH_LIMIT], skeletonRenderer[PATH_LIMIT];
    formatPath(renderer, sizeof renderer, "%s/renderer.c", kit);
    formatPath(skeletonRenderer, sizeof skeletonRenderer, "%s/selfcheck/skeleton/renderer.c", kit);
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

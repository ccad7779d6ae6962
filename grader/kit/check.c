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
#include "core/options.h"
#include "core/paths.h"
#include "core/stage_options.h"
#include "reports/formats.h"
#include "compile/stubs.h"
#include "kit/vectors.h"

/* The usage line, around the names of ./check's formats (formats.h); describeCheck fills it. */
#define USAGE_BEFORE_FORMATS "usage: ./check [--part 1|2|all] [--stage ID] [--format "
#define USAGE_AFTER_FORMATS "] [--quiet-output] [--help]\n"
#define ABOUT "\n" \
              "It compiles your linalg.c, player.c, raycaster.c and renderer.c (each on its own, as the\n" \
              "grader does), runs them in a sandbox on the public cases, and tells you for\n" \
              "each check what was given, what was expected, what your code returned, and a\n" \
              "hint where the mistake is a known one. The grader's own cases are different\n" \
              "(hidden, from a seed), so a solution that only fits these cases will not pass.\n"
static char usage[256], about[2048];

static const Program CHECK_PROGRAM = {
    .name = "check",
    .afterError = " (./check --help lists the options)\n",
    .about = about,
    .closing = "It always exits 0 once it has checked, whatever the marks; 2 for a bad argument.\n",
};

/* Fills the usage line and --help's text before the options from the formats ./check offers, and --format's
   help into formats. */
static void describeCheck(char *formats, size_t size)
{
    char names[128];
    nameReportFormats(FORMAT_FOR_SELF_CHECK, -1, "|", "|", names, sizeof names);
    formatText(usage, sizeof usage, USAGE_BEFORE_FORMATS "%s" USAGE_AFTER_FORMATS, names);
    formatText(about, sizeof about, "check - the public checks of your ray caster, stage by stage.\n\n%s" ABOUT, usage);
    describeReportFormats(FORMAT_FOR_SELF_CHECK, formats, size);
}

int main(int argc, char **argv)
{
    int stage = -1, quietOutput = 0, parts = 0;
    const ReportFormat *format = defaultReportFormat(FORMAT_FOR_SELF_CHECK);
    char formats[1024];
    describeCheck(formats, sizeof formats);
    /* The stages' names in the help, from the stage table. */
    char firstStages[160], secondStages[160], partHelp[400];
    stageIdsOfParts(PART_1, firstStages, sizeof firstStages);
    stageIdsOfParts(PART_2, secondStages, sizeof secondStages);
    formatText(partHelp, sizeof partHelp, "1 (%s), 2 (renderer.c:\n%s) or all; by default Part 1, and\n"
               "Part 2 as well once your renderer.c is no longer the skeleton's", firstStages, secondStages);
    /* Every option of ./check, once: reading them, --help and their errors all come from here. */
    const Option table[] = {
        {OPTION_HEADING, .help = "Options:"},
        {OPTION_PARSED, "--part", .value = "P", .parse = parsePartOption, .field = &parts,
         .help = partHelp},
        {OPTION_PARSED, "--stage", .value = "ID", .parse = parseStageOption, .field = &stage,
         .help = "one stage (of either part)"},
        {OPTION_PARSED, "--format", .value = "F", .parse = parseSelfCheckFormat, .field = &format, .help = formats},
        {OPTION_FLAG, "--quiet-output", .field = &quietOutput,
         .help = "do not show what your code printed while it was checked"},
        {OPTION_HELP, "--help", .alias = "-h", .help = "this help"},
    };
    const CommandLine line = {&CHECK_PROGRAM, table, sizeof table / sizeof table[0], NULL, NULL};
    int read = readCommandLine(&line, argc, argv);
    if (read != OPTIONS_READ)
        return read == OPTIONS_HELP_SHOWN ? 0 : 2;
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
                parts == PART_1 ? "1" : "2", usage);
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
    result.submission = format->forPeople ? "your files" : ".";
    Text out = {0};
    TextReportOptions text = {isatty(STDOUT_FILENO) && !getenv("NO_COLOR"), !quietOutput, 1,
                              "make compare, then open compare/walk-and-turn/diff-scene.png (red columns: rays "
                              "that differ), diff-map.png and rays.csv (every ray beside the reference's)", 0};
    const ReportSettings settings = {&text, 0};
    format->write(&result, &settings, &out);
    if (format->forPeople && !partAsked && !started)
        textAppend(&out, "\nPart 2 (renderer.c) is not checked yet: your renderer.c is still the skeleton's. "
                         "./check --part 2 checks it anyway.\n");
    fwrite(out.data, 1, out.length, stdout);
    textFree(&out);
    freeGradeResult(&result);
    arenaFree(&arena);
    return 0;
}

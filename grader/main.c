/*
 * main.c - build/grade, the instructor's grader.
 *
 *   grade [--part 1|2|all] [--format F] [--stage ID] [--seed N] [--scheme FILE] [--show-output] DIR
 *   grade --batch DIR --out OUT [-j N] [--force] [--seed N] [--scheme FILE]
 *   grade --compare DIR --out OUT [--keys KEYS] [--map FILE]
 *   grade --list-checks | --write-public-vectors FILE | --help
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "batch.h"
#include "files.h"
#include "compare.h"
#include "generate.h"
#include "paths.h"
#include "reports.h"
#include "publish.h"

#define DEFAULT_SEED 373u
#define PUBLIC_SEED 2015u

#define USAGE "usage: grade [--part 1|2|all] [--format text|json|gradescope|prairielearn] [--stage ID]\n" \
              "             [--seed N] [--scheme FILE] [--show-output] DIR\n" \
              "       grade --batch DIR --out OUT [--part 1|2|all] [-j N] [--force] [--seed N] [--scheme FILE]\n" \
              "       grade --compare DIR --out OUT [--part 1|2|all] [--keys KEYS] [--map FILE]\n" \
              "       grade --list-checks [--part 1|2|all] | --help\n"

static const char HELP[] =
    "grade - marks ray caster submissions, stage by stage.\n\n" USAGE
    "\n"
    "DIR holds a student's linalg.c, player.c, raycaster.c and renderer.c (any of them;\n"
    "a missing file counts as the unedited skeleton's). Each file is compiled on its own in a\n"
    "sandbox; each stage is checked against the reference's versions of everything\n"
    "else, so a bug costs marks in its own stage only. Hidden cases are made from the\n"
    "seed: the same submission and seed always give the same marks.\n"
    "\n"
    "Options:\n"
    "  --part P         which part to grade: 1 (the default: linalg setup rotation rayinit\n"
    "                   steps raycast), 2 (renderer.c: height untextured textured texcol)\n"
    "                   or all (both, Part 1's stages first); --batch, --compare, --stage,\n"
    "                   --scheme and --list-checks follow it\n"
    "  --format F       text (default: a report to act on), json (one object, as the\n"
    "                   kit's SPEC says), gradescope or prairielearn (their results.json)\n"
    "  --stage ID       check one stage only (of the part; a Part 2 stage alone implies --part 2)\n"
    "  --seed N         the seed of the hidden cases (default 373); use your own\n"
    "  --scheme FILE    stage marks and check weights (see --list-checks; the default\n"
    "                   is linalg 2, setup 1, rotation 1, rayinit 2, steps 2, raycast 2 for\n"
    "                   Part 1, and height 3, untextured 2, textured 3, texcol 2 for Part 2)\n"
    "  --show-output    show (escaped) what the student's code printed\n"
    "  --report-dir OUT write report.txt, result.json (this JSON), results.json (Gradescope's)\n"
    "                   and marks.txt into OUT instead of printing (what a batch does)\n"
    "  --batch DIR      grade every folder in DIR into --out OUT: marks.csv, summary.txt,\n"
    "                   and per submission report.txt, result.json, results.json;\n"
    "                   a rerun skips what is graded and unchanged (--force regrades)\n"
    "  -j N             submissions graded at once in a batch (default: the cores)\n"
    "  --compare DIR    render the student's build and the reference with the same key\n"
    "                   script, write both frames, a diff and rays.csv into --out OUT;\n"
    "                   --part 1 draws the student's rays with the reference's renderer,\n"
    "                   2 the reference's rays with the student's, all the student's own\n"
    "  --list-checks    every check's id, stage and weight, for mark schemes\n"
    "  --timings        also print where the time went (compile, link, runs) on stderr\n"
    "\n"
    "Exit status: 0 when grading finished (whatever the marks), 2 for a usage error,\n"
    "1 when the grader itself failed.\n";

typedef enum { FORMAT_TEXT, FORMAT_JSON, FORMAT_GRADESCOPE, FORMAT_PRAIRIELEARN } Format;

typedef struct {
    Format format;
    int stage;
    int parts, partGiven;
    unsigned long long seed;
    const char *schemePath;
    int showOutput;
    const char *batchDir, *compareDir, *outDir, *keys, *mapPath, *vectorsPath, *dir, *reportDir, *fixturesPath;
    int jobs, force, listChecks, timings;
} Options;

static int usage(const char *message, const char *detail)
{
    fprintf(stderr, "grade: %s%s\n%sTry 'grade --help' for more.\n", message, detail ? detail : "", USAGE);
    return 2;
}

static int parseWhole(const char *text, unsigned long long *value)
{
    char *end;
    errno = 0;
    if (!text[0] || text[0] == '-')
        return -1;
    *value = strtoull(text, &end, 10);
    return *end || errno ? -1 : 0;
}

static int parseFormat(const char *name, Format *format)
{
    static const char *const names[] = {"text", "json", "gradescope", "prairielearn"};
    for (int i = 0; i < 4; i++)
        if (strcmp(name, names[i]) == 0) {
            *format = (Format)i;
            return 0;
        }
    return -1;
}

/* Returns 0 to go on, 1 after --help, or 2 after a usage error. */
static int parseOptions(int argc, char **argv, Options *options)
{
    memset(options, 0, sizeof *options);
    options->stage = -1;
    options->parts = PART_1;
    options->seed = DEFAULT_SEED;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            fputs(HELP, stdout);
            return 1;
        }
        if (strcmp(arg, "--show-output") == 0) {
            options->showOutput = 1;
            continue;
        }
        if (strcmp(arg, "--force") == 0) {
            options->force = 1;
            continue;
        }
        if (strcmp(arg, "--timings") == 0) {
            options->timings = 1;
            continue;
        }
        if (strcmp(arg, "--list-checks") == 0) {
            options->listChecks = 1;
            continue;
        }
        if (arg[0] != '-') {
            if (options->dir)
                return usage("one submission folder at a time; extra argument ", arg);
            options->dir = arg;
            continue;
        }
        static const char *const valued[] = {"--format", "--stage", "--part", "--seed", "--scheme", "--batch", "--out", "-j",
                                             "--compare", "--keys", "--map", "--write-public-vectors",
                                             "--report-dir", "--write-compare-fixtures"};
        int known = 0;
        for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++)
            known |= strcmp(arg, valued[k]) == 0;
        if (!known)
            return usage("unknown option ", arg);
        if (i + 1 >= argc)
            return usage(arg, " needs a value");
        const char *value = argv[++i];
        unsigned long long number;
        if (strcmp(arg, "--format") == 0) {
            if (parseFormat(value, &options->format) != 0)
                return usage("--format takes text, json, gradescope or prairielearn, not ", value);
        } else if (strcmp(arg, "--stage") == 0) {
            if ((options->stage = findStage(value)) < 0) {
                char ids[200];
                stageIdsOfParts(PARTS_ALL, ids, sizeof ids);
                fprintf(stderr, "grade: --stage takes one of %s, not %s\n%sTry 'grade --help' for more.\n", ids, value,
                        USAGE);
                return 2;
            }
        } else if (strcmp(arg, "--part") == 0) {
            if ((options->parts = parsePart(value)) < 0)
                return usage("--part takes 1, 2 or all, not ", value);
            options->partGiven = 1;
        } else if (strcmp(arg, "--seed") == 0) {
            if (parseWhole(value, &options->seed) != 0)
                return usage("--seed takes a whole number, not ", value);
        } else if (strcmp(arg, "-j") == 0) {
            if (parseWhole(value, &number) != 0 || number < 1 || number > 64)
                return usage("-j takes a number of jobs from 1 to 64, not ", value);
            options->jobs = (int)number;
        } else if (strcmp(arg, "--scheme") == 0) {
            options->schemePath = value;
        } else if (strcmp(arg, "--batch") == 0) {
            options->batchDir = value;
        } else if (strcmp(arg, "--out") == 0) {
            options->outDir = value;
        } else if (strcmp(arg, "--compare") == 0) {
            options->compareDir = value;
        } else if (strcmp(arg, "--keys") == 0) {
            options->keys = value;
        } else if (strcmp(arg, "--map") == 0) {
            options->mapPath = value;
        } else if (strcmp(arg, "--report-dir") == 0) {
            options->reportDir = value;
        } else if (strcmp(arg, "--write-compare-fixtures") == 0) {
            options->fixturesPath = value;
        } else {
            options->vectorsPath = value;
        }
    }
    int modes = !!options->batchDir + !!options->compareDir + !!options->dir + options->listChecks +
                !!options->vectorsPath + !!options->fixturesPath;
    if (modes == 0)
        return usage("which submission? give a folder (DIR), --batch DIR or --compare DIR", NULL);
    if (modes > 1)
        return usage("give one of DIR, --batch, --compare, --list-checks", NULL);
    if ((options->batchDir || options->compareDir) && !options->outDir)
        return usage(options->batchDir ? "--batch" : "--compare", " needs --out OUT");
    if (options->reportDir && !options->dir)
        return usage("--report-dir goes with a single submission DIR", NULL);
    if (options->outDir && !options->batchDir && !options->compareDir)
        return usage("--out goes with --batch or --compare", NULL);
    if ((options->keys || options->mapPath) && !options->compareDir)
        return usage("--keys and --map go with --compare", NULL);
    if (options->stage >= 0 && !options->partGiven)
        options->parts = stagePart(options->stage);
    if (options->stage >= 0 && !stageInParts(options->stage, options->parts))
        return usage("--stage names a stage of the other part: ", STAGES[options->stage].id);
    const char *dir = options->dir ? options->dir : options->batchDir ? options->batchDir : options->compareDir;
    if (dir && !isDirectory(dir)) {
        fprintf(stderr, "grade: %s: not a folder (%s)\n", dir, access(dir, F_OK) == 0 ? "a file" : "no such folder");
        return 2;
    }
    return 0;
}

static void listChecks(const CheckSet *set)
{
    printf("%-40s %-9s %-7s %s\n", "id", "stage", "weight", "what it checks");
    for (int i = 0; i < set->count; i++) {
        const Check *check = &set->checks[i];
        printf("%-40s %-9s %-7g %s\n", check->id, STAGES[STUDENT_FUNCTIONS[check->function].stage].id, check->weight,
               check->name);
    }
}

static int writeResult(const GradeResult *result, const Options *options)
{
    Text out = {0};
    TextReportOptions text = {isatty(STDOUT_FILENO) && !getenv("NO_COLOR"), options->showOutput, 0, NULL};
    char hint[2400];
    formatText(hint, sizeof hint, "build/grade --compare %s%s --out compare-out, then open compare-out/diff-scene.png, "
                                  "compare-out/diff-map.png and compare-out/rays.csv",
               options->dir, options->parts == PART_2 ? " --part 2" : options->parts == PARTS_ALL ? " --part all" : "");
    text.compareHint = hint;
    switch (options->format) {
    case FORMAT_TEXT: writeTextReport(result, &text, &out); break;
    case FORMAT_JSON: writeJsonReport(result, &out); break;
    case FORMAT_GRADESCOPE: writeGradescopeReport(result, &out); break;
    case FORMAT_PRAIRIELEARN: writePrairieLearnReport(result, &out); break;
    }
    int failed = fwrite(out.data, 1, out.length, stdout) != out.length || fflush(stdout) != 0;
    textFree(&out);
    return failed ? 1 : 0;
}

int main(int argc, char **argv)
{
    Options options;
    int parsed = parseOptions(argc, argv, &options);
    if (parsed)
        return parsed == 1 ? 0 : 2;

    char here[1024], root[1200], kit[1300], probes[1300], skeletons[1300];
    if (programDirectory(argv[0], here, sizeof here) != 0) {
        fprintf(stderr, "grade: cannot find where the grader is installed\n");
        return 1;
    }
    formatText(root, sizeof root, "%s/..", here);
    formatText(kit, sizeof kit, "%s/skeleton", root);
    formatText(probes, sizeof probes, "%s/grader/probes", here);
    formatText(skeletons, sizeof skeletons, "%s/grader/skeleton", here);
    if (!isDirectory(kit) || !isDirectory(probes)) {
        fprintf(stderr, "grade: the kit or the probes are missing beside %s: run make first\n", here);
        return 1;
    }

    /* The checks of the part asked for, and with a scheme (which may name the checks of either part) all. */
    Arena arena = {0};
    CheckSet all, set;
    initCheckSet(&all, &arena);
    initCheckSet(&set, &arena);
    if (options.vectorsPath)
        options.parts = PARTS_ALL;
    generateChecks(&all, options.vectorsPath ? PUBLIC_SEED : options.seed, options.vectorsPath != NULL,
                   options.schemePath ? PARTS_ALL : options.parts);
    keepChecksOfParts(&all, options.parts, &set);
    if (options.listChecks) {
        listChecks(&set);
        arenaFree(&arena);
        return 0;
    }
    MarkScheme scheme;
    defaultMarkScheme(&scheme);
    char error[1024];
    if (options.schemePath && readMarkScheme(options.schemePath, &all, &scheme, error, sizeof error) != 0) {
        fprintf(stderr, "grade: %s\n", error);
        return 2;
    }

    GradeOptions grade;
    memset(&grade, 0, sizeof grade);
    defaultBuildOptions(&grade.build);
    grade.build.kitDir = kit;
    grade.build.skeletonLibDir = skeletons;
    grade.probeDir = probes;
    grade.isolated = 1;
    grade.scheme = &scheme;
    grade.onlyStage = options.stage;
    grade.parts = options.parts;
    grade.build.withRenderer = (options.parts & PART_2) != 0;

    int status = 0;
    if (options.fixturesPath) {
        status = writeCompareFixtures(options.fixturesPath, here, &grade.build, error, sizeof error);
    } else if (options.vectorsPath) {
        status = writePublicVectors(options.vectorsPath, &set, &grade, root, error, sizeof error);
    } else if (options.batchDir) {
        BatchOptions batch = {options.batchDir, options.outDir, options.jobs, options.force, options.seed,
                              options.schemePath};
        status = runBatch(&batch, &set, &grade, error, sizeof error);
    } else if (options.compareDir) {
        CompareOptions compare = {options.compareDir, options.outDir, options.keys, options.mapPath, here,
                                  options.parts};
        status = runComparison(&compare, &grade.build, error, sizeof error);
    } else {
        GradeResult result;
        if (gradeSubmission(options.dir, &set, &grade, options.seed, &result, &arena, error, sizeof error) != 0) {
            status = -1;
        } else {
            if (options.timings)
                fprintf(stderr, "timings: compile %.3f s, link %.3f s, runs %.3f s, total %.3f s\n",
                        result.build.compilePhaseSeconds, result.build.linkPhaseSeconds, result.runSeconds,
                        result.totalSeconds);
            if (options.reportDir) {
                status = writeReportFolder(&result, options.reportDir, error, sizeof error);
            } else {
                status = writeResult(&result, &options) ? -1 : 0;
                if (status)
                    formatText(error, sizeof error, "cannot write the report: %s", strerror(errno));
            }
            freeGradeResult(&result);
        }
    }
    if (status < 0)
        fprintf(stderr, "grade: %s\n", error);
    freeMarkScheme(&scheme);
    arenaFree(&arena);
    return status < 0 ? 1 : status;
}

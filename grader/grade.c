/*
 * grade.c - build/grade, the instructor's grader.
 *
 *   grade [--part 1|2|all] [--format F] [--stage ID] [--seed N | --seed-file FILE] [--scheme FILE] [--show-output] DIR
 *   grade --batch DIR --out OUT [--part 1|2|all] [-j N] [--force] [--shard K/N] [--seed N] [--scheme FILE]
 *   grade --merge OUT1 OUT2 ... --out OUT
 *   grade --compare DIR --out OUT [--keys KEYS] [--map FILE]
 *   grade --similarity DIR... --out OUT [--similarity-threshold X]
 *   grade --list-checks | --write-public-vectors FILE | --help
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "intake/archive.h"
#include "batch/batch.h"
#include "core/files.h"
#include "compare/comparison.h"
#include "checks/generate.h"
#include "intake/locate.h"
#include "core/paths.h"
#include "reports/reports.h"
#include "kit/publish.h"
#include "batch/shard.h"
#include "similarity/similarity.h"

#define DEFAULT_SEED 373u
#define PUBLIC_SEED 2015u

#define USAGE "usage: grade [--part 1|2|all] [--format text|json|gradescope|prairielearn] [--stage ID]\n" \
              "             [--seed N] [--scheme FILE] [--show-output] DIR\n" \
              "       grade --batch DIR --out OUT [--part 1|2|all] [-j N] [--force] [--shard K/N] [--seed N]\n" \
              "                     [--scheme FILE] [--frames] [--similarity [--similarity-threshold X]]\n" \
              "       grade --merge OUT1 OUT2 ... --out OUT\n" \
              "       grade --compare DIR --out OUT [--part 1|2|all] [--keys KEYS] [--map FILE]\n" \
              "       grade --similarity DIR... --out OUT [--similarity-threshold X]\n" \
              "       grade --list-checks [--part 1|2|all] | --help\n"

static const char HELP[] =
    "grade - marks ray caster submissions, stage by stage.\n\n" USAGE
    "\n"
    "DIR holds a student's linalg.c, player.c, raycaster.c and renderer.c (any of them;\n"
    "a missing file counts as the unedited skeleton's), at its top, in a folder inside it, or in\n"
    "an archive in it; DIR may be an archive (.zip, .tar.gz, .tgz, .tar) itself. Each\n"
    "file is compiled on its own in a sandbox; each stage is checked against the\n"
    "reference's versions of everything else, in a time budget of its own, so a bug\n"
    "costs marks in its own stage only. Hidden cases are made from the seed: the same\n"
    "submission and seed always give the same marks.\n"
    "\n"
    "Options:\n"
    "  --part P         which part to grade: 1 (the default: linalg setup rotation rayinit\n"
    "                   steps raycast), 2 (renderer.c: height untextured textured texcol)\n"
    "                   or all (both, Part 1's stages first); --batch, --compare, --stage,\n"
    "                   --scheme and --list-checks follow it\n"
    "  --format F       text (default: a report to act on), json (one object, as the\n"
    "                   kit's SPEC says), gradescope or prairielearn (their results.json,\n"
    "                   which students read: hidden cases' inputs and answers left out)\n"
    "  --stage ID       check one stage only (of the part; a Part 2 stage alone implies --part 2)\n"
    "  --seed N         the seed of the hidden cases (default 373); use your own\n"
    "  --seed-file FILE the seed, from a file of its own (spaces, CRLF, a BOM are fine)\n"
    "  --scheme FILE    stage marks and check weights (see --list-checks; the default\n"
    "                   is linalg 2, setup 1, rotation 1, rayinit 2, steps 2, raycast 2 for\n"
    "                   Part 1, and height 3, untextured 2, textured 3, texcol 2 for Part 2)\n"
    "  --reveal-hidden  let the platforms' formats show the hidden cases to students too\n"
    "  --public-cases   grade on the student kit's public cases instead of hidden ones\n"
    "  --show-output    show (escaped) what the student's code printed\n"
    "  --report-dir OUT write report.txt, result.json (this JSON), results.json (Gradescope's)\n"
    "                   and marks.txt into OUT instead of printing (what a batch does)\n"
    "  --batch DIR      grade every submission in DIR (a folder, or a .zip or .tar.gz of a\n"
    "                   class as Moodle, Gradescope or Canvas export it) into --out OUT:\n"
    "                   marks.csv (with the student ids), summary.txt, and per submission\n"
    "                   report.txt, result.json, results.json; a rerun skips what is\n"
    "                   graded and unchanged (--force regrades); and index.html, a page\n"
    "                   of the class (marks, pass rates, failing checks and their hints,\n"
    "                   a link to each report)\n"
    "  --frames         with --batch: each student's frame beside the reference's on\n"
    "                   index.html (the PNGs of --compare, in OUT/SUBMISSION/frames/)\n"
    "  --similarity     with --batch: also compare the submissions with each other;\n"
    "                   alone, --similarity DIR... --out OUT compares the submissions in\n"
    "                   the DIRs (a DIR with a student file at its top is one submission,\n"
    "                   any other DIR a class whose every folder is one). Writes\n"
    "                   OUT/similarity.csv (every pair scoring " SIMILARITY_FLOOR_TEXT " or more) and\n"
    "                   OUT/similarity.html (the pairs from the threshold up, their\n"
    "                   matching functions side by side). Only what the students wrote\n"
    "                   counts: the skeleton, the reference and the provided code are\n"
    "                   taken out first\n"
    "  --similarity-threshold X\n"
    "                   the score from 0 to 1 from which similarity.html shows a pair\n"
    "                   (default " SIMILARITY_THRESHOLD_TEXT ")\n"
    "  -j N             submissions graded at once in a batch (default: the cores)\n"
    "  --shard K/N      grade only the K-th of N slices of the batch (by name)\n"
    "  --merge OUT...   join the shards' output folders into --out OUT's marks.csv and\n"
    "                   summary.txt, as one batch would have written them\n"
    "  --compare DIR    render the student's build and the reference with the same key\n"
    "                   script, write both frames, a diff and rays.csv into --out OUT;\n"
    "                   --part 1 draws the student's rays with the reference's renderer,\n"
    "                   2 the reference's rays with the student's, all the student's own\n"
    "  --list-checks    every check's id, stage and weight, for mark schemes\n"
    "  --timings        also print where the time went (compile, link, runs, each stage)\n"
    "                   on stderr\n"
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
    const char *seedFile;
    int seedGiven, revealHidden, publicCases;
    int shardIndex, shardCount;
    int merging, mergeCount;
    const char **mergeDirs;
    int jobs, force, listChecks, timings;
    int frames, similarity, thresholdGiven;
    double similarityThreshold;
    const char **dirs;     /* every DIR given: --similarity takes several */
    int dirCount;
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

/*
 * Reads the seed from a file of its own (what the platform packages keep
 * beside their scripts): a whole number, with any spaces, line ends (CRLF
 * too) and a UTF-8 byte-order mark around it, as editors on any system save
 * it. Returns 0, or -1 after saying why.
 */
static int readSeedFile(const char *path, unsigned long long *seed)
{
    char *text = readWholeFile(path, 4096, NULL);
    if (!text) {
        fprintf(stderr, "grade: %s: cannot read the seed: %s\n", path, errno ? strerror(errno) : "too long");
        return -1;
    }
    char *start = text;
    if (strncmp(start, "\xef\xbb\xbf", 3) == 0)
        start += 3;
    start += strspn(start, " \t\r\n");
    size_t length = strlen(start);
    while (length && strchr(" \t\r\n", start[length - 1]))
        start[--length] = '\0';
    int failed = parseWhole(start, seed) != 0;
    if (failed)
        fprintf(stderr, "grade: %s: the seed must be a whole number alone, not '%.40s'\n", path, start);
    free(text);
    return failed ? -1 : 0;
}

/* Returns 0 to go on, 1 after --help, or 2 after a usage error. */
static int parseOptions(int argc, char **argv, Options *options)
{
    static const char *noDirs[1];
    memset(options, 0, sizeof *options);
    options->mergeDirs = argc > 1 ? calloc((size_t)argc, sizeof *options->mergeDirs) : noDirs;
    options->stage = -1;
    options->parts = PART_1;
    options->seed = DEFAULT_SEED;
    options->similarityThreshold = SIMILARITY_THRESHOLD;
    options->dirs = calloc((size_t)argc + 1, sizeof *options->dirs);
    if (!options->dirs) {
        fputs("grade: out of memory\n", stderr);
        return 2;
    }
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
        if (strcmp(arg, "--reveal-hidden") == 0) {
            options->revealHidden = 1;
            continue;
        }
        if (strcmp(arg, "--public-cases") == 0) {
            options->publicCases = 1;
            continue;
        }
        if (strcmp(arg, "--merge") == 0) {
            options->merging = 1;
            continue;
        }
        if (arg[0] != '-' && options->merging) {
            options->mergeDirs[options->mergeCount++] = arg;
            continue;
        }
        if (strcmp(arg, "--frames") == 0 || strcmp(arg, "--similarity") == 0) {
            *(arg[2] == 'f' ? &options->frames : &options->similarity) = 1;
            continue;
        }
        if (arg[0] != '-') {
            if (!options->dir)
                options->dir = arg;
            options->dirs[options->dirCount++] = arg;
            continue;
        }
        static const char *const valued[] = {"--format", "--stage", "--part", "--seed", "--scheme", "--batch", "--out", "-j",
                                             "--compare", "--keys", "--map", "--write-public-vectors",
                                             "--report-dir", "--write-compare-fixtures", "--seed-file", "--shard",
                                             "--similarity-threshold"};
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
            options->seedGiven++;
        } else if (strcmp(arg, "--shard") == 0) {
            if (parseShard(value, &options->shardIndex, &options->shardCount) != 0)
                return usage("--shard takes K/N, slice K of N (1 <= K <= N), not ", value);
        } else if (strcmp(arg, "--seed-file") == 0) {
            options->seedFile = value;
            options->seedGiven++;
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
        } else if (strcmp(arg, "--similarity-threshold") == 0) {
            if (parseSimilarityThreshold(value, &options->similarityThreshold) != 0)
                return usage("--similarity-threshold takes a score from 0 to 1, not ", value);
            options->thresholdGiven = 1;
        } else {
            options->vectorsPath = value;
        }
    }
    /* --similarity without --batch compares the DIRs instead of grading one. */
    int comparing = options->similarity && !options->batchDir;
    if (comparing && !options->dir)
        return usage("--similarity needs the folders to compare (DIR...) or --batch DIR", NULL);
    if (!comparing && options->dirCount > 1)
        return usage("one submission folder at a time; extra argument ", options->dirs[1]);
    int modes = !!options->batchDir + !!options->compareDir + !!options->dir + options->listChecks +
                !!options->vectorsPath + !!options->fixturesPath + options->merging;
    if (modes == 0)
        return usage("which submission? give a folder (DIR), --batch DIR or --compare DIR", NULL);
    if (modes > 1)
        return usage("give one of DIR, --batch, --merge, --compare, --similarity, --list-checks", NULL);
    if ((options->batchDir || options->compareDir || options->merging || comparing) && !options->outDir)
        return usage(options->batchDir  ? "--batch"
                     : options->merging ? "--merge"
                     : comparing        ? "--similarity"
                                        : "--compare",
                     " needs --out OUT");
    if (options->merging && options->mergeCount == 0)
        return usage("--merge needs the shards' output folders: --merge OUT1 OUT2 ... --out OUT", NULL);
    if (options->shardCount && !options->batchDir)
        return usage("--shard goes with --batch", NULL);
    if (options->reportDir && (!options->dir || comparing))
        return usage("--report-dir goes with a single submission DIR", NULL);
    if (options->outDir && !options->batchDir && !options->compareDir && !options->merging && !comparing)
        return usage("--out goes with --batch, --merge, --compare or --similarity", NULL);
    if (options->frames && !options->batchDir)
        return usage("--frames goes with --batch", NULL);
    if (options->thresholdGiven && !options->similarity)
        return usage("--similarity-threshold goes with --similarity", NULL);
    if (comparing)
        return 0; /* each DIR is checked as it is read */
    if ((options->keys || options->mapPath) && !options->compareDir)
        return usage("--keys and --map go with --compare", NULL);
    if (options->seedGiven > 1)
        return usage("give the seed once: --seed N or --seed-file FILE", NULL);
    if (options->publicCases && options->seedGiven)
        return usage("--public-cases grades on the kit's public cases, which have their own seed: drop --seed", NULL);
    if (options->revealHidden && !options->batchDir && !options->reportDir && options->format != FORMAT_GRADESCOPE &&
        options->format != FORMAT_PRAIRIELEARN)
        return usage("--reveal-hidden changes what students see: it goes with --format gradescope or prairielearn, "
                     "--report-dir or --batch (text and json always show everything)", NULL);
    if (options->seedFile && readSeedFile(options->seedFile, &options->seed) != 0)
        return 2;
    /* A submission or a class may come as an archive; shards' outputs are folders. */
    if (options->stage >= 0 && !options->partGiven)
        options->parts = stagePart(options->stage);
    if (options->stage >= 0 && !stageInParts(options->stage, options->parts))
        return usage("--stage names a stage of the other part: ", STAGES[options->stage].id);
    const char *dir = options->dir ? options->dir : options->batchDir ? options->batchDir : options->compareDir;
    struct stat status;
    int archive = dir && stat(dir, &status) == 0 && S_ISREG(status.st_mode) && isArchiveName(dir);
    if (dir && !archive && !isDirectory(dir)) {
        if (access(dir, F_OK) != 0)
            fprintf(stderr, "grade: %s: no such folder (or archive)\n", dir);
        else
            fprintf(stderr, "grade: %s: a file, not a folder or an archive (.zip, .tar.gz, .tgz, .tar)\n", dir);
        return 2;
    }
    for (int i = 0; i < options->mergeCount; i++)
        if (!isDirectory(options->mergeDirs[i])) {
            fprintf(stderr, "grade: %s: not a folder (--merge takes the shards' output folders)\n",
                    options->mergeDirs[i]);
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
    char hint[COMPARE_HINT_LIMIT];
    writeCompareHint(result, hint, sizeof hint);
    text.compareHint = hint;
    switch (options->format) {
    case FORMAT_TEXT: writeTextReport(result, &text, &out); break;
    case FORMAT_JSON: writeJsonReport(result, &out); break;
    case FORMAT_GRADESCOPE: writeGradescopeReport(result, options->revealHidden, &out); break;
    case FORMAT_PRAIRIELEARN: writePrairieLearnReport(result, options->revealHidden, &out); break;
    }
    int failed = fwrite(out.data, 1, out.length, stdout) != out.length || fflush(stdout) != 0;
    textFree(&out);
    return failed ? 1 : 0;
}

/*
 * Finds the student's files in what was handed in (locate.h), unpacking an
 * archive into a scratch folder of its own (which the caller removes).
 * Returns 0, or -1 with a message when what was handed in has too long a
 * path or no scratch folder can be made.
 */
static int locateInScratch(const char *handedIn, char *scratch, size_t scratchSize, LocatedSubmission *located,
                           char *error, size_t errorSize)
{
    if (checkPathRoom(handedIn, 0, error, errorSize) != 0) {
        scratch[0] = '\0';
        return -1;
    }
    const char *tmp = getenv("TMPDIR");
    if (formatPath(scratch, scratchSize, "%s/raycaster-submission-XXXXXX", tmp && *tmp ? tmp : "/tmp") != 0 ||
        !mkdtemp(scratch)) {
        formatText(error, errorSize, "cannot make a scratch folder in %s: %s", tmp && *tmp ? tmp : "/tmp",
                   strerror(errno));
        scratch[0] = '\0';
        return -1;
    }
    char unpacked[PATH_LIMIT];
    joinPath(unpacked, sizeof unpacked, scratch, "unpacked");
    locateSubmission(handedIn, unpacked, located);
    return 0;
}

/* Where the time went, on stderr: the build's phases, the runs, and each stage's share of its budget. */
static void printTimings(const GradeResult *result, const CheckSet *set)
{
    fprintf(stderr, "timings: compile %.3f s, link %.3f s, runs %.3f s, total %.3f s\n",
            result->build.compilePhaseSeconds, result->build.linkPhaseSeconds, result->runSeconds,
            result->totalSeconds);
    fprintf(stderr, "timings by stage (seconds used of the budget):");
    for (int s = 0; s < STAGE_COUNT; s++) {
        double seconds = 0;
        for (int f = 0; f < FUNCTION_COUNT; f++)
            if ((int)STUDENT_FUNCTIONS[f].stage == s)
                seconds += result->runs[f].seconds;
        fprintf(stderr, "%s %s %.3f of %.1f", s ? "," : "", STAGES[s].id, seconds, stageBudget(set, (StageId)s));
    }
    fputs("\n", stderr);
}

int main(int argc, char **argv)
{
    Options options;
    int parsed = parseOptions(argc, argv, &options);
    if (parsed) {
        free(options.dirs);
        return parsed == 1 ? 0 : 2;
    }

    char here[PATH_LIMIT], root[PATH_LIMIT], kit[PATH_LIMIT], probes[PATH_LIMIT], skeletons[PATH_LIMIT];
    if (programDirectory(argv[0], here, sizeof here) != 0) {
        fprintf(stderr, "grade: cannot find where the grader is installed\n");
        return 1;
    }
    formatPath(root, sizeof root, "%s/..", here);
    formatPath(kit, sizeof kit, "%s/skeleton", root);
    formatPath(probes, sizeof probes, "%s/grader/probes", here);
    formatPath(skeletons, sizeof skeletons, "%s/grader/skeleton", here);
    if (!isDirectory(kit) || !isDirectory(probes)) {
        fprintf(stderr, "grade: the kit or the probes are missing beside %s: run make first\n", here);
        return 1;
    }

    /* The checks of the part asked for, and with a scheme (which may name the checks of either part) all. */
    Arena arena = {0};
    CheckSet all, set;
    initCheckSet(&all, &arena);
    initCheckSet(&set, &arena);
    /* The kit's public cases, for its vectors file or when asked for; else the instructor's hidden ones. */
    int publicCases = options.vectorsPath != NULL || options.publicCases;
    if (options.publicCases)
        options.seed = PUBLIC_SEED;
    if (options.vectorsPath)
        options.parts = PARTS_ALL;
    generateChecks(&all, publicCases ? PUBLIC_SEED : options.seed, publicCases,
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
    char scratch[PATH_LIMIT] = "";
    if (options.fixturesPath) {
        status = writeCompareFixtures(options.fixturesPath, here, &grade.build, error, sizeof error);
    } else if (options.vectorsPath) {
        status = writePublicVectors(options.vectorsPath, &set, &grade, root, error, sizeof error);
    } else if (options.similarity && !options.batchDir) {
        SimilarityOptions similarity = {kit, options.outDir, options.similarityThreshold, grade.build.sourceLimit, 0};
        status = runSimilarityCommand(options.dirs, options.dirCount, &similarity, error, sizeof error);
    } else if (options.batchDir) {
        BatchOptions batch = {.dir = options.batchDir, .outDir = options.outDir, .jobs = options.jobs,
                              .force = options.force, .seed = options.seed, .schemePath = options.schemePath,
                              .revealHidden = options.revealHidden, .shardIndex = options.shardIndex,
                              .shardCount = options.shardCount,
                              .insight = {options.frames, options.similarity, options.similarityThreshold, here}};
        status = runBatch(&batch, &set, &grade, error, sizeof error);
    } else if (options.merging) {
        BatchOptions merge = {.outDir = options.outDir, .mergeDirs = options.mergeDirs, .mergeCount = options.mergeCount};
        status = runBatch(&merge, &set, &grade, error, sizeof error);
    } else if (options.compareDir) {
        LocatedSubmission located;
        if (locateInScratch(options.compareDir, scratch, sizeof scratch, &located, error, sizeof error) != 0) {
            status = -1;
        } else {
            if (located.note[0])
                fprintf(stderr, "grade: %s: %s\n", options.compareDir, located.note);
            CompareOptions compare = {located.dir, options.outDir, options.keys, options.mapPath, here,
                                      options.parts};
            status = runComparison(&compare, &grade.build, error, sizeof error);
        }
    } else {
        GradeResult result;
        LocatedSubmission located;
        if (locateInScratch(options.dir, scratch, sizeof scratch, &located, error, sizeof error) != 0 ||
            gradeSubmission(located.dir, &set, &grade, options.seed, &result, &arena, error, sizeof error) != 0) {
            status = -1;
        } else {
            /* The report names the submission as given, and says where in it the files were. */
            result.submission = options.dir;
            result.note = located.note[0] ? located.note : NULL;
            if (options.timings)
                printTimings(&result, &set);
            if (options.reportDir) {
                status = writeReportFolder(&result, options.reportDir, options.revealHidden, error, sizeof error);
            } else {
                status = writeResult(&result, &options) ? -1 : 0;
                if (status)
                    formatText(error, sizeof error, "cannot write the report: %s", strerror(errno));
            }
            freeGradeResult(&result);
        }
    }
    if (status < 0 || (status == 2 && options.batchDir))
        fprintf(stderr, "grade: %s\n", error);
    if (scratch[0])
        removeTree(scratch);
    if (argc > 1)
        free(options.mergeDirs);
    freeMarkScheme(&scheme);
    arenaFree(&arena);
    free(options.dirs);
    return status < 0 ? 1 : status;
}

/*
 * grade.c - build/grade, the instructor's grader.
 *
 * Its options are the table in parseOptions (grade --help lists them), the
 * rules of how they go together are checkCombination's, its commands are the
 * table COMMANDS, and main runs the one the options ask for.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "intake/archive.h"
#include "core/files.h"
#include "checks/generate.h"
#include "intake/locate.h"
#include "core/memory.h"
#include "core/options.h"
#include "core/paths.h"
#include "core/stage_options.h"
#include "commands.h"
#include "reports/formats.h"
#include "batch/shard.h"
#include "similarity/similarity.h"

#define DEFAULT_SEED 373
#define PUBLIC_SEED 2015u
#define TEXT_OF(number) #number
#define NUMBER_TEXT(number) TEXT_OF(number)

/* Which options go together, around the formats' names (formats.h); the options are the table in parseOptions. */
#define USAGE_BEFORE_FORMATS "usage: grade [--part 1|2|all] [--format "
#define USAGE_AFTER_FORMATS "] [--stage ID]\n" \
                            "             [--seed N] [--scheme FILE] [--show-output] DIR\n" \
                            "       grade --batch DIR --out OUT [--part 1|2|all] [-j N] [--force] [--shard K/N] " \
                            "[--seed N]\n" \
                            "                     [--scheme FILE] [--frames] [--similarity [--similarity-threshold X]]\n" \
                            "       grade --merge OUT1 OUT2 ... --out OUT\n" \
                            "       grade --compare DIR --out OUT [--part 1|2|all] [--keys KEYS] [--map FILE]\n" \
                            "       grade --similarity DIR... --out OUT [--similarity-threshold X]\n" \
                            "       grade --list-checks [--part 1|2|all] | --help\n"

#define ABOUT "\n" \
              "DIR holds a student's linalg.c, player.c, raycaster.c and renderer.c (any of them;\n" \
              "a missing file counts as the unedited skeleton's), at its top, in a folder inside it, or in\n" \
              "an archive in it; DIR may be an archive (.zip, .tar.gz, .tgz, .tar) itself. Each\n" \
              "file is compiled on its own in a sandbox; each stage is checked against the\n" \
              "reference's versions of everything else, in a time budget of its own, so a bug\n" \
              "costs marks in its own stage only. Hidden cases are made from the seed: the same\n" \
              "submission and seed always give the same marks.\n"
/* The usage, --help's text before the options and what follows a usage error: describeGrade fills them. */
static char usage[1024], about[2048], afterError[1200];

static const Program GRADE_PROGRAM = {
    .name = "grade",
    .afterError = afterError,
    .about = about,
    .closing = "Exit status: 0 when grading finished (whatever the marks), 2 for a usage error,\n"
               "1 when the grader itself failed.\n",
};

/* Which command the options ask for, one test each. */
static int asksSimilarity(const Options *o) { return o->similarity && !o->batchDir; }
static int asksOne(const Options *o) { return o->dir && !asksSimilarity(o); }
static int asksBatch(const Options *o) { return o->batchDir != NULL; }
static int asksMerge(const Options *o) { return o->merging; }
static int asksCompare(const Options *o) { return o->compareDir != NULL; }
static int asksList(const Options *o) { return o->listChecks; }
static int asksVectors(const Options *o) { return o->vectorsPath != NULL; }
static int asksFixtures(const Options *o) { return o->fixturesPath != NULL; }

typedef struct {
    const char *name;                     /* as usage errors name it */
    int (*asked)(const Options *options); /* TRUE when the options ask for it */
    int (*run)(Run *run);
    int writesOut;                        /* it writes into --out OUT, which it needs */
    int named;                            /* usage errors list it (make dist's own commands are not) */
    int beforeScheme;                     /* it runs before --scheme is read, and needs no scheme */
} Command;

/* Every command of grade, once: the options ask for one of them (checkCombination), and main runs it. */
static const Command COMMANDS[] = {
    {"DIR", asksOne, gradeOne, .named = 1},
    {"--batch", asksBatch, gradeClass, .writesOut = 1, .named = 1},
    {"--merge", asksMerge, mergeShards, .writesOut = 1, .named = 1},
    {"--compare", asksCompare, compareWithReference, .writesOut = 1, .named = 1},
    {"--similarity", asksSimilarity, findSimilarSubmissions, .writesOut = 1, .named = 1},
    {"--list-checks", asksList, listChecks, .named = 1, .beforeScheme = 1},
    {"--write-public-vectors", asksVectors, writeVectors, .named = 0},
    {"--write-compare-fixtures", asksFixtures, writeFixtures, .named = 0},
};
#define COMMAND_COUNT (sizeof COMMANDS / sizeof COMMANDS[0])

/* The command the options ask for (the last, if several), or NULL; *count says how many they ask for. */
static const Command *askedCommand(const Options *options, int *count)
{
    const Command *asked = NULL;
    *count = 0;
    for (size_t i = 0; i < COMMAND_COUNT; i++)
        if (COMMANDS[i].asked(options)) {
            asked = &COMMANDS[i];
            ++*count;
        }
    return asked;
}

/* Writes the names of the commands usage errors list (only those writing into --out when writing) into text. */
static void nameCommands(int writing, const char *separator, const char *last, char *text, size_t size)
{
    int count = 0, written = 0;
    for (size_t i = 0; i < COMMAND_COUNT; i++)
        count += COMMANDS[i].named && (!writing || COMMANDS[i].writesOut);
    text[0] = '\0';
    for (size_t i = 0; i < COMMAND_COUNT; i++)
        if (COMMANDS[i].named && (!writing || COMMANDS[i].writesOut)) {
            size_t used = strlen(text);
            formatText(text + used, size - used, "%s%s", written == 0 ? "" : written == count - 1 ? last : separator,
                       COMMANDS[i].name);
            written++;
        }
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

/* The parse functions of grade's checked options (OptionParser, options.h). */

static int parseSeed(const char *value, void *seed, char *takes, size_t takesSize)
{
    return parseWhole(value, seed) == 0 ? 0 : refuseValue(takes, takesSize, "a whole number");
}

static int parseSlice(const char *value, void *slice, char *takes, size_t takesSize)
{
    Slice *chosen = slice;
    return parseShard(value, &chosen->index, &chosen->count) == 0
               ? 0
               : refuseValue(takes, takesSize, "K/N, slice K of N (1 <= K <= N)");
}

static int parseJobs(const char *value, void *jobs, char *takes, size_t takesSize)
{
    unsigned long long number;
    if (parseWhole(value, &number) != 0 || number < 1 || number > 64)
        return refuseValue(takes, takesSize, "a number of jobs from 1 to 64");
    *(int *)jobs = (int)number;
    return 0;
}

static int parseThreshold(const char *value, void *threshold, char *takes, size_t takesSize)
{
    return parseSimilarityThreshold(value, threshold) == 0 ? 0 : refuseValue(takes, takesSize, "a score from 0 to 1");
}

/*
 * Reads the seed from a file of its own (what the platform packages keep
 * beside their scripts): a whole number, with any spaces, line ends (CRLF
 * too) and a UTF-8 byte-order mark around it, as editors on any system save
 * it. Returns 0, or -1 after saying why.
 */
static int readSeedFile(const char *path, unsigned long long *seed)
{
    char *text = readInstructorInput(path, 4096, NULL);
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

/* An argument that is no option: a shard's folder after --merge, else a DIR. */
static void takeFolder(const char *argument, void *context)
{
    Options *options = context;
    if (options->merging) {
        options->mergeDirs[options->mergeCount++] = argument;
        return;
    }
    if (!options->dir)
        options->dir = argument;
    options->dirs[options->dirCount++] = argument;
}

/* A rule between options: when it is broken, the usage error says message and detail. */
typedef struct {
    int broken;
    const char *message, *detail;
} Rule;

/* Returns 2 after the usage error of the first broken rule, or 0 when none is. */
static int refuseBrokenRule(const Rule *rules, size_t count)
{
    for (size_t i = 0; i < count; i++)
        if (rules[i].broken)
            return refuseUsage(&GRADE_PROGRAM, "%s%s", rules[i].message, rules[i].detail ? rules[i].detail : "");
    return 0;
}

/*
 * Checks that the folders the options name exist: a submission or a class
 * may come as an archive, the shards' outputs are folders. Returns 0, or 2
 * after saying which is not.
 */
static int checkFolders(const Options *options)
{
    const char *dir = options->dir ? options->dir : options->batchDir ? options->batchDir : options->compareDir;
    char tooLong[256];
    if (dir && checkPathRoom(dir, 0, tooLong, sizeof tooLong) != 0) {
        fprintf(stderr, "grade: %s\n", tooLong);
        return 2;
    }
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

/*
 * Checks how the options given go together, once all are read: the rules
 * below in order, the first broken one being the usage error; then reads
 * the seed file, settles the part, and checks the folders. Returns 0 or 2.
 */
static int checkCombination(Options *options)
{
    /* --similarity without --batch compares the DIRs instead of grading one. */
    int comparing = asksSimilarity(options), modes;
    const Command *command = askedCommand(options, &modes);
    /* The command writes into --out: by the rules that need it, it is the one asked for (modes > 1 is refused first). */
    int writing = command && command->writesOut;
    char commands[256], oneOf[300], needsOut[100], writers[200], outWith[300];
    nameCommands(0, ", ", ", ", commands, sizeof commands);
    formatText(oneOf, sizeof oneOf, "give one of %s", commands);
    formatText(needsOut, sizeof needsOut, "%s needs --out OUT", command ? command->name : "");
    nameCommands(1, ", ", " or ", writers, sizeof writers);
    formatText(outWith, sizeof outWith, "--out goes with %s", writers);
    const Rule anyCommand[] = {
        {comparing && !options->dir, "--similarity needs the folders to compare (DIR...) or --batch DIR", NULL},
        {!comparing && options->dirCount > 1, "one submission folder at a time; extra argument ", options->dirs[1]},
        {modes == 0, "which submission? give a folder (DIR), --batch DIR or --compare DIR", NULL},
        {modes > 1, oneOf, NULL},
        {writing && !options->outDir, needsOut, NULL},
        {options->merging && options->mergeCount == 0,
         "--merge needs the shards' output folders: --merge OUT1 OUT2 ... --out OUT", NULL},
        {options->shard.count && !options->batchDir, "--shard goes with --batch", NULL},
        {options->reportDir && (!options->dir || comparing), "--report-dir goes with a single submission DIR", NULL},
        {options->outDir && !writing, outWith, NULL},
        {options->frames && !options->batchDir, "--frames goes with --batch", NULL},
        {options->thresholdGiven && !options->similarity, "--similarity-threshold goes with --similarity", NULL},
    };
    if (refuseBrokenRule(anyCommand, sizeof anyCommand / sizeof anyCommand[0]))
        return 2;
    if (comparing)
        return 0; /* each DIR is checked as it is read */
    int forStudents = options->format->studentsRead || options->batchDir || options->reportDir;
    char studentsRead[100], alwaysFull[100], reveal[400];
    nameReportFormats(FORMAT_FOR_GRADE, 1, ", ", " or ", studentsRead, sizeof studentsRead);
    nameReportFormats(FORMAT_FOR_GRADE, 0, ", ", " and ", alwaysFull, sizeof alwaysFull);
    formatText(reveal, sizeof reveal, "--reveal-hidden changes what students see: it goes with --format %s, "
               "--report-dir or --batch (%s always show everything)", studentsRead, alwaysFull);
    const Rule grading[] = {
        {(options->keys || options->mapPath) && !options->compareDir, "--keys and --map go with --compare", NULL},
        {options->seedGiven > 1, "give the seed once: --seed N or --seed-file FILE", NULL},
        {options->publicCases && options->seedGiven,
         "--public-cases grades on the kit's public cases, which have their own seed: drop --seed", NULL},
        {options->revealHidden && !forStudents, reveal, NULL},
    };
    if (refuseBrokenRule(grading, sizeof grading / sizeof grading[0]))
        return 2;
    if (options->seedFile && readSeedFile(options->seedFile, &options->seed) != 0)
        return 2;
    if (options->stage >= 0 && !options->partGiven)
        options->parts = stagePart(options->stage);
    if (options->stage >= 0 && !stageInParts(options->stage, options->parts))
        return refuseUsage(&GRADE_PROGRAM, "--stage names a stage of the other part: %s", STAGES[options->stage].id);
    return checkFolders(options);
}

/* Fills the usage and --help's texts that list the formats (formats.h): --format's into formats, --report-dir's
   into folder. */
static void describeGrade(char *formats, size_t formatsSize, char *folder, size_t folderSize)
{
    char names[256];
    nameReportFormats(FORMAT_FOR_GRADE, -1, "|", "|", names, sizeof names);
    formatText(usage, sizeof usage, USAGE_BEFORE_FORMATS "%s" USAGE_AFTER_FORMATS, names);
    formatText(about, sizeof about, "grade - marks ray caster submissions, stage by stage.\n\n%s" ABOUT, usage);
    formatText(afterError, sizeof afterError, "\n%sTry 'grade --help' for more.\n", usage);
    describeReportFormats(FORMAT_FOR_GRADE, formats, formatsSize);
    describeReportFolder(folder, folderSize);
}

/* Returns 0 to go on, 1 after --help, or 2 after a usage error. */
static int parseOptions(int argc, char **argv, Options *options)
{
    static char formats[1024], folder[512];
    describeGrade(formats, sizeof formats, folder, sizeof folder);
    static const char *noDirs[1];
    memset(options, 0, sizeof *options);
    options->mergeDirs = argc > 1 ? allocateZeroed((size_t)argc, sizeof *options->mergeDirs) : noDirs;
    options->stage = -1;
    options->format = defaultReportFormat(FORMAT_FOR_GRADE);
    options->parts = PART_1;
    options->seed = DEFAULT_SEED;
    options->similarityThreshold = SIMILARITY_THRESHOLD;
    options->dirs = allocateZeroed((size_t)argc + 1, sizeof *options->dirs);
    /* The stages' names and marks in the help, from the stage table. */
    char firstStages[160], secondStages[160], firstMarks[200], secondMarks[200], partHelp[600], schemeHelp[600];
    stageIdsOfParts(PART_1, firstStages, sizeof firstStages);
    stageIdsOfParts(PART_2, secondStages, sizeof secondStages);
    stageMarksOfParts(PART_1, firstMarks, sizeof firstMarks);
    stageMarksOfParts(PART_2, secondMarks, sizeof secondMarks);
    formatText(partHelp, sizeof partHelp, "which part to grade: 1 (the default:\n%s),\n2 (renderer.c: %s) or all\n"
               "(both, Part 1's stages first); --batch, --compare, --stage,\n--scheme and --list-checks follow it",
               firstStages, secondStages);
    formatText(schemeHelp, sizeof schemeHelp, "stage marks and check weights (see --list-checks; the default\n"
               "is %s for\nPart 1, and %s for Part 2)", firstMarks, secondMarks);
    /* Every option of grade, once: reading them, --help and their usage errors all come from here. */
    const Option table[] = {
        {OPTION_HEADING, .help = "What is graded:"},
        {OPTION_PARSED, "--part", .value = "P", .parse = parsePartOption, .field = &options->parts,
         .given = &options->partGiven,
         .help = partHelp},
        {OPTION_PARSED, "--stage", .value = "ID", .parse = parseStageOption, .field = &options->stage,
         .help = "check one stage only (of the part; a Part 2 stage alone implies --part 2)"},
        {OPTION_PARSED, "--seed", .value = "N", .parse = parseSeed, .field = &options->seed,
         .given = &options->seedGiven,
         .help = "the seed of the hidden cases (default " NUMBER_TEXT(DEFAULT_SEED) "); use your own"},
        {OPTION_TEXT, "--seed-file", .value = "FILE", .field = &options->seedFile, .given = &options->seedGiven,
         .help = "the seed, from a file of its own (spaces, CRLF, a BOM are fine)"},
        {OPTION_TEXT, "--scheme", .value = "FILE", .field = &options->schemePath,
         .help = schemeHelp},
        {OPTION_FLAG, "--public-cases", .field = &options->publicCases,
         .help = "grade on the student kit's public cases instead of hidden ones"},

        {OPTION_HEADING, .help = "Reports:"},
        {OPTION_PARSED, "--format", .value = "F", .parse = parseGradeFormat, .field = &options->format,
         .help = formats},
        {OPTION_FLAG, "--reveal-hidden", .field = &options->revealHidden,
         .help = "let the platforms' formats show the hidden cases to students too"},
        {OPTION_FLAG, "--show-output", .field = &options->showOutput,
         .help = "show (escaped) what the student's code printed"},
        {OPTION_TEXT, "--report-dir", .value = "OUT", .field = &options->reportDir, .help = folder},
        {OPTION_FLAG, "--timings", .field = &options->timings,
         .help = "also print where the time went (compile, link, runs, each stage)\n"
                 "on stderr"},

        {OPTION_HEADING, .help = "A class:"},
        {OPTION_TEXT, "--batch", .value = "DIR", .field = &options->batchDir,
         .help = "grade every submission in DIR (a folder, or a .zip or .tar.gz of a\n"
                 "class as Moodle, Gradescope or Canvas export it) into --out OUT:\n"
                 "marks.csv (with the student ids), summary.txt, and per submission\n"
                 "report.txt, result.json, results.json; a rerun skips what is\n"
                 "graded and unchanged (--force regrades); and index.html, a page\n"
                 "of the class (marks, pass rates, failing checks and their hints,\n"
                 "a link to each report)"},
        {OPTION_TEXT, "--out", .value = "OUT", .field = &options->outDir,
         .help = "the folder --batch, --merge, --compare and --similarity write into"},
        {OPTION_PARSED, "-j", .value = "N", .parse = parseJobs, .field = &options->jobs,
         .help = "submissions graded at once in a batch (default: the cores)"},
        {OPTION_FLAG, "--force", .field = &options->force,
         .help = "with --batch: regrade even the submissions graded and unchanged"},
        {OPTION_PARSED, "--shard", .value = "K/N", .parse = parseSlice, .field = &options->shard,
         .help = "grade only the K-th of N slices of the batch (by name)"},
        {OPTION_FLAG, "--merge", .field = &options->merging,
         .help = "join the shards' output folders that follow it (OUT1 OUT2 ...)\n"
                 "into --out OUT's marks.csv and summary.txt, as one batch would\n"
                 "have written them"},
        {OPTION_FLAG, "--frames", .field = &options->frames,
         .help = "with --batch: each student's frame beside the reference's on\n"
                 "index.html (the PNGs of --compare, in OUT/SUBMISSION/frames/)"},

        {OPTION_HEADING, .help = "Similar submissions:"},
        {OPTION_FLAG, "--similarity", .field = &options->similarity,
         .help = "with --batch: also compare the submissions with each other;\n"
                 "alone, --similarity DIR... --out OUT compares the submissions in\n"
                 "the DIRs (a DIR with a student file at its top is one submission,\n"
                 "any other a class or its archive, read as --batch reads it). Writes\n"
                 "OUT/similarity.csv (every pair scoring " SIMILARITY_FLOOR_TEXT " or more) and\n"
                 "OUT/similarity.html (the pairs from the threshold up, their\n"
                 "matching functions side by side). Only what the students wrote\n"
                 "counts: the skeleton, the reference and the provided code are\n"
                 "taken out first"},
        {OPTION_PARSED, "--similarity-threshold", .value = "X", .parse = parseThreshold,
         .field = &options->similarityThreshold, .given = &options->thresholdGiven,
         .help = "the score from 0 to 1 from which similarity.html shows a pair\n"
                 "(default " SIMILARITY_THRESHOLD_TEXT ")"},

        {OPTION_HEADING, .help = "Comparing with the reference:"},
        {OPTION_TEXT, "--compare", .value = "DIR", .field = &options->compareDir,
         .help = "render the student's build and the reference with the same key\n"
                 "script, write both frames, a diff and rays.csv into --out OUT;\n"
                 "--part 1 draws the student's rays with the reference's renderer,\n"
                 "2 the reference's rays with the student's, all the student's own"},
        {OPTION_TEXT, "--keys", .value = "KEYS", .field = &options->keys,
         .help = "with --compare: the key script both play (the viewer's keys)"},
        {OPTION_TEXT, "--map", .value = "FILE", .field = &options->mapPath,
         .help = "with --compare: the map both play on, instead of the default one"},

        {OPTION_HEADING, .help = "Other:"},
        {OPTION_FLAG, "--list-checks", .field = &options->listChecks,
         .help = "every check's id, stage and weight, for mark schemes"},
        {OPTION_HELP, "--help", .alias = "-h", .help = "this help"},
        {OPTION_TEXT, "--write-public-vectors", .value = "FILE", .field = &options->vectorsPath,
         .help = "write the student kit's public cases into FILE (for make dist)"},
        {OPTION_TEXT, "--write-compare-fixtures", .value = "DIR", .field = &options->fixturesPath,
         .help = "write the reference's runs of make compare's key scripts into DIR\n"
                 "(for make dist)"},
    };
    const CommandLine line = {&GRADE_PROGRAM, table, sizeof table / sizeof table[0], takeFolder, options};
    int read = readCommandLine(&line, argc, argv);
    return read != OPTIONS_READ ? read : checkCombination(options);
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
    GradeOptions grade;
    memset(&grade, 0, sizeof grade);
    static Run run; /* static: its error and scratch buffers are large */
    run = (Run){&options, here, root, kit, &set, &grade, &arena, "", ""};
    int asked;
    const Command *command = askedCommand(&options, &asked);
    if (command->beforeScheme) {
        int status = command->run(&run);
        arenaFree(&arena);
        free(options.dirs);
        return status;
    }
    MarkScheme scheme;
    defaultMarkScheme(&scheme);
    if (options.schemePath && readMarkScheme(options.schemePath, &all, &scheme, run.error, sizeof run.error) != 0) {
        fprintf(stderr, "grade: %s\n", run.error);
        return 2;
    }

    defaultBuildOptions(&grade.build);
    grade.build.kitDir = kit;
    grade.build.skeletonLibDir = skeletons;
    grade.probeDir = probes;
    grade.isolated = 1;
    grade.scheme = &scheme;
    grade.onlyStage = options.stage;
    grade.parts = options.parts;
    grade.build.withRenderer = (options.parts & PART_2) != 0;

    int status = command->run(&run);
    if (status < 0 || (status == 2 && options.batchDir))
        fprintf(stderr, "grade: %s\n", run.error);
    if (run.scratch[0])
        removeTree(run.scratch);
    if (argc > 1)
        free(options.mergeDirs);
    freeMarkScheme(&scheme);
    arenaFree(&arena);
    free(options.dirs);
    return status < 0 ? 1 : status;
}

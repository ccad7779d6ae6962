/*
 * commands.c - the commands of build/grade (commands.h), each given the
 * options read, where the grader is, the checks and how to grade them.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "batch/batch.h"
#include "commands.h"
#include "compare/comparison.h"
#include "intake/locate.h"
#include "core/paths.h"
#include "publish/publish.h"
#include "similarity/similarity.h"

/* Prints the report in the format asked for. Returns 0, or 1 when it could not be written. */
static int writeResult(const GradeResult *result, const Options *options)
{
    Text out = {0};
    TextReportOptions text = {isatty(STDOUT_FILENO) && !getenv("NO_COLOR"), options->showOutput, 0, NULL, 0};
    char hint[COMPARE_HINT_LIMIT];
    writeCompareHint(result, hint, sizeof hint);
    text.compareHint = hint;
    const ReportSettings settings = {&text, options->revealHidden};
    options->format->write(result, &settings, &out);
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

int gradeOne(Run *run)
{
    const Options *options = run->options;
    GradeResult result;
    LocatedSubmission located;
    if (locateInScratch(options->dir, run->scratch, sizeof run->scratch, &located, run->error, sizeof run->error) != 0 ||
        gradeSubmission(located.dir, run->set, run->grade, options->seed, &result, run->arena, run->error,
                        sizeof run->error) != 0)
        return -1;
    /* The report names the submission as given, and says where in it the files were. */
    result.submission = options->dir;
    result.note = located.note[0] ? located.note : NULL;
    if (options->timings)
        printTimings(&result, run->set);
    int status = 0;
    if (options->reportDir) {
        status = writeReportFolder(&result, options->reportDir, options->revealHidden, run->error, sizeof run->error);
    } else if (writeResult(&result, options) != 0) {
        formatText(run->error, sizeof run->error, "cannot write the report: %s", strerror(errno));
        status = -1;
    }
    freeGradeResult(&result);
    return status;
}

int gradeClass(Run *run)
{
    const Options *options = run->options;
    BatchOptions batch = {.dir = options->batchDir, .outDir = options->outDir, .jobs = options->jobs,
                          .force = options->force, .seed = options->seed, .schemePath = options->schemePath,
                          .revealHidden = options->revealHidden, .shardIndex = options->shard.index,
                          .shardCount = options->shard.count,
                          .insight = {options->frames, options->similarity, options->similarityThreshold, run->here}};
    return runBatch(&batch, run->set, run->grade, run->error, sizeof run->error);
}

int mergeShards(Run *run)
{
    const Options *options = run->options;
    BatchOptions merge = {.outDir = options->outDir, .mergeDirs = options->mergeDirs, .mergeCount = options->mergeCount,
                          .mergeParts = options->partGiven ? options->parts : 0};
    return runBatch(&merge, run->set, run->grade, run->error, sizeof run->error);
}

int compareWithReference(Run *run)
{
    const Options *options = run->options;
    LocatedSubmission located;
    if (locateInScratch(options->compareDir, run->scratch, sizeof run->scratch, &located, run->error,
                        sizeof run->error) != 0)
        return -1;
    if (located.note[0])
        fprintf(stderr, "grade: %s: %s\n", options->compareDir, located.note);
    CompareOptions compare = {located.dir, options->outDir, options->keys, options->mapPath, run->here, options->parts};
    return runComparison(&compare, &run->grade->build, run->error, sizeof run->error);
}

int findSimilarSubmissions(Run *run)
{
    const Options *options = run->options;
    SimilarityOptions similarity = {run->kit, options->outDir, options->similarityThreshold,
                                    run->grade->build.sourceLimit, 0};
    return runSimilarityCommand(options->dirs, options->dirCount, &similarity, run->error, sizeof run->error);
}

int listChecks(Run *run)
{
    printf("%-40s %-9s %-7s %s\n", "id", "stage", "weight", "what it checks");
    for (int i = 0; i < run->set->count; i++) {
        const Check *check = &run->set->checks[i];
        printf("%-40s %-9s %-7g %s\n", check->id, STAGES[STUDENT_FUNCTIONS[check->function].stage].id, check->weight,
               check->name);
    }
    return 0;
}

int writeVectors(Run *run)
{
    return writePublicVectors(run->options->vectorsPath, run->set, run->grade, run->root, run->error,
                              sizeof run->error);
}

int writeFixtures(Run *run)
{
    return writeCompareFixtures(run->options->fixturesPath, run->here, &run->grade->build, run->error,
                                sizeof run->error);
}

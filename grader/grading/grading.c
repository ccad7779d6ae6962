/*
 * grading.c - build, run, judge, add up.
 */
#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "grading/grading.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"
#include "grading/together.h"

#define OUTPUT_KEPT 4096

const char *statusName(SubmissionStatus status)
{
    static const char *const names[] = {"graded", "no-files", "compile-error", "timeout", "crashed"};
    return names[status];
}

int stageGraded(const GradeResult *result, int stage)
{
    return stageInParts(stage, result->parts);
}

double roundMarks(double marks)
{
    return round(marks * 100) / 100;
}

/*
 * "expected A (or B, or C: more than one answer is right here)". Answers that
 * differ by less than they are shown to (hits a hair apart) are shown once.
 */
static void describeAccepted(const Check *check, const Expectation *expect, int focus, Text *text)
{
    char shown[MAX_ACCEPTED][600];
    int distinct = 0;
    for (int i = 0; i < expect->accepted; i++) {
        describeExpected(check->aspect, expect->answers[i], focus, shown[distinct], sizeof shown[distinct]);
        int repeated = 0;
        for (int k = 0; k < distinct; k++)
            repeated |= strcmp(shown[k], shown[distinct]) == 0;
        if (!repeated) {
            textPrintf(text, "%s%s", distinct == 0 ? "" : distinct == 1 ? " (or " : ", or ", shown[distinct]);
            distinct++;
        }
    }
    if (distinct > 1 && (check->aspect == ASPECT_HIT || check->aspect == ASPECT_HIT_TYPE))
        textAppend(text, ": the ray passes so close to a corner or an edge that each is right)");
    else if (distinct > 1)
        textAppend(text, ": each is right here)");
}

static const char *describeFailure(const Check *check, const TestCase *test, const CaseOutcome *outcome,
                                   const double *values, const char *hint, Arena *arena)
{
    Text text = {0};
    textPrintf(&text, "input: %s\n", test->description ? test->description : "(see the check)");
    if (outcome->status != CASE_ANSWERED) {
        textPrintf(&text, "%s", outcome->note ? outcome->note : "no answer");
    } else {
        int focus = test->expect.accepted ? firstMisfit(check->aspect, test->expect.answers[0], values) : 0;
        char got[600];
        describeValues(check->aspect, values, focus, got, sizeof got);
        textAppend(&text, "expected ");
        describeAccepted(check, &test->expect, focus, &text);
        textPrintf(&text, ", got %s", got);
    }
    if (hint)
        textPrintf(&text, "\nhint: %s", hint);
    const char *message = arenaStrdup(arena, text.data);
    textFree(&text);
    return message;
}

/*
 * A failure as a student may see it when the cases are hidden: how many
 * failed, why when it was not a wrong answer (a crash, a hang), and the hint;
 * never the input or an expected value.
 */
static const char *describeHiddenFailure(const CaseOutcome *outcome, const char *hint, int failures, int total,
                                         Arena *arena)
{
    Text text = {0};
    textPrintf(&text, "%d of %d hidden case%s failed (their inputs and answers stay hidden; make check in the "
                      "student kit runs the public ones)", failures, total, total == 1 ? "" : "s");
    if (outcome->status != CASE_ANSWERED && outcome->note)
        textPrintf(&text, "\n%s", outcome->note);
    if (hint)
        textPrintf(&text, "\nhint: %s", hint);
    const char *message = arenaStrdup(arena, text.data);
    textFree(&text);
    return message;
}

/* How one case went: whether it failed, and every known mistake its answer fits. */
typedef struct {
    int failed;
    int hintCount;
    const char *hints[MAX_MISTAKES];
} Verdict;

static int fitsHint(const Verdict *verdict, const char *hint)
{
    for (int h = 0; hint && h < verdict->hintCount; h++)
        if (strcmp(verdict->hints[h], hint) == 0)
            return 1;
    return 0;
}

/* The hint that fits the most failed cases (the first such, on a tie), or NULL if none fits any. */
static const char *bestHint(const Verdict *verdicts, int count, int *fits)
{
    const char *best = NULL;
    *fits = 0;
    for (int i = 0; i < count; i++)
        for (int h = 0; h < verdicts[i].hintCount; h++) {
            int matches = 0;
            for (int k = 0; k < count; k++)
                matches += fitsHint(&verdicts[k], verdicts[i].hints[h]);
            if (matches > *fits) {
                *fits = matches;
                best = verdicts[i].hints[h];
            }
        }
    return best;
}

/*
 * Judges every case, then words the failure: the hint that explains the most
 * failed cases (one mistake can look like another on some cases), shown on
 * the first case it explains.
 */
static void judgeCheck(const Check *check, const CaseOutcome *outcomes, CheckResult *result, Arena *arena)
{
    int size = aspectSize(check->aspect);
    double *values = arenaAlloc(arena, sizeof(double) * (size_t)size);
    Verdict *verdicts = arenaAlloc(arena, sizeof(Verdict) * (size_t)(check->caseCount + 1));
    int failures = 0;
    result->total = check->caseCount;
    for (int i = 0; i < check->caseCount; i++) {
        const TestCase *test = &check->cases[i];
        const CaseOutcome *outcome = &outcomes[i];
        int accepted = 0;
        if (outcome->status == CASE_ANSWERED) {
            observe(check->aspect, &test->input, &test->expect, &outcome->result, outcome->extra, values);
            accepted = answerAccepted(&test->expect, check->aspect, values);
            for (int m = 0; !accepted && m < test->expect.mistakeCount; m++)
                if (valuesFit(test->expect.mistakes[m].values, values, size))
                    verdicts[i].hints[verdicts[i].hintCount++] = test->expect.mistakes[m].hint;
        } else if (outcome->status == CASE_TIMED_OUT && test->expect.hangHint) {
            verdicts[i].hints[verdicts[i].hintCount++] = test->expect.hangHint;
        }
        verdicts[i].failed = !accepted;
        result->passedCases += accepted;
        failures += !accepted;
    }
    result->passed = result->total > 0 && result->passedCases == result->total;
    if (!failures)
        return;
    int fits;
    const char *hint = bestHint(verdicts, check->caseCount, &fits);
    int shown = -1;
    for (int i = 0; i < check->caseCount && shown < 0; i++)
        if (verdicts[i].failed && (!hint || fitsHint(&verdicts[i], hint)))
            shown = i;
    /* A case failed (failures > 0), and the best hint, when there is one, came from a failed case's own hints. */
    assert(shown >= 0);
    const CaseOutcome *outcome = &outcomes[shown];
    const TestCase *test = &check->cases[shown];
    if (outcome->status == CASE_ANSWERED) {
        observe(check->aspect, &test->input, &test->expect, &outcome->result, outcome->extra, values);
        /* A global left as the probe filled it says more than the check's general advice. */
        int focus = test->expect.accepted ? firstMisfit(check->aspect, test->expect.answers[0], values) : 0;
        if (!hint)
            hint = unsetGlobalHint(check->aspect, values, focus);
    }
    /* Skipped cases say why themselves; a crash or a wrong answer gets the check's own advice. */
    if (!hint && outcome->status != CASE_NOT_RUN)
        hint = check->hint;
    result->hint = hint;
    result->message = describeFailure(check, &check->cases[shown], outcome, values, hint, arena);
    result->studentMessage = describeHiddenFailure(outcome, hint, failures, result->total, arena);
    if (result->total > 1 && fits && fits < failures)
        result->message = arenaPrintf(arena, "%s\n(%d of %d cases failed; the hint fits %d of them)", result->message,
                                      failures, result->total, fits);
    else if (result->total > 1)
        result->message = arenaPrintf(arena, "%s\n(%d of %d cases failed)", result->message, failures, result->total);
}

/* TRUE when the set has checks of the function. */
static int hasChecks(const CheckSet *set, int function)
{
    for (int c = 0; c < set->count; c++)
        if ((int)set->checks[c].function == function)
            return 1;
    return 0;
}

/*
 * The bound on one grade that the documents promise (core/limits.h): the
 * build's budget, then every graded stage's budget, each stage spending no
 * more than its own. Part 1's stages come before STAGE_HEIGHT.
 */
enum {
#define PART1_FUNCTION(id, name, file, stage, call, returns, parameters) +1
    PART1_FUNCTION_COUNT = 0
#include "kit_api.def"
};
_Static_assert(BUILD_SECONDS * 1000 + STAGE_HEIGHT * STAGE_BASE_MILLISECONDS +
                       PART1_FUNCTION_COUNT * FUNCTION_MILLISECONDS <= PART1_GRADE_SECONDS * 1000,
               "Part 1's build and stage budgets must add up to no more than PART1_GRADE_SECONDS");
_Static_assert(BUILD_SECONDS * 1000 + STAGE_COUNT * STAGE_BASE_MILLISECONDS + FUNCTION_COUNT * FUNCTION_MILLISECONDS <=
                       GRADE_SECONDS * 1000,
               "the build and every stage's budget must add up to no more than GRADE_SECONDS");

double stageBudget(const CheckSet *set, StageId stage)
{
    double seconds = STAGE_BASE_SECONDS;
    for (int f = 0; f < FUNCTION_COUNT; f++)
        if (STUDENT_FUNCTIONS[f].stage == stage && hasChecks(set, f))
            seconds += FUNCTION_SECONDS;
    return seconds;
}

/* Runs or refuses every case of the checks of one function. */
static int runFunction(const GradeOptions *options, FunctionId function, const Check **checks, int count,
                       CaseOutcome *outcomes, GradeResult *result, StageClock *clock, double reserveSeconds,
                       double deadline, Arena *arena, char *error, size_t errorSize)
{
    int total = 0;
    for (int c = 0; c < count; c++)
        total += checks[c]->caseCount;
    const char *problem = result->build.functionProblem[function];
    if (problem[0]) {
        for (int i = 0; i < total; i++) {
            outcomes[i].status = CASE_NOT_RUN;
            outcomes[i].note = arenaPrintf(arena, "not run: %s", problem);
        }
        return 0;
    }
    const char *libraries[STUDENT_FILE_COUNT];
    char probe[PATH_LIMIT];
    RunOptions run;
    memset(&run, 0, sizeof run);
    run.libraryCount = buildLibraries(&result->build, libraries, STUDENT_FILE_COUNT);
    run.libraries = libraries;
    if (options->probeDir)
        joinPath(probe, sizeof probe, options->probeDir, STUDENT_FUNCTIONS[function].name);
    else
        formatPath(probe, sizeof probe, "%s", options->probePath);
    run.probePath = probe;
    run.workDir = result->build.workDir;
    run.caseSeconds = options->caseSeconds > 0 ? options->caseSeconds : CASE_MILLISECONDS / 1000.0;
    run.clock = clock;
    run.reserveSeconds = reserveSeconds;
    run.deadline = deadline;
    run.stageSeconds = clock->budget;
    run.crashesPerCheck = 5;
    run.timeoutsPerFunction = 2;
    captureInit(&result->output[function], OUTPUT_KEPT);
    return runFunctionCases(&run, function, checks, count, outcomes, &result->output[function],
                            &result->runs[function], arena, error, errorSize);
}

/* Splits a stage's marks over its checks in hundredths, so that the parts add up exactly. */
static void shareMarks(const MarkScheme *scheme, StageResult *stage, double marks)
{
    long hundredths = lround(marks * 100);
    double totalWeight = 0;
    for (int c = 0; c < stage->checkCount; c++)
        totalWeight += stage->checks[c].weight = checkWeight(scheme, stage->checks[c].check);
    long given = 0;
    size_t count = stage->checkCount > 0 ? (size_t)stage->checkCount : 1;
    double *remainders = allocateZeroed(count, sizeof(double));
    long *parts = allocateZeroed(count, sizeof(long));

    for (int c = 0; c < stage->checkCount && totalWeight > 0; c++) {
        double exact = hundredths * stage->checks[c].weight / totalWeight;
        parts[c] = (long)floor(exact);
        remainders[c] = exact - parts[c];
        given += parts[c];
    }
    /* Largest remainders first get the hundredths that rounding down left over. */
    while (totalWeight > 0 && given < hundredths) {
        int best = 0;
        for (int c = 1; c < stage->checkCount; c++)
            if (remainders[c] > remainders[best])
                best = c;
        parts[best]++;
        remainders[best] = -1;
        given++;
    }
    long scored = 0;
    for (int c = 0; c < stage->checkCount; c++) {
        CheckResult *check = &stage->checks[c];
        long part = parts[c];
        long earned = check->skipped || check->total == 0 ? 0
                    : check->passed ? part
                                    : (long)floor((double)part * check->passedCases / check->total);
        check->maxScore = part / 100.0;
        check->score = earned / 100.0;
        scored += earned;
    }
    stage->maxScore = hundredths / 100.0;
    stage->score = scored / 100.0;
    free(remainders);
    free(parts);
}

static void applyDependencies(StageResult *stage, Arena *arena)
{
    for (int c = 0; c < stage->checkCount; c++) {
        CheckResult *check = &stage->checks[c];
        const char *needs = check->check->dependsOn;
        for (int d = 0; needs && d < stage->checkCount; d++) {
            CheckResult *other = &stage->checks[d];
            if (strcmp(other->check->id, needs) == 0 && !other->passed && !check->skipped) {
                check->skipped = 1;
                check->passed = 0;
                check->message = arenaPrintf(arena, "not checked: it needs \"%s\", which failed",
                                             other->check->name);
                check->studentMessage = check->message;
                check->hint = NULL;
            }
        }
    }
}

static SubmissionStatus decideStatus(const GradeResult *result)
{
    int submitted = 0, broken = 0, timeouts = 0, crashes = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        FileOutcome outcome = result->build.files[f].outcome;
        submitted += outcome == FILE_COMPILED || outcome == FILE_FAILED || outcome == FILE_REFUSED;
        broken += outcome == FILE_FAILED || outcome == FILE_REFUSED;
    }
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        timeouts += result->runs[f].timeouts;
        crashes += result->runs[f].crashes;
    }
    if (!submitted)
        return STATUS_NO_FILES;
    if (broken)
        return STATUS_COMPILE_ERROR;
    if (timeouts)
        return STATUS_TIMEOUT;
    return crashes ? STATUS_CRASHED : STATUS_GRADED;
}

/* TRUE when the stage is graded: every stage, or the one --stage asked for. */
static int stageAsked(const GradeOptions *options, int stage)
{
    return options->onlyStage < 0 || options->onlyStage == stage;
}

/*
 * Whether a function's cases run: those of the stage asked for, and in the
 * self-check (where a stage runs on the student's own earlier functions) the
 * functions that stage leans on, so that "fix X first" rests on X's own checks
 * rather than on X not having been run.
 */
static int functionNeeded(const GradeOptions *options, FunctionId function)
{
    if (stageAsked(options, STUDENT_FUNCTIONS[function].stage))
        return 1;
    for (int f = 0; !options->isolated && f < FUNCTION_COUNT; f++)
        if ((int)STUDENT_FUNCTIONS[f].stage == options->onlyStage && functionLeansOn((FunctionId)f, function))
            return 1;
    return 0;
}

/* Makes a check's result that of a check not run: skipped, no marks, no verdict of its own. */
static void markNotAsked(CheckResult *check)
{
    const Check *definition = check->check;
    memset(check, 0, sizeof *check);
    check->check = definition;
    check->skipped = check->notAsked = 1;
    check->total = definition->caseCount;
    check->message = check->studentMessage = "not run: only another stage was asked for (--stage)";
}

/* Takes the judged checks of the function's stage; returns whether every check of the function passed. */
static FunctionVerdict verdictOf(const StageResult *stage, FunctionId function)
{
    int any = 0;
    for (int c = 0; c < stage->checkCount; c++)
        if (stage->checks[c].check->function == function) {
            if (!stage->checks[c].passed)
                return FUNCTION_FAILED;
            any = 1;
        }
    return any ? FUNCTION_PASSED : FUNCTION_NOT_RUN;
}

/*
 * In the grader, where each function ran against the reference's others:
 * the functions on call cycles with each other run once more together
 * (together.h), and each that never ends there loses its checks.
 */
static int runCyclesOnTheirOwn(const GradeOptions *options, const CheckSet *set, GradeResult *result,
                               double secondsLeft, Arena *arena, char *error, size_t errorSize)
{
    TogetherVerdict together;
    if (!options->isolated || !options->probeDir || findCallCycles(&result->build, set, &together, arena) == 0)
        return 0;
    for (int f = 0; f < FUNCTION_COUNT; f++)
        together.onCycle[f] &= functionNeeded(options, (FunctionId)f) &&
                               stageGraded(result, STUDENT_FUNCTIONS[f].stage);
    char probe[PATH_LIMIT];
    joinPath(probe, sizeof probe, options->probeDir, TOGETHER_PROBE_NAME);
    if (runCyclesTogether(probe, &result->build, set, options->caseSeconds > 0 ? options->caseSeconds : 0.5,
                          secondsLeft, &together, result->output, arena, error, errorSize) != 0)
        return -1;
    for (int s = 0; s < STAGE_COUNT; s++)
        for (int c = 0; c < result->stages[s].checkCount; c++) {
            CheckResult *check = &result->stages[s].checks[c];
            FunctionId function = check->check->function;
            const char *hint = together.hint[function];
            if (!hint || check->notAsked)
                continue;
            check->passed = 0;
            check->passedCases = 0;
            check->hint = hint;
            check->message = check->studentMessage =
                arenaPrintf(arena, "not marked: with your own functions together, %s %s\nhint: %s",
                            STUDENT_FUNCTIONS[function].name,
                            together.endless[function] ? "never returned" : "returned a wrong answer", hint);
        }
    return 0;
}

int gradeSubmission(const char *dir, const CheckSet *set, const GradeOptions *options, uint64_t seed,
                    GradeResult *result, Arena *arena, char *error, size_t errorSize)
{
    memset(result, 0, sizeof *result);
    result->submission = dir;
    result->seed = seed;
    result->onlyStage = options->onlyStage;
    result->parts = options->parts ? options->parts : PART_1;
    double start = monotonicSeconds();
    if (buildSubmission(dir, &options->build, &result->build, error, errorSize) != 0)
        return -1;
    result->buildSeconds = monotonicSeconds() - start;
    int runningStage = -1;
    double stageDeadline = 0;
    StageClock clocks[STAGE_COUNT];
    memset(clocks, 0, sizeof clocks);

    for (int s = 0; s < STAGE_COUNT; s++) {
        StageResult *stage = &result->stages[s];
        stage->checks = arenaAlloc(arena, sizeof(CheckResult) * (size_t)(set->count + 1));
        for (int c = 0; c < set->count && stageGraded(result, s); c++)
            if ((int)STUDENT_FUNCTIONS[set->checks[c].function].stage == s)
                stage->checks[stage->checkCount++].check = &set->checks[c];
    }
    const Check **checks = arenaAlloc(arena, sizeof(Check *) * (size_t)(set->count + 1));
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        StageId stageId = STUDENT_FUNCTIONS[f].stage;
        StageResult *stage = &result->stages[stageId];
        int count = 0, total = 0;
        for (int c = 0; c < stage->checkCount; c++)
            if ((int)stage->checks[c].check->function == f) {
                checks[count++] = stage->checks[c].check;
                total += stage->checks[c].check->caseCount;
            }
        if (count == 0)
            continue;
        int needed = functionNeeded(options, (FunctionId)f);
        /* A stage's functions are consecutive: its budget starts with its first. */
        if (needed && (int)stageId != runningStage) {
            runningStage = (int)stageId;
            clocks[stageId].budget = stageBudget(set, stageId);
            stageDeadline = monotonicSeconds() + STAGE_WALL_FACTOR * clocks[stageId].budget;
        }
        int later = 0;
        for (int g = f + 1; g < FUNCTION_COUNT && STUDENT_FUNCTIONS[g].stage == stageId; g++)
            later += hasChecks(set, g);
        CaseOutcome *outcomes = arenaAlloc(arena, sizeof(CaseOutcome) * (size_t)(total + 1));
        if (needed && runFunction(options, (FunctionId)f, checks, count, outcomes, result, &clocks[stageId],
                                  later * FUNCTION_SECONDS, stageDeadline - STAGE_WALL_FACTOR * later * FUNCTION_SECONDS,
                                  arena, error, errorSize) != 0)
            return -1;
        for (int c = 0, at = 0; c < stage->checkCount; c++) {
            CheckResult *check = &stage->checks[c];
            if ((int)check->check->function != f)
                continue;
            if (needed)
                judgeCheck(check->check, outcomes + at, check, arena);
            else
                markNotAsked(check);
            at += check->check->caseCount;
        }
    }
    /* What the stages left of their budgets, which the calls together may spend. */
    double secondsLeft = 0;
    for (int s = 0; s < STAGE_COUNT; s++)
        if (stageGraded(result, s) && stageAsked(options, s))
            secondsLeft += stageBudget(set, (StageId)s) - clocks[s].spent;
    if (runCyclesOnTheirOwn(options, set, result, secondsLeft, arena, error, errorSize) != 0)
        return -1;
    for (int s = 0; s < STAGE_COUNT; s++)
        applyDependencies(&result->stages[s], arena);
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        StageId stageId = STUDENT_FUNCTIONS[f].stage;
        StageResult *stage = &result->stages[stageId];
        result->verdicts[f] = functionNeeded(options, (FunctionId)f) ? verdictOf(stage, (FunctionId)f)
                                                                      : FUNCTION_NOT_RUN;
        /* A function run only for the stage asked for keeps its verdict, not its marks or its report. */
        for (int c = 0; !stageAsked(options, stageId) && c < stage->checkCount; c++)
            if (stage->checks[c].check->function == (FunctionId)f)
                markNotAsked(&stage->checks[c]);
    }
    for (int s = 0; s < STAGE_COUNT; s++) {
        StageResult *stage = &result->stages[s];
        if (!stageGraded(result, s))
            continue;
        shareMarks(options->scheme, stage, stageAsked(options, s) ? options->scheme->stageMarks[s] : 0);
        stage->passed = stage->checkCount > 0;
        for (int c = 0; c < stage->checkCount; c++)
            stage->passed &= stage->checks[c].passed;
        result->score += stage->score;
        result->maxScore += stage->maxScore;
    }
    result->score = roundMarks(result->score);
    result->maxScore = roundMarks(result->maxScore);
    result->status = decideStatus(result);
    result->totalSeconds = monotonicSeconds() - start;
    result->runSeconds = result->totalSeconds - result->buildSeconds;
    return 0;
}

void freeGradeResult(GradeResult *result)
{
    for (int f = 0; f < FUNCTION_COUNT; f++)
        captureFree(&result->output[f]);
    freeBuild(&result->build);
}

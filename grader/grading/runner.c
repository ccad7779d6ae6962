/*
 * runner.c - probes started, fed and watched; see runner.h for the rules.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "grading/runner.h"
#include "core/limits.h"
#include "core/text_buffer.h"
#include "core/memory.h"
#include "core/paths.h"

typedef struct {
    const RunOptions *options;
    FunctionId function;
    const ProbeCase **cases;    /* all cases, flattened */
    const int *checkOfCase;
    int count;
    CaseOutcome *outcomes;
    Capture *output;
    RunSummary *summary;
    Arena *arena;
    Child *current;             /* the probe running now, whose processor time counts as it goes */
    char requestPath[PATH_LIMIT];
} Run;

/* Writes the request file: the header, then every case (the probe skips those before firstCase). */
static int writeRequest(Run *run, int firstCase, char *error, size_t errorSize)
{
    FILE *file = fopen(run->requestPath, "wb");
    if (!file) {
        formatText(error, errorSize, "cannot write %s: %s", run->requestPath, strerror(errno));
        return -1;
    }
    ProbeRequestHeader header = {PROBE_MAGIC, PROBE_VERSION, (uint32_t)run->function, (uint32_t)run->count,
                                 (uint32_t)firstCase};
    int ok = writeProbeRequest(file, &header, run->cases, run->count) == 0;
    if (fclose(file) != 0 || !ok) {
        formatText(error, errorSize, "cannot write %s", run->requestPath);
        return -1;
    }
    return 0;
}

static int startProbe(Run *run, int firstCase, Child *child, char *error, size_t errorSize)
{
    if (writeRequest(run, firstCase, error, errorSize) != 0)
        return -1;
    int request = open(run->requestPath, O_RDONLY | O_CLOEXEC);
    if (request < 0) {
        formatText(error, errorSize, "cannot read %s: %s", run->requestPath, strerror(errno));
        return -1;
    }
    char *argv[16];
    int argc = 0;
    argv[argc++] = "probe";
    for (int i = 0; i < run->options->libraryCount && argc < 15; i++)
        argv[argc++] = (char *)run->options->libraries[i];
    argv[argc] = NULL;
    SpawnSpec spec;
    memset(&spec, 0, sizeof spec);
    spec.path = run->options->probePath;
    spec.argv = argv;
    spec.workDir = run->options->workDir;
    spec.stdinFd = request;
    spec.outputFd = -1;
    spec.wantResultPipe = 1;
    spec.limits.cpuSeconds = PROBE_CPU_SECONDS;
    spec.limits.memoryBytes = PROBE_MEMORY_BYTES;
    spec.limits.fileBytes = PROBE_FILE_BYTES;
    spec.limits.openFiles = PROBE_OPEN_FILES;
    spec.confinement = CONFINE_PROBE;
    int started = spawnChild(&spec, child, error, errorSize);
    close(request);
    return started;
}

/* Seconds of processor time left to this function in its stage's budget (0 once it is spent). */
static double stageCpuLeft(const Run *run)
{
    const StageClock *clock = run->options->clock;
    double running = run->current ? childCpuSeconds(run->current) : 0;
    double left = clock->budget - run->options->reserveSeconds - clock->spent - (running > 0 ? running : 0);
    return left > 0 ? left : 0;
}

/* Seconds left on the clock's backstop (0 once it has passed). */
static double stageWallLeft(const Run *run)
{
    double left = run->options->deadline - monotonicSeconds();
    return left > 0 ? left : 0;
}

/* Whether the stage's time is up, by its processor time or by the backstop. */
static int stageSpent(const Run *run)
{
    return stageCpuLeft(run) <= 0 || stageWallLeft(run) <= 0;
}

/* Ends the current probe and adds the processor time it used to its stage's. */
static void endProbe(Run *run, Child *child)
{
    killChild(child);
    if (run->current != child)
        return; /* ended already: its time is counted */
    double used = childCpuSeconds(child);
    if (used > 0)
        run->options->clock->spent += used;
    run->current = NULL;
}

static const char *stageSpentNote(const Run *run)
{
    return arenaPrintf(run->arena, "not run: the function used up its time in the stage's %.1f s (an earlier case "
                                   "was slow or endless)", run->options->stageSeconds);
}

/* Tells what became of a probe that stopped answering. */
static const char *describeEnd(Run *run, Child *child, ReadOutcome outcome)
{
    if (outcome == READ_TIMEOUT) {
        endProbe(run, child);
        if (stageSpent(run))
            return arenaPrintf(run->arena, "no answer before its time in the stage's %.1f s was up (an endless "
                                           "loop, or flooding output?)", run->options->stageSeconds);
        return arenaPrintf(run->arena, "no answer within %.1f s of processor time (an endless loop?)",
                           run->options->caseSeconds);
    }
    int timedOut;
    waitForChild(child, monotonicSeconds() + REAP_SECONDS, run->output, &timedOut);
    char how[160];
    describeWaitStatus(child->status, how, sizeof how);
    if (WIFEXITED(child->status))
        return arenaPrintf(run->arena, "the program ended during the call (%s): does the code call exit()?", how);
    return arenaPrintf(run->arena, "the program crashed: %s", how);
}

static void markRest(Run *run, int from, int onlyCheck, CaseStatus status, const char *note)
{
    for (int i = from; i < run->count; i++) {
        if (onlyCheck >= 0 && run->checkOfCase[i] != onlyCheck)
            break;
        run->outcomes[i].status = status;
        run->outcomes[i].note = note;
    }
}

/* The first case after `index` that belongs to a later check. */
static int nextCheckStart(const Run *run, int index)
{
    int check = run->checkOfCase[index];
    while (index < run->count && run->checkOfCase[index] == check)
        index++;
    return index;
}

/*
 * Reads one record. Returns 1 for a good record of the expected kind and case,
 * 0 when the probe stopped (outcome says how), -1 for a corrupt channel.
 */
static int readRecord(Run *run, Child *child, RecordKind kind, int caseIndex, void *payload, size_t size,
                      double cpuSeconds, ReadOutcome *outcome)
{
    RecordHeader header;
    /* No more processor time than the stage has left; a starved child gets up to ten times that on the
       clock, but never past the backstop. */
    double cpuLeft = stageCpuLeft(run);
    if (cpuSeconds > cpuLeft)
        cpuSeconds = cpuLeft > 0.01 ? cpuLeft : 0.01;
    double wallCap = CASE_WALL_FACTOR * cpuSeconds < stageWallLeft(run) ? CASE_WALL_FACTOR * cpuSeconds
                                                                       : stageWallLeft(run);
    double deadline = monotonicSeconds() + wallCap;
    *outcome = readFromChildWithinCpu(child, &header, sizeof header, cpuSeconds, wallCap, run->output);
    if (*outcome != READ_OK)
        return 0;
    if (header.magic != PROBE_MAGIC || header.kind != (uint32_t)kind || header.length != size ||
        (kind == RECORD_RESULT && header.caseIndex != (uint32_t)caseIndex)) {
        if (header.magic == PROBE_MAGIC && header.kind == RECORD_LOAD_FAILED && kind == RECORD_READY &&
            header.length <= PROBE_MESSAGE_LIMIT) {
            char message[PROBE_MESSAGE_LIMIT + 1] = {0};
            if (readFromChild(child, message, header.length, deadline, run->output) == READ_OK) {
                /* From the child, so only printable ASCII is kept; the work folder is left out. */
                for (char *c = message; *c; c++)
                    if (*c < 0x20 || *c > 0x7e)
                        *c = '?';
                char *folder = strstr(message, run->options->workDir);
                size_t skip = strlen(run->options->workDir) + 1;
                if (folder)
                    memmove(folder, folder + skip, strlen(folder + skip) + 1);
                formatText(run->summary->loadFailure, sizeof run->summary->loadFailure, "%s", message);
            }
            return -2;
        }
        return -1;
    }
    *outcome = size ? readFromChild(child, payload, size, deadline, run->output) : READ_OK;
    return *outcome == READ_OK ? 1 : 0;
}

/* Runs one probe from case `first` until it finishes or stops; returns the next case to run, or -1. */
static int runProbeFrom(Run *run, int first, char *error, size_t errorSize)
{
    if (stageSpent(run)) {
        markRest(run, first, -1, CASE_NOT_RUN, stageSpentNote(run));
        return -1;
    }
    Child child;
    if (startProbe(run, first, &child, error, errorSize) != 0)
        return -2;
    run->current = &child;
    ReadOutcome outcome;
    int got = readRecord(run, &child, RECORD_READY, 0, NULL, 0, PROBE_START_SECONDS, &outcome);
    if (got != 1) {
        const char *note = got == -2 ? arenaPrintf(run->arena, "not run: %s", run->summary->loadFailure)
                         : got == 0 ? arenaPrintf(run->arena, "not run: the code could not be started (%s)",
                                                  describeEnd(run, &child, outcome))
                                    : "not run: the probe's channel was corrupted while loading";
        endProbe(run, &child);
        if (got != -2)
            formatText(run->summary->loadFailure, sizeof run->summary->loadFailure, "%s", note + 9);
        markRest(run, first, -1, CASE_NOT_RUN, note);
        return -1;
    }
    size_t extraSize = resultExtraBytes(run->function);
    size_t payloadSize = sizeof(ProbeResult) + extraSize;
    char *payload = allocate(payloadSize);

    int next = -1;
    for (int i = first; i < run->count; i++) {
        if (stageSpent(run)) {
            markRest(run, i, -1, CASE_NOT_RUN, stageSpentNote(run));
            break;
        }
        got = readRecord(run, &child, RECORD_RESULT, i, payload, payloadSize, run->options->caseSeconds, &outcome);
        if (got == 1) {
            CaseOutcome *case_ = &run->outcomes[i];
            case_->status = CASE_ANSWERED;
            memcpy(&case_->result, payload, sizeof(ProbeResult));
            if (extraSize) {
                case_->extra = arenaAlloc(run->arena, extraSize);
                memcpy(case_->extra, payload + sizeof(ProbeResult), extraSize);
            }
            continue;
        }
        run->outcomes[i].status = got == 0 && outcome == READ_TIMEOUT ? CASE_TIMED_OUT : CASE_CRASHED;
        run->outcomes[i].note = got < 0 ? "the result channel was corrupted: the code wrote to the grader's "
                                          "file descriptor 3"
                                        : describeEnd(run, &child, outcome);
        next = i + 1;
        break;
    }
    free(payload);
    endProbe(run, &child);
    return next;
}

int runFunctionCases(const RunOptions *options, FunctionId function, const Check *const *checks, int checkCount,
                     CaseOutcome *outcomes, Capture *output, RunSummary *summary, Arena *arena, char *error,
                     size_t errorSize)
{
    Run run;
    memset(&run, 0, sizeof run);
    memset(summary, 0, sizeof *summary);
    run.options = options;
    run.function = function;
    run.outcomes = outcomes;
    run.output = output;
    run.summary = summary;
    run.arena = arena;
    for (int c = 0; c < checkCount; c++)
        run.count += checks[c]->caseCount;
    run.cases = arenaAlloc(arena, sizeof *run.cases * (size_t)(run.count + 1));
    int *checkOfCase = arenaAlloc(arena, sizeof(int) * (size_t)(run.count + 1));
    run.checkOfCase = checkOfCase;
    for (int c = 0, at = 0; c < checkCount; c++)
        for (int i = 0; i < checks[c]->caseCount; i++, at++) {
            run.cases[at] = &checks[c]->cases[i].input;
            checkOfCase[at] = c;
        }
    formatPath(run.requestPath, sizeof run.requestPath, "%s/request-%s.bin", options->workDir,
               STUDENT_FUNCTIONS[function].name);
    double started = monotonicSeconds();
    int crashesInCheck = 0, lastCheck = -1, timedOutChecks = 0;
    int next = run.count ? 0 : -1;
    while (next >= 0 && next < run.count) {
        int result = runProbeFrom(&run, next, error, errorSize);
        if (result == -2)
            return -1;
        if (result < 0)
            break;
        summary->restarts++;
        int failed = result - 1, check = run.checkOfCase[failed];
        if (check != lastCheck)
            crashesInCheck = 0, lastCheck = check;
        if (outcomes[failed].status == CASE_TIMED_OUT) {
            summary->timeouts++;
            /* A hang costs its check; two hangs cost the function: waiting is what makes hostile code slow. */
            if (++timedOutChecks >= options->timeoutsPerFunction) {
                markRest(&run, result, -1, CASE_NOT_RUN, "not run: the function hung on earlier cases");
                break;
            }
            markRest(&run, result, check, CASE_NOT_RUN, "not run: the function hung on an earlier case of this check");
            result = nextCheckStart(&run, failed);
        } else {
            summary->crashes++;
            if (++crashesInCheck >= options->crashesPerCheck) {
                markRest(&run, result, check, CASE_NOT_RUN, "not run: the function crashed on earlier cases of this check");
                result = nextCheckStart(&run, failed);
            }
        }
        next = result;
    }
    unlink(run.requestPath);
    summary->seconds = monotonicSeconds() - started;
    return 0;
}

/*
 * together.c - the call graph of a student's objects, its cycles, and the
 * calls that show whether they end (together.h).
 */
#include <stdlib.h>
#include <string.h>
#include "core/limits.h"
#include "core/memory.h"
#include "core/paths.h"
#include "core/text_buffer.h"
#include "grading/together.h"

/* References read from one object at most: a file of the kit's size has a few hundred. A file with more, or
   one that looks functions up by name (dlsym), has every graded function it defines run together with the
   others and judged, whatever its calls. */
#define CALLS_PER_FILE (1 << 18)

/* The graph: a node per name (a static function's name is qualified by its file); node n's edges lead to
   edgeTo[firstEdge[n]] .. edgeTo[firstEdge[n + 1] - 1]. */
typedef struct {
    char **names;     /* sorted, distinct */
    int nodeCount;
    int *firstEdge;   /* nodeCount + 1 of them */
    int *edgeTo;
    int edgeCount;
} CallGraph;

static int compareNames(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static int nodeOf(const CallGraph *graph, const char *name)
{
    char *const *found = bsearch(&name, graph->names, (size_t)graph->nodeCount, sizeof *graph->names, compareNames);
    return found ? (int)(found - graph->names) : -1;
}

/* "linalg.c:helper" for a static function, the name itself for a global one. */
static char *qualified(Arena *arena, StudentFileId file, const char *name, int local)
{
    return local ? arenaPrintf(arena, "%s:%s", STUDENT_FILE_NAMES[file], name) : arenaStrdup(arena, name);
}

/* TRUE when the code looks functions up by name at run time, which no relocation shows. */
static int looksFunctionsUp(const CallList *calls)
{
    static const char *const LOOKUPS[] = {"dlsym", "dlvsym", "dlopen", "dlmopen", "__libc_dlsym"};
    for (size_t i = 0; i < calls->count; i++)
        for (size_t k = 0; k < sizeof LOOKUPS / sizeof LOOKUPS[0]; k++)
            if (!calls->calls[i].toLocal && strcmp(calls->calls[i].to, LOOKUPS[k]) == 0)
                return 1;
    return 0;
}

/* Reads every compiled file's references into *graph; sets untold[file] for a file with more than it reads. */
static void readCallGraph(const Build *build, CallGraph *graph, int *untold, Arena *arena)
{
    CallList lists[STUDENT_FILE_COUNT];
    size_t total = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        lists[f].calls = NULL;
        lists[f].count = 0;
        char base[32], path[PATH_LIMIT], error[300];
        formatText(base, sizeof base, "%.*s.o", (int)(strlen(STUDENT_FILE_NAMES[f]) - 2), STUDENT_FILE_NAMES[f]);
        if (build->files[f].outcome != FILE_COMPILED || joinPath(path, sizeof path, build->workDir, base) < 0)
            continue;
        /* An object that cannot be read shows no cycle: its functions are marked as they are alone. */
        if (readObjectCalls(path, CALLS_PER_FILE, &lists[f], error, sizeof error) == 0)
            total += lists[f].count;
        untold[f] = lists[f].truncated || looksFunctionsUp(&lists[f]);
    }
    char **names = arenaAlloc(arena, sizeof(char *) * (2 * total + FUNCTION_COUNT + 1));
    char **from = arenaAlloc(arena, sizeof(char *) * (total + 1));
    char **to = arenaAlloc(arena, sizeof(char *) * (total + 1));
    int count = 0, edges = 0;
    for (int g = 0; g < FUNCTION_COUNT; g++)
        names[count++] = (char *)STUDENT_FUNCTIONS[g].name;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        for (size_t i = 0; i < lists[f].count; i++) {
            const ObjectCall *call = &lists[f].calls[i];
            from[edges] = names[count++] = qualified(arena, (StudentFileId)f, call->from, call->fromLocal);
            to[edges++] = names[count++] = qualified(arena, (StudentFileId)f, call->to, call->toLocal);
        }
    qsort(names, (size_t)count, sizeof *names, compareNames);
    int distinct = 0;
    for (int i = 0; i < count; i++)
        if (distinct == 0 || strcmp(names[distinct - 1], names[i]) != 0)
            names[distinct++] = names[i];
    graph->names = names;
    graph->nodeCount = distinct;
    /* Each node's edges together: counted, then placed (a counting sort by the node they leave). */
    int *start = arenaAlloc(arena, sizeof(int) * (size_t)(edges + 1));
    int *end = arenaAlloc(arena, sizeof(int) * (size_t)(edges + 1));
    graph->firstEdge = arenaAlloc(arena, sizeof(int) * (size_t)(distinct + 2));
    memset(graph->firstEdge, 0, sizeof(int) * (size_t)(distinct + 2));
    for (int e = 0; e < edges; e++) {
        start[e] = nodeOf(graph, from[e]);
        end[e] = nodeOf(graph, to[e]);
        graph->firstEdge[start[e] + 1]++;
    }
    for (int n = 0; n < distinct; n++)
        graph->firstEdge[n + 1] += graph->firstEdge[n];
    int *placed = arenaAlloc(arena, sizeof(int) * (size_t)(distinct + 1));
    memcpy(placed, graph->firstEdge, sizeof(int) * (size_t)distinct);
    graph->edgeTo = arenaAlloc(arena, sizeof(int) * (size_t)(edges + 1));
    graph->edgeCount = edges;
    for (int e = 0; e < edges; e++)
        graph->edgeTo[placed[start[e]]++] = end[e];
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        freeCallList(&lists[f]);
}

/* Marks in reached every node a path of one edge or more leads to from start (a breadth-first walk). */
static void markReached(const CallGraph *graph, int start, char *reached)
{
    memset(reached, 0, (size_t)graph->nodeCount);
    int *queue = allocate(sizeof(int) * (size_t)(graph->nodeCount + 1));
    int head = 0, tail = 0;
    queue[tail++] = start;
    while (head < tail) {
        int node = queue[head++];
        for (int e = graph->firstEdge[node]; e < graph->firstEdge[node + 1]; e++)
            if (!reached[graph->edgeTo[e]]) {
                reached[graph->edgeTo[e]] = 1;
                queue[tail++] = graph->edgeTo[e];
            }
    }
    free(queue);
}

static int hasChecks(const CheckSet *set, int function)
{
    for (int c = 0; c < set->count; c++)
        if ((int)set->checks[c].function == function && set->checks[c].caseCount > 0)
            return 1;
    return 0;
}

/* "A and B call each other", "A, B and C call one another". */
static const char *cycleWords(Arena *arena, FunctionId function, const int *partner)
{
    Text text = {0};
    int others = 0;
    for (int g = 0; g < FUNCTION_COUNT; g++)
        others += partner[g];
    textAppend(&text, STUDENT_FUNCTIONS[function].name);
    for (int g = 0, said = 0; g < FUNCTION_COUNT; g++)
        if (partner[g])
            textPrintf(&text, "%s%s", ++said == others ? " and " : ", ", STUDENT_FUNCTIONS[g].name);
    textPrintf(&text, others == 1 ? " call each other" : " call one another");
    const char *words = arenaStrdup(arena, text.data);
    textFree(&text);
    return words;
}

int findCallCycles(const Build *build, const CheckSet *set, TogetherVerdict *verdict, Arena *arena)
{
    memset(verdict, 0, sizeof *verdict);
    CallGraph graph;
    int untold[STUDENT_FILE_COUNT] = {0};
    readCallGraph(build, &graph, untold, arena);
    char *reached[FUNCTION_COUNT];
    int node[FUNCTION_COUNT];
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        node[f] = nodeOf(&graph, STUDENT_FUNCTIONS[f].name);
        reached[f] = arenaAlloc(arena, (size_t)graph.nodeCount + 1);
        markReached(&graph, node[f], reached[f]);
    }
    int found = 0;
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        int partner[FUNCTION_COUNT] = {0}, any = 0;
        for (int g = 0; g < FUNCTION_COUNT; g++)
            any |= partner[g] = g != f && reached[f][node[g]] && reached[g][node[f]];
        int untoldFile = untold[STUDENT_FUNCTIONS[f].file];
        if ((!any && !untoldFile) || build->functionProblem[f][0] || !hasChecks(set, f))
            continue;
        verdict->onCycle[f] = 1;
        if (!any) {
            verdict->hint[f] = arenaPrintf(arena, "%s looks functions up by name, or makes more calls than the "
                                                  "grader follows (%d), so %s ran with your own versions of "
                                                  "everything it calls, and there it never ended or ended wrong",
                                           STUDENT_FILE_NAMES[STUDENT_FUNCTIONS[f].file], CALLS_PER_FILE,
                                           STUDENT_FUNCTIONS[f].name);
            found++;
            continue;
        }
        for (int g = 0; g < FUNCTION_COUNT; g++)
            verdict->partners[f] |= (unsigned long)partner[g] << g;
        verdict->hint[f] = arenaPrintf(arena, "%s: each was right only against the reference's others, and with "
                                              "your own versions together the calls never end (endless recursion "
                                              "overflows the stack, or it hangs) or end wrong; each must do its "
                                              "own work", cycleWords(arena, (FunctionId)f, partner));
        found++;
    }
    return found;
}

/* The first case of the function's first check, as a check of its own. */
static Check firstCaseOf(const CheckSet *set, FunctionId function)
{
    Check only;
    memset(&only, 0, sizeof only);
    for (int c = 0; c < set->count; c++)
        if (set->checks[c].function == function && set->checks[c].caseCount > 0) {
            only = set->checks[c];
            only.caseCount = 1;
            break;
        }
    return only;
}

/* TRUE when the answer is one the case accepts. */
static int answerRight(const Check *check, const CaseOutcome *outcome, Arena *arena)
{
    const TestCase *test = &check->cases[0];
    double *values = arenaAlloc(arena, sizeof(double) * (size_t)aspectSize(check->aspect));
    observe(check->aspect, &test->input, &test->expect, &outcome->result, outcome->extra, values);
    return answerAccepted(&test->expect, check->aspect, values);
}

int runCyclesTogether(const char *probePath, const Build *build, const CheckSet *set, double caseSeconds,
                      double secondsLeft, TogetherVerdict *verdict, Capture *outputs, Arena *arena, char *error,
                      size_t errorSize)
{
    const char *libraries[STUDENT_FILE_COUNT];
    RunOptions run;
    memset(&run, 0, sizeof run);
    run.probePath = probePath;
    run.libraryCount = buildLibraries(build, libraries, STUDENT_FILE_COUNT);
    run.libraries = libraries;
    run.workDir = build->workDir;
    run.caseSeconds = caseSeconds;
    double seconds = secondsLeft < TOGETHER_SECONDS ? secondsLeft : TOGETHER_SECONDS;
    StageClock clock = {seconds > 0 ? seconds : 0, 0};
    run.clock = &clock;
    run.deadline = monotonicSeconds() + STAGE_WALL_FACTOR * clock.budget;
    run.stageSeconds = clock.budget;
    run.crashesPerCheck = 1;
    run.timeoutsPerFunction = 1;
    int spent[FUNCTION_COUNT] = {0};
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        if (!verdict->onCycle[f])
            continue;
        Check only = firstCaseOf(set, (FunctionId)f);
        const Check *checks[1] = {&only};
        CaseOutcome outcome;
        RunSummary summary;
        memset(&outcome, 0, sizeof outcome);
        if (runFunctionCases(&run, (FunctionId)f, checks, 1, &outcome, &outputs[f], &summary, arena, error,
                             errorSize) != 0)
            return -1;
        verdict->endless[f] = outcome.status == CASE_CRASHED || outcome.status == CASE_TIMED_OUT;
        spent[f] = outcome.status == CASE_NOT_RUN && !summary.loadFailure[0];
        if (outcome.status == CASE_ANSWERED && !answerRight(&only, &outcome, arena))
            verdict->wrong[f] = 1;
    }
    /* One left unrun because the time was used up (by its partners, or by the stages' hangs) is not shown to
       end: it counts as endless. */
    for (int f = 0; f < FUNCTION_COUNT; f++)
        verdict->endless[f] |= spent[f];
    for (int f = 0; f < FUNCTION_COUNT; f++)
        if (!verdict->endless[f] && !verdict->wrong[f])
            verdict->hint[f] = NULL;
    return 0;
}

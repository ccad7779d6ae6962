/*
 * programming.c - the CodeRunner bank: one question for every student
 * function of kit_api.def, one category for every stage.
 *
 * A question's tests are the grader's own cases: the shown examples from
 * the student kit's public set (already in the kit), the hidden tests from
 * the seed's hidden set, a few of each check's. Every test carries its
 * case's accepted answers and known mistakes, as the grader's generators
 * and oracle made them, into the judge (judge.inc), so that the
 * question accepts exactly what the grader accepts, with the grader's hints.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "checks/generate.h"
#include "grading/pixels.h"
#include "quiz/extract.h"
#include "quiz/quiz.h"
#include "quiz/support.h"
#include "quiz/xml.h"

#define MAX_SHOWN 3          /* examples a question shows */
#define HIDDEN_PER_CHECK 3   /* hidden tests from each check */
#define HIDDEN_PER_BIG_CHECK 2 /* from a check whose answers are whole rays[] or columns */
/* A known mistake of rays[] is recognised on every RAY_SAMPLE-th ray (and the last): hints need no more. */
#define RAY_SAMPLE 16
/* CodeRunner's combinator separator (its c_function prototype's). */
#define SEPARATOR "#<ab@17943918#@>#"

static int isBigAspect(Aspect aspect)
{
    return aspect == ASPECT_RAYS || aspect == ASPECT_WALL_COLUMN || aspect == ASPECT_TEXTURED_COLUMN;
}

/* Writes a float as a C literal that reads back as the same float. */
static void appendFloat(Text *out, float value)
{
    if (isnan(value)) {
        textAppend(out, "NAN");
        return;
    }
    if (isinf(value)) {
        textAppend(out, value > 0 ? "(float)HUGE_VAL" : "-(float)HUGE_VAL");
        return;
    }
    char digits[48];
    snprintf(digits, sizeof digits, "%.9g", value);
    textAppend(out, digits);
    textAppend(out, strpbrk(digits, ".e") ? "f" : ".0f");
}

/*
 * Writes an interval's bound, rounded outward in its twelfth digit (never
 * inward), so that the question accepts every value the grader accepts and
 * nothing more than a few parts in 10^12 beyond.
 */
static void appendBound(Text *out, double value, int upper)
{
    if (isnan(value)) {
        textAppend(out, "NAN"); /* a known mistake that no value can match, as in the grader */
        return;
    }
    if (isinf(value)) {
        textAppend(out, value > 0 ? "HUGE_VAL" : "-HUGE_VAL");
        return;
    }
    char digits[48];
    double nudged = value;
    for (int tries = 0; tries < 3; tries++) {
        snprintf(digits, sizeof digits, "%.12g", nudged);
        double back = strtod(digits, NULL);
        if (upper ? back >= value : back <= value) {
            textAppend(out, digits);
            return;
        }
        nudged += (upper ? 1 : -1) * (fabs(nudged) * 1e-12 + 1e-300);
    }
    snprintf(digits, sizeof digits, "%.17g", value);
    textAppend(out, digits);
}

/* Writes an answer's intervals as runs (count, low, high); mistakes of rays[] only on the sampled rays. */
static int appendRuns(Text *out, const Interval *intervals, int size, int sampleRays)
{
    int runs = 0;
    Interval free = {-INFINITY, INFINITY};
    for (int at = 0; at < size;) {
        Interval here = sampleRays && (at / 2) % RAY_SAMPLE != 0 && at / 2 != VIEWPLANE_LENGTH - 1 ? free
                                                                                                    : intervals[at];
        int count = 1;
        while (at + count < size) {
            int next = at + count;
            Interval there = sampleRays && (next / 2) % RAY_SAMPLE != 0 && next / 2 != VIEWPLANE_LENGTH - 1
                                 ? free : intervals[next];
            if (there.low != here.low || there.high != here.high)
                break;
            count++;
        }
        textPrintf(out, "%s%d, ", runs % 4 == 0 ? "\n    " : "", count);
        appendBound(out, here.low, 0);
        textAppend(out, ", ");
        appendBound(out, here.high, 1);
        textAppend(out, ", ");
        runs++;
        at += count;
    }
    return runs;
}

/* The focus a shown test's expected answer is described at: a column's middle wall row, else the first. */
static int describedFocus(Aspect aspect, const ProbeCase *input)
{
    if (aspect != ASPECT_WALL_COLUMN && aspect != ASPECT_TEXTURED_COLUMN)
        return 0;
    double middle = input->draw.top + input->draw.length / 2;
    int y = middle < 0 ? 0 : middle >= WINDOW_HEIGHT ? WINDOW_HEIGHT - 1 : (int)middle;
    return COLUMN_ROW_VALUE(y);
}

/* What the test prints when the answer is right: for a shown test, the input and expected answer too. */
static void appendPassOutput(Text *out, const Check *check, const TestCase *test, int shown)
{
    if (shown) {
        char expected[2048];
        describeExpected(check->aspect, test->expect.answers[0], describedFocus(check->aspect, &test->input),
                         expected, sizeof expected);
        textPrintf(out, "input: %s\nexpected: %s\n", test->description ? test->description : "", expected);
    }
    textAppend(out, "right\n");
}

/* The test's extra data: its expectation, for the judge. */
static void appendExpectation(Text *out, const Check *check, const TestCase *test, int shown)
{
    const Expectation *e = &test->expect;
    int size = aspectSize(check->aspect);
    int runs[MAX_ACCEPTED + MAX_MISTAKES];
    for (int a = 0; a < e->accepted; a++) {
        textPrintf(out, "static const double ANSWER_%d[] = {", a);
        runs[a] = appendRuns(out, e->answers[a], size, 0);
        textAppend(out, "\n};\n");
    }
    for (int m = 0; m < e->mistakeCount; m++) {
        textPrintf(out, "static const double MISTAKE_%d[] = {", m);
        runs[MAX_ACCEPTED + m] = appendRuns(out, e->mistakes[m].values, size, check->aspect == ASPECT_RAYS);
        textAppend(out, "\n};\n");
    }
    textAppend(out, "static const QuizAnswer ANSWERS[] = {");
    for (int a = 0; a < e->accepted; a++)
        textPrintf(out, "%s{%d, ANSWER_%d}", a ? ", " : "", runs[a], a);
    textAppend(out, "};\n");
    if (e->mistakeCount) {
        textAppend(out, "static const QuizMistake MISTAKES[] = {\n");
        for (int m = 0; m < e->mistakeCount; m++) {
            textAppend(out, "    {");
            appendCString(out, e->mistakes[m].hint ? e->mistakes[m].hint : "");
            textPrintf(out, ", {%d, MISTAKE_%d}},\n", runs[MAX_ACCEPTED + m], m);
        }
        textAppend(out, "};\n");
    }
    int drawing = check->aspect == ASPECT_WALL_COLUMN || check->aspect == ASPECT_TEXTURED_COLUMN;
    if (drawing) {
        textAppend(out, "static const Uint32 PALETTE[] = {");
        for (int i = 0; i < CANVAS_PALETTE_SIZE; i++)
            textPrintf(out, "%s0x%08Xu, ", i % 6 == 0 ? "\n    " : "", test->expect.palette[i]);
        textAppend(out, "\n};\n");
    }
    char expected[2048];
    describeExpected(check->aspect, e->answers[0], describedFocus(check->aspect, &test->input), expected,
                     sizeof expected);
    double unset[2] = {NAN, NAN};
    const char *unsetHint = unsetGlobalHint(check->aspect, unset, 0);
    textPrintf(out, "static const QuizExpect EXPECTED = {%d, %d, %d,\n    ", (int)check->aspect, size, shown);
    appendCString(out, test->description ? test->description : "");
    textAppend(out, ",\n    ");
    appendCString(out, expected);
    textAppend(out, ",\n    ");
    if (check->hint)
        appendCString(out, check->hint);
    else
        textAppend(out, "NULL");
    textAppend(out, ",\n    ");
    if (unsetHint)
        appendCString(out, unsetHint);
    else
        textAppend(out, "NULL");
    textPrintf(out, ",\n    %d, ANSWERS, %d, %s, %s};\n", e->accepted, e->mistakeCount,
               e->mistakeCount ? "MISTAKES" : "NULL", drawing ? "PALETTE" : "NULL");
}

static void appendVectorField(Text *out, const char *name, Vector3f v)
{
    textPrintf(out, "%s = quizVector(", name);
    appendFloat(out, v.x);
    textAppend(out, ", ");
    appendFloat(out, v.y);
    textAppend(out, ", ");
    appendFloat(out, v.z);
    textAppend(out, ");\n");
}

static void appendMatrixField(Text *out, const char *name, const Matrix3f m)
{
    textPrintf(out, "quizSetMatrix(%s", name);
    for (int k = 0; k < 9; k++) {
        textAppend(out, ", ");
        appendFloat(out, m[k / 3][k % 3]);
    }
    textAppend(out, ");\n");
}

/* The map as rows of text for quizSetMap: R G B W walls, P the start, '.' open. */
static void appendMapText(Text *out, const short grid[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS])
{
    textAppend(out, "\"");
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int cell = grid[row][col];
            textPrintf(out, "%c", cell == PLAYER_START_CELL ? 'P' : cell >= 1 && cell <= 4 ? "RGBW"[cell - 1] : '.');
        }
        textAppend(out, row + 1 < WORLD_GRID_ROWS ? "/" : "\"");
    }
}

static void appendRayType(Text *out, RayType type)
{
    if (type == HORIZONTAL || type == VERTICAL)
        textAppend(out, type == HORIZONTAL ? "HORIZONTAL" : "VERTICAL");
    else
        textPrintf(out, "(RayType)%d", (int)type);
}

/* The test's code: the case as the changes it makes to the start state, then the judge's call. */
static void appendCaseCode(Text *out, const TestCase *test, const ProbeCase *base)
{
    const ProbeCase *c = &test->input;
    Text comment = {0};
    textAppend(&comment, test->description ? test->description : "");
    for (char *star; (star = strstr(comment.data ? comment.data : "", "*/")) != NULL;)
        star[1] = '|';
    textPrintf(out, "/* %s */\nQuizCase c = QUIZ_START;\n", comment.data ? comment.data : "");
    textFree(&comment);
#define VECTOR_FIELD(field)                                                                                  \
    if (memcmp(&c->field, &base->field, sizeof c->field) != 0)                                               \
        appendVectorField(out, "c." #field, c->field);
#define MATRIX_FIELD(field)                                                                                  \
    if (memcmp(c->field, base->field, sizeof c->field) != 0)                                                 \
        appendMatrixField(out, "c." #field, c->field);
    VECTOR_FIELD(playerPos)
    VECTOR_FIELD(playerDir)
    VECTOR_FIELD(viewplaneDir)
    if (c->distFromViewplane != base->distFromViewplane) {
        textAppend(out, "c.distFromViewplane = ");
        appendFloat(out, c->distFromViewplane);
        textAppend(out, ";\n");
    }
    MATRIX_FIELD(clockwiseRotation)
    MATRIX_FIELD(counterClockwiseRotation)
    if (memcmp(c->grid, base->grid, sizeof c->grid) != 0) {
        textAppend(out, "quizSetMap(&c, ");
        appendMapText(out, c->grid);
        textAppend(out, ");\n");
    }
    VECTOR_FIELD(v1)
    VECTOR_FIELD(v2)
    if (c->s != base->s) {
        textAppend(out, "c.s = ");
        appendFloat(out, c->s);
        textAppend(out, ";\n");
    }
    MATRIX_FIELD(m)
    VECTOR_FIELD(ray.vec)
    if (c->ray.intersectionType != base->ray.intersectionType) {
        textAppend(out, "c.ray.intersectionType = ");
        appendRayType(out, c->ray.intersectionType);
        textAppend(out, ";\n");
    }
#undef VECTOR_FIELD
#undef MATRIX_FIELD
    if (c->repeat)
        textPrintf(out, "c.repeat = %d;\n", (int)c->repeat);
    const DrawCase *d = &c->draw, *b = &base->draw;
    if (d->x != b->x || d->top != b->top || d->length != b->length || d->color != b->color ||
        d->illumination != b->illumination || d->textureCol != b->textureCol || d->split != b->split) {
        textPrintf(out, "quizSetColumn(&c, %d, ", (int)d->x);
        appendFloat(out, d->top);
        textAppend(out, ", ");
        appendFloat(out, d->length);
        textPrintf(out, ", 0x%08Xu, ", d->color);
        appendFloat(out, d->illumination);
        textPrintf(out, ", %d, %d);\n", (int)d->textureCol, (int)d->split);
    }
    textAppend(out, "quizJudge(&c, &EXPECTED);");
}

static void appendTestcase(Text *out, const Check *check, const TestCase *test, int shown, const ProbeCase *base)
{
    Text code = {0}, extra = {0}, expected = {0};
    appendCaseCode(&code, test, base);
    appendExpectation(&extra, check, test, shown);
    appendPassOutput(&expected, check, test, shown);
    textPrintf(out, "      <testcase testtype=\"0\" useasexample=\"%d\" hiderestiffail=\"0\" mark=\"1.0000000\" >\n",
               shown);
    appendTextElement(out, "        ", "testcode", code.data);
    appendTextElement(out, "        ", "stdin", "");
    appendTextElement(out, "        ", "expected", expected.data);
    appendTextElement(out, "        ", "extra", extra.data);
    appendTextElement(out, "        ", "display", shown ? "SHOW" : "HIDE");
    textAppend(out, "      </testcase>\n");
    textFree(&code);
    textFree(&extra);
    textFree(&expected);
}

/* The start state every test's case changes: the grader's base case. */
static void appendStartCase(Text *out, const ProbeCase *base)
{
    textAppend(out, "\n/* The state every test starts from; each test's code changes what its case changes. */\n"
                    "QuizCase quizStartCase(void)\n{\n    QuizCase c;\n    memset(&c, 0, sizeof c);\n");
#define VECTOR_FIELD(field) textAppend(out, "    "), appendVectorField(out, "c." #field, base->field);
#define MATRIX_FIELD(field) textAppend(out, "    "), appendMatrixField(out, "c." #field, base->field);
    VECTOR_FIELD(playerPos)
    VECTOR_FIELD(playerDir)
    VECTOR_FIELD(viewplaneDir)
    textAppend(out, "    c.distFromViewplane = ");
    appendFloat(out, base->distFromViewplane);
    textAppend(out, ";\n");
    MATRIX_FIELD(clockwiseRotation)
    MATRIX_FIELD(counterClockwiseRotation)
    MATRIX_FIELD(m)
    VECTOR_FIELD(v1)
    VECTOR_FIELD(v2)
    VECTOR_FIELD(ray.vec)
#undef VECTOR_FIELD
#undef MATRIX_FIELD
    textAppend(out, "    c.ray.intersectionType = ");
    appendRayType(out, base->ray.intersectionType);
    textAppend(out, ";\n    quizSetMap(&c, ");
    appendMapText(out, base->grid);
    textAppend(out, ");\n    return c;\n}\n#define QUIZ_START quizStartCase()\n");
}

/* Around the student's answer: its prints go to the judge's quizDiscard functions. */
#define QUIZ_DISCARD_PRINTS                                                                                  \
    "#define printf(...) quizDiscard(__VA_ARGS__)\n#define fprintf(stream, ...) quizDiscardTo(stream, __VA_ARGS__)\n" \
    "#define puts(text) quizDiscard(text)\n#define putchar(c) quizDiscardCharacter(c)\n"                      \
    "#define fputs(text, stream) quizDiscardTo(stream, text)\n#define fputc(c, stream) quizDiscardCharacterTo(c, stream)\n" \
    "#define putc(c, stream) quizDiscardCharacterTo(c, stream)\n"                                              \
    "#define fwrite(bytes, size, count, stream) quizDiscardBytes(bytes, size, count, stream)\n"
#define QUIZ_RESTORE_PRINTS "#undef printf\n#undef fprintf\n#undef puts\n#undef putchar\n#undef fputs\n#undef fputc\n#undef putc\n#undef fwrite\n"

static void appendTemplate(Text *out, const KitSources *kit, FunctionId function, const ProbeCase *base)
{
    Text c = {0};
    textAppend(&c, "#include <stdio.h>\n#include <stdlib.h>\n#include <ctype.h>\n#include <string.h>\n"
                   "#include <stdbool.h>\n#include <math.h>\n#define SEPARATOR \"" SEPARATOR "\"\n");
    appendQuestionSupport(&c, kit, function);
    appendStartCase(&c, base);
    textAppend(&c, "\n/* ---- Your answer (its own prints are discarded: judge.inc) ---- */\n" QUIZ_DISCARD_PRINTS
                   "{{ STUDENT_ANSWER }}\n" QUIZ_RESTORE_PRINTS "\nint main(void)\n{\n"
                   "{% for TEST in TESTCASES %}\n    {\n{{ TEST.extra }}\n{{ TEST.testcode }};\n    }\n"
                   "{% if not loop.last %}\n    printf(\"%s\\n\", SEPARATOR);\n{% endif %}\n{% endfor %}\n"
                   "    return 0;\n}\n");
    appendTextElement(out, "    ", "template", c.data);
    textFree(&c);
}

static void appendQuestionText(Text *out, const KitSources *kit, FunctionId function)
{
    const StudentFunction *f = &STUDENT_FUNCTIONS[function];
    Text comment = {0};
    appendCommentAbove(&comment, kit->skeleton[f->file], f->name);
    textPrintf(out, "<p><b>%s</b> (%s). Write this function:</p>\n<pre>", STAGES[f->stage].title,
               STUDENT_FILE_NAMES[f->file]);
    appendEscapedHtml(out, f->signature);
    textAppend(out, "</pre>\n<p>");
    appendEscapedHtml(out, comment.data ? comment.data : "");
    textAppend(out, "</p>\n<p>The question brings the rest of the kit with it: its headers (Vector3f, Matrix3f, Ray, "
                    "RayType, WALL_SIZE, TEXTURE_SIZE, VIEWPLANE_LENGTH, WINDOW_WIDTH, WINDOW_HEIGHT, FOV, PI, "
                    "MAKE_NONZERO, HOMOGENEOUS_V3, RGBtoABGR, XY_TO_SCREEN_INDEX and the rest), its globals "
                    "(playerPos, playerDir, viewplaneDir, distFromViewplane, the rotation matrices, rays[], "
                    "WORLD_GRID, screenBuffer), the provided functions (");
    appendProvidedNames(out);
    textAppend(out, ") and every other student function, written correctly:");
    for (int other = 0, first = 1; other < FUNCTION_COUNT; other++)
        if (other != (int)function)
            textPrintf(out, "%s %s", first ? "" : ",", STUDENT_FUNCTIONS[other].name), first = 0;
    textAppend(out, ". Call any of them, but define none of them again and write no <code>main</code>; "
                    "your own helper functions are welcome. <code>M_PI</code> is not standard C: use PI. What your "
                    "function prints is discarded.</p>\n"
                    "<p>Each test calls your function as the ray caster would and accepts what the course's grader "
                    "accepts, with its tolerance for float arithmetic. A failing example says what came back and, "
                    "for a known mistake, gives a hint.</p>\n");
    textFree(&comment);
}

/* The checks of one function, in the set's order. */
static int checksOf(const CheckSet *set, FunctionId function, const Check **checks, int capacity)
{
    int count = 0;
    for (int i = 0; i < set->count && count < capacity; i++)
        if (set->checks[i].function == function)
            checks[count++] = &set->checks[i];
    return count;
}

static void appendQuestion(Text *out, const KitSources *kit, FunctionId function, const CheckSet *shownSet,
                           const CheckSet *hiddenSet, const ProbeCase *base)
{
    const StudentFunction *f = &STUDENT_FUNCTIONS[function];
    Text html = {0}, code = {0};
    appendQuestionText(&html, kit, function);
    appendQuestionStart(out, "coderunner", f->name, html.data, 1, 0);
    textFree(&html);
    textAppend(out, "    <coderunnertype>c_function</coderunnertype>\n    <prototypetype>0</prototypetype>\n"
                    "    <allornothing>1</allornothing>\n    <penaltyregime>10, 20, ...</penaltyregime>\n"
                    "    <precheck>2</precheck>\n    <hidecheck>0</hidecheck>\n    <showsource>0</showsource>\n"
                    "    <answerboxlines>24</answerboxlines>\n    <answerboxcolumns>100</answerboxcolumns>\n");
    if (appendStub(&code, kit, function) != 0 || appendReferenceAnswer(&html, kit, function) != 0) {
        fprintf(stderr, "moodle: internal error: no %s in skeleton/ or reference/\n", f->name);
        abort();
    }
    appendTextElement(out, "    ", "answerpreload", code.data);
    appendTextElement(out, "    ", "globalextra", "");
    textAppend(out, "    <useace>1</useace>\n    <resultcolumns></resultcolumns>\n");
    appendTemplate(out, kit, function, base);
    textAppend(out, "    <iscombinatortemplate>1</iscombinatortemplate>\n"
                    "    <allowmultiplestdins>0</allowmultiplestdins>\n");
    appendTextElement(out, "    ", "answer", html.data);
    textFree(&code);
    textFree(&html);
    textAppend(out, "    <validateonsave>1</validateonsave>\n"
                    "    <testsplitterre><![CDATA[|" SEPARATOR "\\n|ms]]></testsplitterre>\n"
                    "    <language>C</language>\n    <acelang>c</acelang>\n    <sandbox></sandbox>\n"
                    "    <grader>EqualityGrader</grader>\n    <cputimelimitsecs>2</cputimelimitsecs>\n"
                    "    <memlimitmb></memlimitmb>\n"
                    "    <sandboxparams><![CDATA[{\"linkargs\": [\"-lm\"]}]]></sandboxparams>\n"
                    "    <templateparams></templateparams>\n    <hoisttemplateparams>0</hoisttemplateparams>\n"
                    "    <extractcodefromjson>1</extractcodefromjson>\n"
                    "    <templateparamslang>None</templateparamslang>\n"
                    "    <templateparamsevalpertry>0</templateparamsevalpertry>\n"
                    "    <templateparamsevald></templateparamsevald>\n    <twigall>0</twigall>\n"
                    "    <uiplugin>ace</uiplugin>\n    <uiparameters></uiparameters>\n"
                    "    <attachments>0</attachments>\n    <attachmentsrequired>0</attachmentsrequired>\n"
                    "    <maxfilesize>10240</maxfilesize>\n    <filenamesregex></filenamesregex>\n"
                    "    <filenamesexplain></filenamesexplain>\n    <displayfeedback>1</displayfeedback>\n"
                    "    <giveupallowed>0</giveupallowed>\n    <prototypeextra></prototypeextra>\n"
                    "    <testcases>\n");
    const Check *checks[32];
    int shownChecks = checksOf(shownSet, function, checks, 32);
    for (int i = 0; i < shownChecks && i < MAX_SHOWN; i++)
        appendTestcase(out, checks[i], &checks[i]->cases[0], 1, base);
    int hiddenChecks = checksOf(hiddenSet, function, checks, 32);
    for (int i = 0; i < hiddenChecks; i++) {
        int take = isBigAspect(checks[i]->aspect) ? HIDDEN_PER_BIG_CHECK : HIDDEN_PER_CHECK;
        for (int k = 0; k < checks[i]->caseCount && k < take; k++)
            appendTestcase(out, checks[i], &checks[i]->cases[k], 0, base);
    }
    textAppend(out, "    </testcases>\n  </question>\n");
}

void appendProgrammingBank(Text *out, const KitSources *kit, uint64_t seed)
{
    Arena arena = {0};
    CheckSet shown, hidden;
    initCheckSet(&shown, &arena);
    initCheckSet(&hidden, &arena);
    generateChecks(&shown, seed, 1, PARTS_ALL);
    generateChecks(&hidden, seed, 0, PARTS_ALL);
    ProbeCase base;
    baseCase(&base);
    textAppend(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n");
    for (int stage = 0; stage < STAGE_COUNT; stage++) {
        char path[256];
        snprintf(path, sizeof path, "%s/%s", PROGRAMMING_CATEGORY, STAGES[stage].title);
        appendCategory(out, path);
        for (int f = 0; f < FUNCTION_COUNT; f++)
            if ((int)STUDENT_FUNCTIONS[f].stage == stage)
                appendQuestion(out, kit, (FunctionId)f, &shown, &hidden, &base);
    }
    textAppend(out, "</quiz>\n");
    arenaFree(&arena);
}

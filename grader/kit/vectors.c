/*
 * vectors.c - writing and reading the public vectors (format in vectors.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "kit/vectors.h"

#define VECTORS_LIMIT (64u << 20)

/* The case's fields in a fixed order; the same list serves writing and reading. */
static int inputFields(ProbeCase *input, float **fields)
{
    int n = 0;
    Vector3f *vectors[] = {&input->playerPos, &input->playerDir, &input->viewplaneDir, &input->v1, &input->v2,
                           &input->ray.vec};
    for (int v = 0; v < 6; v++) {
        fields[n++] = &vectors[v]->x;
        fields[n++] = &vectors[v]->y;
        fields[n++] = &vectors[v]->z;
    }
    fields[n++] = &input->distFromViewplane;
    fields[n++] = &input->s;
    for (int i = 0; i < 9; i++) {
        fields[n++] = &input->clockwiseRotation[i / 3][i % 3];
        fields[n++] = &input->counterClockwiseRotation[i / 3][i % 3];
        fields[n++] = &input->m[i / 3][i % 3];
    }
    return n; /* 18 + 2 + 27 = 47; the ray's type and repeat are written apart */
}

/* The drawing functions' case, on a line of its own: x top length color illumination textureCol split, then the
   palette its pixels are read against (the grader's side of the case: it is kept in the expectation). */
static void writeDrawCase(Text *out, const DrawCase *draw, const uint32_t *palette)
{
    textPrintf(out, "draw %d %a %a %u %a %d %d", (int)draw->x, (double)draw->top, (double)draw->length,
               (unsigned)draw->color, (double)draw->illumination, (int)draw->textureCol, (int)draw->split);
    for (int i = 0; i < CANVAS_PALETTE_SIZE; i++)
        textPrintf(out, " %u", (unsigned)palette[i]);
    textAppend(out, "\n");
}

static int readDrawCase(char *text, DrawCase *draw, uint32_t *palette)
{
    double numbers[7 + CANVAS_PALETTE_SIZE];
    int n = 0;
    for (char *token = strtok(text, " "); token; token = strtok(NULL, " "), n++) {
        char *end;
        double value = strtod(token, &end);
        if (*end || n >= 7 + CANVAS_PALETTE_SIZE)
            return -1;
        numbers[n] = value;
    }
    if (n != 7 + CANVAS_PALETTE_SIZE)
        return -1;
    draw->x = (int32_t)numbers[0];
    draw->top = (float)numbers[1];
    draw->length = (float)numbers[2];
    draw->color = (uint32_t)numbers[3];
    draw->illumination = (float)numbers[4];
    draw->textureCol = (int32_t)numbers[5];
    draw->split = (int32_t)numbers[6];
    for (int i = 0; i < CANVAS_PALETTE_SIZE; i++)
        palette[i] = (uint32_t)numbers[7 + i];
    return 0;
}

static void writeIntervals(Text *out, const char *key, const Interval *intervals, int count)
{
    textAppend(out, key);
    double half = 0;
    for (int i = 0; i < count; i++) {
        Interval interval = intervals[i];
        if (isinf(interval.low) && isinf(interval.high)) {
            textAppend(out, " any");
        } else if (isinf(interval.high)) {
            textPrintf(out, " ge=%.17g", interval.low);
        } else if (fabs(interval.low) > 1e6 || fabs(interval.high) > 1e6) {
            /* Large ends (a pixel's code, a height that only needs to be finite) as they are: a midpoint
               printed to ten digits would move them. */
            textPrintf(out, " in=%.17g:%.17g", interval.low, interval.high);
        } else {
            double width = (interval.high - interval.low) / 2;
            if (width != half) {
                half = width;
                textPrintf(out, " t=%.6g", half);
            }
            textPrintf(out, half == 0 ? " %.17g" : " %.10g", interval.low + width);
        }
    }
    textAppend(out, "\n");
}

void formatPublicVectors(const CheckSet *set, Text *out)
{
    textAppend(out, "raycaster-public-vectors 1\n");
    for (int c = 0; c < set->count; c++) {
        const Check *check = &set->checks[c];
        int size = aspectSize(check->aspect);
        textPrintf(out, "check %s\nname %s\nfunction %s\naspect %s\nweight %.17g\ndepends %s\nhint %s\ncases %d\n",
                   check->id, check->name, STUDENT_FUNCTIONS[check->function].name, aspectName(check->aspect),
                   check->weight, check->dependsOn ? check->dependsOn : "-", check->hint ? check->hint : "-",
                   check->caseCount);
        for (int i = 0; i < check->caseCount; i++) {
            TestCase test = check->cases[i];
            float *fields[64];
            int count = inputFields(&test.input, fields);
            textPrintf(out, "case\ndescribe %s\ninput", test.description ? test.description : "");
            for (int f = 0; f < count; f++)
                textPrintf(out, " %a", (double)*fields[f]);
            textPrintf(out, " %d %d\ngrid", (int)test.input.ray.intersectionType, (int)test.input.repeat);
            for (int r = 0; r < WORLD_GRID_ROWS; r++)
                for (int k = 0; k < WORLD_GRID_COLUMNS; k++)
                    textPrintf(out, " %d", test.input.grid[r][k]);
            textAppend(out, "\n");
            if (isDrawingFunction(check->function))
                writeDrawCase(out, &test.input.draw, test.expect.palette);
            for (int a = 0; a < test.expect.accepted; a++)
                writeIntervals(out, "answer", test.expect.answers[a], size);
            for (int m = 0; m < test.expect.mistakeCount; m++) {
                textPrintf(out, "mistake %s\n", test.expect.mistakes[m].hint);
                writeIntervals(out, "values", test.expect.mistakes[m].values, size);
            }
            if (test.expect.hangHint)
                textPrintf(out, "hang %s\n", test.expect.hangHint);
            textAppend(out, "end\n");
        }
    }
}

typedef struct {
    const char *path;
    char *cursor;
    int line;
    char *error;
    size_t errorSize;
    Arena *arena;
} Reader;

static int refuse(Reader *reader, const char *message)
{
    formatText(reader->error, reader->errorSize, "%s:%d: %s", reader->path, reader->line, message);
    return -1;
}

/* Takes the next line; if it starts with key and a space (or is key alone), returns the rest. */
static char *expectLine(Reader *reader, const char *key)
{
    if (!reader->cursor || !*reader->cursor)
        return NULL;
    char *line = reader->cursor, *end = strchr(line, '\n');
    if (end) {
        *end = '\0';
        reader->cursor = end + 1;
    } else {
        reader->cursor = line + strlen(line);
    }
    reader->line++;
    size_t length = strlen(key);
    if (strncmp(line, key, length) != 0 || (line[length] != ' ' && line[length] != '\0'))
        return NULL;
    return line[length] ? line + length + 1 : line + length;
}

static int peekIs(const Reader *reader, const char *key)
{
    size_t length = strlen(key);
    return reader->cursor && strncmp(reader->cursor, key, length) == 0 &&
           (reader->cursor[length] == ' ' || reader->cursor[length] == '\n');
}

static int readIntervals(Reader *reader, char *text, Interval *intervals, int count)
{
    double half = 0;
    int n = 0;
    for (char *token = strtok(text, " "); token; token = strtok(NULL, " ")) {
        char *end;
        if (strcmp(token, "any") == 0) {
            if (n < count)
                intervals[n].low = -INFINITY, intervals[n].high = INFINITY;
            n++;
            continue;
        }
        if (strncmp(token, "in=", 3) == 0) {
            double low = strtod(token + 3, &end), high = *end == ':' ? strtod(end + 1, &end) : NAN;
            if (*end || !(low <= high))
                return refuse(reader, "'in=' takes LOW:HIGH");
            if (n < count)
                intervals[n].low = low, intervals[n].high = high;
            n++;
            continue;
        }
        int isHalf = strncmp(token, "t=", 2) == 0, isFloor = strncmp(token, "ge=", 3) == 0;
        double value = strtod(token + (isHalf ? 2 : isFloor ? 3 : 0), &end);
        if (*end)
            return refuse(reader, "a number was expected");
        if (isHalf) {
            half = value;
        } else {
            if (n < count) {
                intervals[n].low = isFloor ? value : value - half;
                intervals[n].high = isFloor ? INFINITY : value + half;
            }
            n++;
        }
    }
    return n == count ? 0 : refuse(reader, "the wrong number of values for the check's aspect");
}

static char *duplicate(Reader *reader, const char *text)
{
    return strcmp(text, "-") == 0 ? NULL : arenaStrdup(reader->arena, text);
}

static int readCase(Reader *reader, const Check *check, TestCase *test)
{
    char *text;
    int size = aspectSize(check->aspect);
    if (!expectLine(reader, "case"))
        return refuse(reader, "expected 'case'");
    if (!(text = expectLine(reader, "describe")))
        return refuse(reader, "expected 'describe'");
    test->description = arenaStrdup(reader->arena, text);
    if (!(text = expectLine(reader, "input")))
        return refuse(reader, "expected 'input'");
    float *fields[64];
    int count = inputFields(&test->input, fields), n = 0;
    for (char *token = strtok(text, " "); token; token = strtok(NULL, " "), n++) {
        char *end;
        double value = strtod(token, &end);
        if (*end)
            return refuse(reader, "a number was expected in 'input'");
        if (n < count)
            *fields[n] = (float)value;
        else if (n == count)
            test->input.ray.intersectionType = (RayType)(int)value;
        else if (n == count + 1)
            test->input.repeat = (int32_t)value;
    }
    if (n != count + 2)
        return refuse(reader, "'input' holds the wrong number of values");
    if (!(text = expectLine(reader, "grid")))
        return refuse(reader, "expected 'grid'");
    n = 0;
    for (char *token = strtok(text, " "); token; token = strtok(NULL, " "), n++)
        if (n < WORLD_GRID_ROWS * WORLD_GRID_COLUMNS)
            test->input.grid[n / WORLD_GRID_COLUMNS][n % WORLD_GRID_COLUMNS] = (short)atoi(token);
    if (n != WORLD_GRID_ROWS * WORLD_GRID_COLUMNS)
        return refuse(reader, "'grid' holds the wrong number of cells");
    if (peekIs(reader, "draw") && readDrawCase(expectLine(reader, "draw"), &test->input.draw, test->expect.palette) != 0)
        return refuse(reader, "'draw' holds the wrong values");
    while (peekIs(reader, "answer") || peekIs(reader, "mistake")) {
        int isAnswer = peekIs(reader, "answer");
        const char *hint = NULL;
        if (!isAnswer) {
            hint = arenaStrdup(reader->arena, expectLine(reader, "mistake"));
            if (!peekIs(reader, "values"))
                return refuse(reader, "a 'mistake' must be followed by its 'values'");
        }
        text = expectLine(reader, isAnswer ? "answer" : "values");
        Interval *intervals = newIntervals(reader->arena, size);
        if (readIntervals(reader, text, intervals, size) != 0)
            return -1;
        if (isAnswer)
            addAccepted(&test->expect, intervals);
        else
            addMistake(&test->expect, intervals, hint);
    }
    if (peekIs(reader, "hang"))
        test->expect.hangHint = arenaStrdup(reader->arena, expectLine(reader, "hang"));
    if (!expectLine(reader, "end"))
        return refuse(reader, "expected 'answer', 'mistake', 'hang' or 'end'");
    return test->expect.accepted ? 0 : refuse(reader, "a case needs at least one answer");
}

static int readCheck(Reader *reader, Check *check)
{
    char *text;
    static const char *const keys[] = {"name", "function", "aspect", "weight", "depends", "hint", "cases"};
    char *values[7];
    for (int k = 0; k < 7; k++) {
        if (!(values[k] = expectLine(reader, keys[k]))) {
            char message[64];
            formatText(message, sizeof message, "expected '%s'", keys[k]);
            return refuse(reader, message);
        }
        values[k] = arenaStrdup(reader->arena, values[k]);
    }
    check->name = values[0];
    int function = findStudentFunction(values[1]), aspect = aspectFromName(values[2]);
    if (function < 0)
        return refuse(reader, "unknown function");
    if (aspect < 0)
        return refuse(reader, "unknown aspect");
    check->function = (FunctionId)function;
    check->aspect = (Aspect)aspect;
    char *end;
    check->weight = strtod(values[3], &end);
    check->dependsOn = duplicate(reader, values[4]);
    check->hint = duplicate(reader, values[5]);
    check->caseCount = (int)strtol(values[6], &end, 10);
    if (*end || check->caseCount < 1 || check->caseCount > 100000)
        return refuse(reader, "'cases' must be a count from 1");
    check->cases = arenaAlloc(reader->arena, sizeof(TestCase) * (size_t)check->caseCount);
    for (int i = 0; i < check->caseCount; i++)
        if (readCase(reader, check, &check->cases[i]) != 0)
            return -1;
    (void)text;
    return 0;
}

int readPublicVectors(const char *path, CheckSet *set, char *error, size_t errorSize)
{
    size_t length;
    char *data = readWholeFile(path, VECTORS_LIMIT, &length);
    if (!data) {
        formatText(error, errorSize, "%s: cannot read the public checks: %s", path,
                   errno ? strerror(errno) : "too large");
        return -1;
    }
    /* The strings live in the arena; the file's own buffer goes once read. */
    char *copy = arenaAlloc(set->arena, length + 1);
    memcpy(copy, data, length + 1);
    free(data);
    Reader reader = {path, copy, 0, error, errorSize, set->arena};
    if (memchr(copy, '\0', length) || !expectLine(&reader, "raycaster-public-vectors 1"))
        return refuse(&reader, "not a file of public checks (version 1)");
    char *id;
    while (*reader.cursor) {
        if (!(id = expectLine(&reader, "check")))
            return refuse(&reader, "expected 'check'");
        Check *check = addCheck(set);
        check->visibility = CASES_PUBLIC; /* the file is the public vectors */
        check->id = arenaStrdup(set->arena, id);
        if (readCheck(&reader, check) != 0)
            return -1;
    }
    return set->count ? 0 : refuse(&reader, "no checks");
}

/*
 * judge.inc - the judge inside every programming question of the Moodle bank.
 *
 * This file is C, but not part of any build (so it is not named .c): the quiz writer
 * (grader/quiz) pastes it into each CodeRunner question's template, after
 * the kit's headers, globals and provided code and before the student's
 * answer, so that it runs on Jobe, compiled with Jobe's own command
 * (gcc -Wall -Werror -std=c99): strict C99, no POSIX, no static function
 * that a question might leave unused. The writer defines before it:
 *   QUIZ_VALUES              the most numbers any aspect observes
 *   QUIZ_ASPECT_...          the grader's aspect numbers (core/expect.h)
 *   QUIZ_SHOWN_GUARD_ROWS, QUIZ_GUARD_ROWS, QUIZ_SENTINEL, QUIZ_PALETTE_SIZE
 *                            the grader's canvas (probe/canvas.h)
 *   QUIZ_CALL(c, r)          the call of the function under test
 *   canvasTexel(row, col)    the test texture's texel, the grader's own
 * and each test's extra data holds its expectation, made by the grader's
 * own check generators and oracle: the accepted answers and known mistakes
 * as runs of intervals, so that a question accepts what the grader accepts.
 * A test prints "right", or what came and the hint for the mistake it
 * matches; shown tests also print the input and the expected answer.
 */

typedef struct {
    Vector3f playerPos, playerDir, viewplaneDir;
    float distFromViewplane;
    Matrix3f clockwiseRotation, counterClockwiseRotation;
    short grid[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];
    Vector3f v1, v2;          /* vector arguments (rayVec, rayStart) */
    float s;                  /* the scalar argument */
    Matrix3f m;               /* the matrix argument */
    Ray ray;                  /* the ray argument */
    int repeat;               /* how many calls (rotatePlayer's full turn); 0 means 1 */
    int x;                    /* the drawing functions' arguments */
    float top, length;
    Uint32 color;
    float illumination;
    int textureCol;
    int split;                /* column x holds CEILING_COLOR above this row, FLOOR_COLOR from it down */
} QuizCase;

typedef struct {
    Vector3f playerPos, playerDir, viewplaneDir;
    float distFromViewplane;
    Matrix3f clockwiseRotation, counterClockwiseRotation;
    Vector3f v2;              /* matrixVectorMultiply's *v after the call */
    Matrix3f m;               /* the matrix argument after the call */
    Vector3f vec;             /* a returned vector */
    float scalar;             /* a returned number */
    Ray ray;                  /* a returned ray */
} QuizResult;

/* An answer: runs of (how many values, low, high), value by value. */
typedef struct {
    int runCount;
    const double *runs;
} QuizAnswer;

typedef struct {
    const char *hint;
    QuizAnswer values;
} QuizMistake;

typedef struct {
    int aspect, size;         /* what is observed, and how many numbers */
    int shown;                /* an example: print the input and the expected answer */
    const char *input, *expected, *checkHint, *unsetHint;
    int answerCount;
    const QuizAnswer *answers;
    int mistakeCount;
    const QuizMistake *mistakes;
    const Uint32 *palette;    /* a drawing case's colours (grading/pixels.h) */
} QuizExpect;

#define QUIZ_CANVAS_ROWS (WINDOW_HEIGHT + 2 * QUIZ_GUARD_ROWS)
#define QUIZ_COLUMN_HEADER 3

Uint32 quizCanvas[QUIZ_CANVAS_ROWS * WINDOW_WIDTH];
/* The test texture with one row of padding either side that repeats its edge rows. */
Uint32 quizTexture[(TEXTURE_SIZE + 2) * TEXTURE_SIZE];
double quizValues[QUIZ_VALUES];

/* Takes three numbers; returns the vector. */
Vector3f quizVector(float x, float y, float z)
{
    Vector3f v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

/* Changes a matrix to the nine numbers, row by row. */
void quizSetMatrix(Matrix3f m, float a, float b, float c, float d, float e, float f, float g, float h, float i)
{
    float all[9];
    int k;
    all[0] = a, all[1] = b, all[2] = c, all[3] = d, all[4] = e, all[5] = f, all[6] = g, all[7] = h, all[8] = i;
    for (k = 0; k < 9; k++)
        m[k / 3][k % 3] = all[k];
}

/* Changes the case's map to the rows of text: R G B W walls (1 to 4), P the start (-1), '.' open; '/' ends a row. */
void quizSetMap(QuizCase *c, const char *rows)
{
    int row = 0, col = 0;
    for (; *rows && row < WORLD_GRID_ROWS; rows++) {
        if (*rows == '/') {
            row++, col = 0;
            continue;
        }
        if (*rows == ' ' || col >= WORLD_GRID_COLUMNS)
            continue;
        c->grid[row][col++] = (short)(*rows == 'R' ? 1 : *rows == 'G' ? 2 : *rows == 'B' ? 3 : *rows == 'W' ? 4
                                      : *rows == 'P' ? -1 : 0);
    }
}

/* Changes the case's drawing arguments. */
void quizSetColumn(QuizCase *c, int x, float top, float length, Uint32 color, float illumination, int textureCol,
               int split)
{
    c->x = x, c->top = top, c->length = length, c->color = color;
    c->illumination = illumination, c->textureCol = textureCol, c->split = split;
}

/* Takes a case; changes the globals to its state, and the canvas and rays[] to what the grader's probe starts
   a call from (every pixel the sentinel but column x; rays NaN). */
void quizSetState(const QuizCase *c)
{
    int n, y, row, col;
    playerPos = c->playerPos;
    playerDir = c->playerDir;
    viewplaneDir = c->viewplaneDir;
    distFromViewplane = c->distFromViewplane;
    memcpy(clockwiseRotation, c->clockwiseRotation, sizeof(Matrix3f));
    memcpy(counterClockwiseRotation, c->counterClockwiseRotation, sizeof(Matrix3f));
    memcpy(WORLD_GRID, c->grid, sizeof WORLD_GRID);
    for (n = 0; n < VIEWPLANE_LENGTH; n++) {
        rays[n].vec = quizVector(NAN, NAN, NAN);
        rays[n].intersectionType = (RayType)-1;
    }
    for (n = 0; n < QUIZ_CANVAS_ROWS * WINDOW_WIDTH; n++)
        quizCanvas[n] = QUIZ_SENTINEL;
    screenBuffer = quizCanvas + QUIZ_GUARD_ROWS * WINDOW_WIDTH;
    if (c->x >= 0 && c->x < WINDOW_WIDTH)
        for (y = 0; y < WINDOW_HEIGHT; y++)
            screenBuffer[y * WINDOW_WIDTH + c->x] = y < c->split ? CEILING_COLOR : FLOOR_COLOR;
    for (row = -1; row <= TEXTURE_SIZE; row++)
        for (col = 0; col < TEXTURE_SIZE; col++)
            quizTexture[(row + 1) * TEXTURE_SIZE + col] =
                canvasTexel(row < 0 ? 0 : row >= TEXTURE_SIZE ? TEXTURE_SIZE - 1 : row, col);
}

/* The texture the textured function is given: the test texture, past its padding row. */
Uint32 *quizTestTexture(void)
{
    return quizTexture + TEXTURE_SIZE;
}

/* Takes a pixel; returns its code: the first palette entry it equals, untouched, or -(1 + pixel). */
double quizPixelCode(const Uint32 *palette, Uint32 pixel)
{
    int i;
    for (i = 0; palette && i < QUIZ_PALETTE_SIZE; i++)
        if (palette[i] == pixel)
            return i;
    return pixel == QUIZ_SENTINEL ? QUIZ_PALETTE_SIZE : -(1.0 + pixel);
}

/* Fills quizValues with a drawn column: pixels changed elsewhere, the first one's x and y, then the codes of
   column x from QUIZ_SHOWN_GUARD_ROWS above the screen down. */
void quizObserveColumn(const QuizCase *c, const Uint32 *palette)
{
    int x, y, changed = 0, firstX = 0, firstY = 0;
    for (y = -QUIZ_GUARD_ROWS; y < WINDOW_HEIGHT + QUIZ_GUARD_ROWS; y++) {
        int shownRow = y >= -QUIZ_SHOWN_GUARD_ROWS && y < WINDOW_HEIGHT + QUIZ_SHOWN_GUARD_ROWS;
        for (x = 0; x < WINDOW_WIDTH; x++) {
            Uint32 pixel = quizCanvas[(y + QUIZ_GUARD_ROWS) * WINDOW_WIDTH + x];
            if ((x == c->x && shownRow) || pixel == QUIZ_SENTINEL)
                continue;
            if (changed++ == 0)
                firstX = x, firstY = y;
        }
    }
    quizValues[0] = changed, quizValues[1] = firstX, quizValues[2] = firstY;
    for (y = -QUIZ_SHOWN_GUARD_ROWS; y < WINDOW_HEIGHT + QUIZ_SHOWN_GUARD_ROWS; y++) {
        double code = QUIZ_PALETTE_SIZE;
        if (c->x >= 0 && c->x < WINDOW_WIDTH)
            code = quizPixelCode(palette, quizCanvas[(y + QUIZ_GUARD_ROWS) * WINDOW_WIDTH + c->x]);
        quizValues[QUIZ_COLUMN_HEADER + QUIZ_SHOWN_GUARD_ROWS + y] = code;
    }
}

void quizPutMatrix(Matrix3f m, double *values)
{
    int k;
    for (k = 0; k < 9; k++)
        values[k] = m[k / 3][k % 3];
}

/* Fills quizValues with what the aspect observes of the call (the grader's observe, core/expect.c). */
void quizObserve(const QuizExpect *e, const QuizCase *c, QuizResult *r)
{
    double *v = quizValues;
    int n;
    switch (e->aspect) {
    case QUIZ_ASPECT_VECTOR: v[0] = r->vec.x, v[1] = r->vec.y, v[2] = r->vec.z; break;
    case QUIZ_ASPECT_VECTOR_XY: v[0] = r->vec.x, v[1] = r->vec.y; break;
    case QUIZ_ASPECT_VECTOR_Z: v[0] = r->vec.z; break;
    case QUIZ_ASPECT_SCALAR: v[0] = r->scalar; break;
    case QUIZ_ASPECT_VECTOR_ARGUMENT: v[0] = r->v2.x, v[1] = r->v2.y, v[2] = r->v2.z; break;
    case QUIZ_ASPECT_VIEWPLANE_DISTANCE: v[0] = r->distFromViewplane; break;
    case QUIZ_ASPECT_CLOCKWISE: quizPutMatrix(r->clockwiseRotation, v); break;
    case QUIZ_ASPECT_COUNTER_CLOCKWISE: quizPutMatrix(r->counterClockwiseRotation, v); break;
    case QUIZ_ASPECT_PLAYER_DIRECTIONS:
        v[0] = r->playerDir.x, v[1] = r->playerDir.y, v[2] = r->viewplaneDir.x, v[3] = r->viewplaneDir.y;
        break;
    case QUIZ_ASPECT_UNCHANGED_STATE:
        v[0] = r->playerPos.x, v[1] = r->playerPos.y;
        quizPutMatrix(r->m, v + 2);
        break;
    case QUIZ_ASPECT_RAYS:
        for (n = 0; n < VIEWPLANE_LENGTH; n++)
            v[2 * n] = rays[n].vec.x, v[2 * n + 1] = rays[n].vec.y;
        break;
    case QUIZ_ASPECT_RAYS_Z:
        for (n = 0; n < VIEWPLANE_LENGTH; n++)
            v[n] = rays[n].vec.z;
        break;
    case QUIZ_ASPECT_FAR_ALONG_RAY: {
        double length = sqrt((double)r->vec.x * r->vec.x + (double)r->vec.y * r->vec.y);
        double rayLength = sqrt((double)c->v1.x * c->v1.x + (double)c->v1.y * c->v1.y);
        v[0] = isfinite(r->vec.x) && isfinite(r->vec.y);
        v[1] = length > 0 && rayLength > 0 ? ((double)r->vec.x * c->v1.x + (double)r->vec.y * c->v1.y) /
                                                 (length * rayLength) : NAN;
        v[2] = length > 0 ? log10(length) : -300;
        break;
    }
    case QUIZ_ASPECT_HIT: v[0] = r->ray.vec.x, v[1] = r->ray.vec.y; break;
    case QUIZ_ASPECT_HIT_TYPE: v[0] = (double)(int)r->ray.intersectionType; break;
    default: quizObserveColumn(c, e->palette); break;
    }
}

/* TRUE when every value lies in its interval (NaN lies in none). */
int quizFits(const QuizAnswer *answer, int size)
{
    int run, at = 0, k;
    for (run = 0; run < answer->runCount; run++) {
        const double *r = answer->runs + 3 * run;
        for (k = 0; k < (int)r[0] && at < size; k++, at++)
            if (!(quizValues[at] >= r[1] && quizValues[at] <= r[2]))
                return 0;
    }
    return 1;
}

/* The interval of value `at` in an answer. */
void quizIntervalAt(const QuizAnswer *answer, int at, double *low, double *high)
{
    int run, from = 0;
    *low = -HUGE_VAL, *high = HUGE_VAL;
    for (run = 0; run < answer->runCount; run++) {
        const double *r = answer->runs + 3 * run;
        if (at < from + (int)r[0]) {
            *low = r[1], *high = r[2];
            return;
        }
        from += (int)r[0];
    }
}

/* The index to show of a failing answer: the first value that misses (for a column, the header when pixels
   changed elsewhere, else the row that misses by the most, as the grader's report chooses it). */
int quizFocus(const QuizExpect *e)
{
    int at, best = -1, bestFirm = 0, column = e->aspect == QUIZ_ASPECT_WALL_COLUMN ||
                                              e->aspect == QUIZ_ASPECT_TEXTURED_COLUMN;
    double worst = 0;
    for (at = 0; at < e->size; at++) {
        double low, high, value = quizValues[at], miss;
        int firm;
        quizIntervalAt(&e->answers[0], at, &low, &high);
        if (value >= low && value <= high)
            continue;
        if (!column || at < QUIZ_COLUMN_HEADER)
            return at;
        miss = !(value >= 0) ? HUGE_VAL : value < low ? low - value : value - high;
        firm = !(low <= 0 && high >= 1) && !(low < QUIZ_PALETTE_SIZE - 1 && high >= QUIZ_PALETTE_SIZE - 1);
        if (best < 0 || firm > bestFirm || (firm == bestFirm && miss > worst))
            best = at, worst = miss, bestFirm = firm;
    }
    return best < 0 ? 0 : best;
}

void quizPutNumber(double value)
{
    if (isnan(value))
        printf("NaN");
    else if (isinf(value))
        printf("%s", value > 0 ? "inf" : "-inf");
    else if (value == 0)
        printf("0");
    else
        printf("%.6g", value);
}

void quizPutList(const double *values, int count)
{
    int i;
    printf("(");
    for (i = 0; i < count; i++) {
        if (i)
            printf(", ");
        quizPutNumber(values[i]);
    }
    printf(")");
}

/* Names a pixel code: a colour of the palette, untouched, or the colour itself. */
void quizPutCode(double code, int textured)
{
    if (isnan(code))
        printf("nothing");
    else if (code < 0)
        printf("the colour 0x%08lX", (unsigned long)(-code - 1));
    else if (code == 0)
        printf("the ceiling colour");
    else if (code == QUIZ_PALETTE_SIZE - 1)
        printf("the floor colour");
    else if (code == QUIZ_PALETTE_SIZE)
        printf("untouched");
    else if (textured)
        printf("texel row %.0f of the texture column, shaded", code - 1);
    else
        printf("the wall's colour, shaded");
}

/* Prints what came, at index focus, as the grader's report would name it. */
void quizPutGot(const QuizExpect *e, int focus)
{
    const double *v = quizValues;
    switch (e->aspect) {
    case QUIZ_ASPECT_VECTOR: case QUIZ_ASPECT_VECTOR_ARGUMENT: quizPutList(v, 3); break;
    case QUIZ_ASPECT_VECTOR_XY: case QUIZ_ASPECT_HIT: quizPutList(v, 2); break;
    case QUIZ_ASPECT_VECTOR_Z: printf("z = "), quizPutNumber(v[0]); break;
    case QUIZ_ASPECT_SCALAR: case QUIZ_ASPECT_VIEWPLANE_DISTANCE: quizPutNumber(v[0]); break;
    case QUIZ_ASPECT_CLOCKWISE: case QUIZ_ASPECT_COUNTER_CLOCKWISE:
        printf("{"), quizPutList(v, 3), printf(", "), quizPutList(v + 3, 3), printf(", ");
        quizPutList(v + 6, 3), printf("}");
        break;
    case QUIZ_ASPECT_PLAYER_DIRECTIONS:
        printf("playerDir = "), quizPutList(v, 2), printf(", viewplaneDir = "), quizPutList(v + 2, 2);
        break;
    case QUIZ_ASPECT_UNCHANGED_STATE:
        printf("playerPos = "), quizPutList(v, 2), printf(", matrix = {"), quizPutList(v + 2, 3), printf(", ");
        quizPutList(v + 5, 3), printf(", "), quizPutList(v + 8, 3), printf("}");
        break;
    case QUIZ_ASPECT_RAYS: printf("rays[%d].vec = ", focus / 2), quizPutList(v + focus / 2 * 2, 2); break;
    case QUIZ_ASPECT_RAYS_Z: printf("rays[%d].vec.z = ", focus), quizPutNumber(v[focus]); break;
    case QUIZ_ASPECT_FAR_ALONG_RAY:
        if (v[0] != 1)
            printf("a vector holding NaN or infinity");
        else
            printf("a vector "), quizPutNumber(pow(10, v[2])), printf(" long, at cosine "), quizPutNumber(v[1]),
                printf(" to the ray");
        break;
    case QUIZ_ASPECT_HIT_TYPE:
        printf("%s", v[0] == VERTICAL ? "VERTICAL" : v[0] == HORIZONTAL ? "HORIZONTAL" : "neither type");
        break;
    default:
        if (focus < QUIZ_COLUMN_HEADER) {
            printf("%.0f pixel(s) changed outside the column or off the screen, the first at (%.0f, %.0f)", v[0],
                   v[1], v[2]);
        } else {
            printf("row %d: ", focus - QUIZ_COLUMN_HEADER - QUIZ_SHOWN_GUARD_ROWS);
            quizPutCode(v[focus], e->aspect == QUIZ_ASPECT_TEXTURED_COLUMN);
        }
        break;
    }
}

/* Prints, where one ray or one row of many is shown, what the answer expects there. */
void quizPutExpectedAt(const QuizExpect *e, int focus)
{
    double low, high, low2, high2;
    int textured = e->aspect == QUIZ_ASPECT_TEXTURED_COLUMN;
    if (e->aspect == QUIZ_ASPECT_RAYS) {
        quizIntervalAt(&e->answers[0], focus / 2 * 2, &low, &high);
        quizIntervalAt(&e->answers[0], focus / 2 * 2 + 1, &low2, &high2);
        printf(", where rays[%d].vec should be about (%.6g, %.6g)", focus / 2, (low + high) / 2, (low2 + high2) / 2);
    } else if (e->aspect == QUIZ_ASPECT_RAYS_Z) {
        printf(", where it should be 1");
    } else if ((e->aspect == QUIZ_ASPECT_WALL_COLUMN || textured) && focus >= QUIZ_COLUMN_HEADER) {
        quizIntervalAt(&e->answers[0], focus, &low, &high);
        printf(", where it should be ");
        quizPutCode(low, textured);
        if (high > low)
            printf(" to "), quizPutCode(high, textured);
    }
}

/*
 * A student's own prints (debugging) go nowhere: the template defines
 * printf, fprintf, puts, putchar, fputs, fputc, putc and fwrite as these
 * around the student's answer only, so that a print neither changes a
 * verdict nor, on stderr, turns a right answer into Jobe's runtime error.
 */
int quizDiscard(const char *format, ...)
{
    (void)format;
    return 0;
}

int quizDiscardTo(FILE *stream, const char *format, ...)
{
    (void)stream, (void)format;
    return 0;
}

int quizDiscardCharacter(int c)
{
    return c;
}

int quizDiscardCharacterTo(int c, FILE *stream)
{
    (void)stream;
    return c;
}

size_t quizDiscardBytes(const void *bytes, size_t size, size_t count, FILE *stream)
{
    (void)bytes, (void)size, (void)stream;
    return count;
}

/* Takes a case and its expectation: calls the function under test from the case's state and prints the
   verdict. */
void quizJudge(const QuizCase *c, const QuizExpect *e)
{
    QuizResult result;
    QuizResult *r = &result;
    int i, focus, repeat = c->repeat > 0 ? c->repeat : 1;
    const char *hint = NULL;
    Matrix3f matrix;
    memset(&result, 0, sizeof result);
    memcpy(matrix, c->m, sizeof matrix);
    r->v2 = c->v2;
    quizSetState(c);
    for (i = 0; i < repeat; i++) {
        QUIZ_CALL(c, r);
    }
    /* The student's own prints, if any, before the verdict. */
    fflush(stdout);
    memcpy(r->m, matrix, sizeof matrix);
    r->playerPos = playerPos, r->playerDir = playerDir, r->viewplaneDir = viewplaneDir;
    r->distFromViewplane = distFromViewplane;
    memcpy(r->clockwiseRotation, clockwiseRotation, sizeof(Matrix3f));
    memcpy(r->counterClockwiseRotation, counterClockwiseRotation, sizeof(Matrix3f));
    quizObserve(e, c, r);
    if (e->shown)
        printf("input: %s\nexpected: %s\n", e->input, e->expected);
    for (i = 0; i < e->answerCount; i++) {
        if (quizFits(&e->answers[i], e->size)) {
            printf("right\n");
            return;
        }
    }
    focus = quizFocus(e);
    for (i = 0; i < e->mistakeCount && !hint; i++)
        if (quizFits(&e->mistakes[i].values, e->size))
            hint = e->mistakes[i].hint;
    if (!hint && e->unsetHint && isnan(quizValues[focus]))
        hint = e->unsetHint;
    if (!hint)
        hint = e->checkHint;
    printf("wrong: got ");
    quizPutGot(e, focus);
    quizPutExpectedAt(e, focus);
    printf("\n");
    if (hint)
        printf("hint: %s\n", hint);
}

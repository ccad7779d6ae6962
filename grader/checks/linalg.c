/*
 * linalg.c - the checks of stage 1: the seven vector and matrix functions.
 *
 * Every vector function is checked on x and y first; z = 1 and the edge
 * cases (the zero vector, a zero divisor) are small checks of their own that
 * depend on the main one, so that a stub which happens to return (0, 0, 1)
 * never earns them.
 */
#include <math.h>
#include "checks/generate.h"

#define Z_HINT "every vector these functions return has z = 1, whatever the inputs' z"

static const char *vectorText(Arena *arena, Vector3f v)
{
    return arenaPrintf(arena, "(%.7g, %.7g, %.7g)", v.x, v.y, v.z);
}

static Interval *xyAnswer(Arena *arena, Vec2 value, double toleranceX, double toleranceY)
{
    Interval *answer = newIntervals(arena, 2);
    answer[0] = around(value.x, toleranceX);
    answer[1] = around(value.y, toleranceY);
    return answer;
}

static Interval *oneValue(Arena *arena, Interval value)
{
    Interval *answer = newIntervals(arena, 1);
    answer[0] = value;
    return answer;
}

/* A vector answer with the float tolerance of a result of that size. */
static Interval *xyNear(Arena *arena, Vec2 value, double scaleX, double scaleY)
{
    return xyAnswer(arena, value, floatTolerance(scaleX), floatTolerance(scaleY));
}

static void describeTwo(Arena *arena, TestCase *test)
{
    test->description = arenaPrintf(arena, "v1 = %s, v2 = %s", vectorText(arena, test->input.v1),
                                    vectorText(arena, test->input.v2));
}

/* A case from the base state with two random vectors as arguments, described. */
static void startWithRandomPair(Generator *g, TestCase *test)
{
    baseCase(&test->input);
    test->input.v1 = randomVector(&g->random);
    test->input.v2 = randomVector(&g->random);
    describeTwo(g->set->arena, test);
}

/* A z check: the case's inputs have assorted z; the answer is z = 1. */
static void addZAnswer(Arena *arena, TestCase *test, double wrongZ)
{
    addAccepted(&test->expect, oneValue(arena, exactly(1)));
    if (wrongZ != 1)
        addMistake(&test->expect, oneValue(arena, around(wrongZ, 1e-6)), Z_HINT);
}

static float randomZ(Random *random)
{
    return (float)(randomInt(random, 0, 1) ? 1 : randomInt(random, -3, 5));
}

/* Inputs for the projections: not so close to perpendicular that the answer is ill-conditioned. */
static void pickProjectionInputs(Random *random, TestCase *test)
{
    Vec2 a, b;
    do {
        test->input.v1 = randomVector(random);
        test->input.v2 = randomVector(random);
        a = vec2FromFloat(test->input.v1);
        b = vec2FromFloat(test->input.v2);
    } while (fabs(vec2Dot(a, b)) < 0.1 * vec2Length(a) * vec2Length(b));
}

/*
 * The z = 1 check of a vector function. Its first case has z = 1 everywhere,
 * the others assorted z; the known mistake is a z carried through the
 * arithmetic, as x and y are.
 */
static void fillZCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    FunctionId function = check->function;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        int projection = function == FN_PROJECTION || function == FN_RECIPROCAL;
        if (projection) {
            pickProjectionInputs(&g->random, test);
        } else {
            test->input.v1 = randomVector(&g->random);
            test->input.v2 = randomVector(&g->random);
        }
        test->input.s = (float)uniform(&g->random, 2, 9);
        Vector3f *carrier = projection ? &test->input.v2 : &test->input.v1;
        carrier->z = i == 0 ? 1 : randomZ(&g->random);
        if (function == FN_SUBTRACT)
            test->input.v2.z = i == 0 ? 1 : randomZ(&g->random);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        double wrongZ = 1;
        switch (function) {
        case FN_SUBTRACT: wrongZ = (double)test->input.v1.z - test->input.v2.z; break;
        case FN_SCALE: wrongZ = (double)test->input.v1.z * test->input.s; break;
        case FN_NORMALIZE: wrongZ = test->input.v1.z / vec2Length(a); break;
        case FN_PROJECTION: wrongZ = test->input.v2.z * vec2Dot(a, b) / vec2Dot(b, b); break;
        case FN_RECIPROCAL: wrongZ = test->input.v2.z * vec2Dot(a, a) / vec2Dot(a, b); break;
        default: break;
        }
        if (function == FN_SCALE)
            test->description = arenaPrintf(arena, "v = %s, s = %.7g", vectorText(arena, test->input.v1), test->input.s);
        else if (function == FN_NORMALIZE)
            test->description = arenaPrintf(arena, "v = %s", vectorText(arena, test->input.v1));
        else
            describeTwo(arena, test);
        addZAnswer(arena, test, wrongZ);
    }
}

static void fillSubtractCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        startWithRandomPair(g, test);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        double sx = fabs(a.x) + fabs(b.x), sy = fabs(a.y) + fabs(b.y);
        addAccepted(&test->expect, xyNear(arena, vec2Subtract(a, b), sx, sy));
        addMistake(&test->expect, xyNear(arena, vec2Subtract(b, a), sx, sy),
                   "that is v2 - v1: subtract v2 from v1");
        addMistake(&test->expect, xyNear(arena, vec2Add(a, b), sx, sy), "that is v1 + v2: subtract instead");
    }
}

static void fillScaleCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = randomVector(&g->random);
        test->input.s = (float)(uniform(&g->random, -50, 50) * (i % 3 == 0 ? 0.01 : 1));
        test->description = arenaPrintf(arena, "v = %s, s = %.7g", vectorText(arena, test->input.v1),
                                        test->input.s);
        Vec2 v = vec2FromFloat(test->input.v1);
        double s = test->input.s;
        Vec2 scaled = vec2Scale(v, s);
        addAccepted(&test->expect, xyNear(arena, scaled, fabs(scaled.x), fabs(scaled.y)));
        addMistake(&test->expect, xyNear(arena, vec2(scaled.x, v.y), fabs(scaled.x), fabs(v.y)),
                   "only x was scaled: scale y as well");
        addMistake(&test->expect, xyNear(arena, vec2Scale(v, 1 / s), fabs(v.x / s), fabs(v.y / s)),
                   "that divides by s: multiply instead");
    }
}

static void fillNormalizeCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = randomVector(&g->random);
        test->description = arenaPrintf(arena, "v = %s", vectorText(arena, test->input.v1));
        Vec2 v = vec2FromFloat(test->input.v1);
        double length = vec2Length(v);
        addAccepted(&test->expect, xyAnswer(arena, oracleNormalize(v), 1e-5, 1e-5));
        Vec2 bySquare = vec2Scale(v, 1 / (length * length));
        addMistake(&test->expect, xyNear(arena, bySquare, fabs(bySquare.x), fabs(bySquare.y)),
                   "that divides by the squared length: divide by homogeneousVectorMagnitude(v)");
        if (fabs(length - 1) > 1e-3)
            addMistake(&test->expect, xyNear(arena, v, fabs(v.x), fabs(v.y)),
                       "v came back unchanged: divide it by its length");
    }
}

static void fillNormalizeZeroCase(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    TestCase *test = &check->cases[0];
    baseCase(&test->input);
    test->description = "v = (0, 0, 1)";
    Interval *zero = newIntervals(arena, 3);
    zero[0] = zero[1] = exactly(0);
    zero[2] = exactly(1);
    addAccepted(&test->expect, zero);
}

static void fillDotCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        startWithRandomPair(g, test);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        double scale = fabs(a.x * b.x) + fabs(a.y * b.y);
        double dot = vec2Dot(a, b);
        addAccepted(&test->expect, oneValue(arena, around(dot, floatTolerance(scale))));
        addMistake(&test->expect, oneValue(arena, around(dot + 1, floatTolerance(scale + 1))),
                   "the dot product must ignore z");
        addMistake(&test->expect, oneValue(arena, around(a.x * b.y + a.y * b.x, floatTolerance(scale))),
                   "that pairs x with y: multiply x by x and y by y");
    }
}

static void fillDotIgnoresZCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = randomVector(&g->random);
        test->input.v2 = randomVector(&g->random);
        test->input.v1.z = (float)randomInt(&g->random, 2, 9);
        test->input.v2.z = (float)randomInt(&g->random, -9, -2);
        describeTwo(arena, test);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        double scale = fabs(a.x * b.x) + fabs(a.y * b.y);
        double z = (double)test->input.v1.z * test->input.v2.z;
        addAccepted(&test->expect, oneValue(arena, around(vec2Dot(a, b), floatTolerance(scale))));
        addMistake(&test->expect, oneValue(arena, around(vec2Dot(a, b) + z, floatTolerance(scale + fabs(z)))),
                   "the dot product must ignore z");
    }
}

static Interval *projectionAnswer(Arena *arena, Vec2 result)
{
    double size = vec2Length(result);
    return xyNear(arena, result, 4 * (fabs(result.x) + size * 1e-3), 4 * (fabs(result.y) + size * 1e-3));
}

static void fillZeroVectorCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        test->input.v1 = i == 0 ? floatVector(3, 4, 1) : randomVector(&g->random);
        test->input.v2 = floatVector(0, 0, 1);
        describeTwo(arena, test);
        Interval *zero = newIntervals(arena, 3);
        zero[0] = zero[1] = around(0, 1e-6);
        zero[2] = exactly(1);
        addAccepted(&test->expect, zero);
    }
}

static void fillProjectionCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        pickProjectionInputs(&g->random, test);
        describeTwo(arena, test);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        addAccepted(&test->expect, projectionAnswer(arena, oracleProjection(a, b)));
        addMistake(&test->expect, projectionAnswer(arena, oracleProjection(b, a)),
                   "that projects v2 onto v1: the projection of v1 onto v2 is a multiple of v2");
        addMistake(&test->expect, projectionAnswer(arena, vec2Scale(b, vec2Dot(a, b) / vec2Length(b))),
                   "divide by v2 . v2 (the squared length), not by the length");
        addMistake(&test->expect, projectionAnswer(arena, oracleReciprocalProjection(a, b)),
                   "that is the reciprocal projection: divide by v2 . v2, not v1 . v2");
    }
}

static void fillReciprocalCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        pickProjectionInputs(&g->random, test);
        describeTwo(arena, test);
        Vec2 a = vec2FromFloat(test->input.v1), b = vec2FromFloat(test->input.v2);
        addAccepted(&test->expect, projectionAnswer(arena, oracleReciprocalProjection(a, b)));
        addMistake(&test->expect, projectionAnswer(arena, oracleProjection(a, b)),
                   "that is the ordinary projection: the reciprocal one scales v2 by (v1 . v1) / (v1 . v2)");
        addMistake(&test->expect, projectionAnswer(arena, vec2Scale(b, vec2Dot(a, b) / vec2Dot(a, a))),
                   "the ratio is upside down: scale v2 by (v1 . v1) / (v1 . v2)");
        addMistake(&test->expect, projectionAnswer(arena, oracleReciprocalProjection(b, a)),
                   "v1 and v2 are swapped: the result is a multiple of v2");
    }
}

static void fillPerpendicularCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        double a = i == 0 ? 64 : uniform(&g->random, -60, 60), b = i == 0 ? 1 : uniform(&g->random, 0.2, 1);
        int across = i % 2 == 0;
        test->input.v1 = across ? floatVector(a, 0, 1) : floatVector(0, a, 1);
        test->input.v2 = across ? floatVector(0, b, 1) : floatVector(b, 0, 1);
        describeTwo(arena, test);
        Vec2 expected = oracleReciprocalProjection(vec2FromFloat(test->input.v1), vec2FromFloat(test->input.v2));
        addAccepted(&test->expect, xyAnswer(arena, expected, 1e-4 * fabs(expected.x) + 1e-6,
                                            1e-4 * fabs(expected.y) + 1e-6));
    }
}

static const char *matrixText(Arena *arena, Matrix3f m)
{
    return arenaPrintf(arena, "{{%.7g, %.7g, %.7g}, {%.7g, %.7g, %.7g}, {%.7g, %.7g, %.7g}}", m[0][0],
                       m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
}

/* Adds the answer for m * v, and the answers of the usual ways to get it wrong. */
static void expectMatrixProduct(Arena *arena, TestCase *test)
{
    double m[3][3], mT[3][3], v[3] = {test->input.v2.x, test->input.v2.y, test->input.v2.z};
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            m[row][col] = test->input.m[row][col], mT[col][row] = test->input.m[row][col];
    double out[3], transposed[3], overwritten[3], noZ[3], vNoZ[3] = {v[0], v[1], 0};
    oracleMatrixVector(m, v, out);
    oracleMatrixVector(mT, v, transposed);
    oracleMatrixVector(m, vNoZ, noZ);
    /* Writing x first and then using the new x for y and z. */
    overwritten[0] = out[0];
    overwritten[1] = m[1][0] * overwritten[0] + m[1][1] * v[1] + m[1][2] * v[2];
    overwritten[2] = m[2][0] * overwritten[0] + m[2][1] * overwritten[1] + m[2][2] * v[2];
    double *answers[4] = {out, transposed, overwritten, noZ};
    static const char *const hints[4] = {
        NULL, "that multiplies by the transpose: row i of the matrix gives component i (m[row][col])",
        "copy *v before writing: the later rows must use the old x and y",
        "include the third column: z is part of the product"};
    for (int a = 0; a < 4; a++) {
        Interval *answer = newIntervals(arena, 3);
        for (int row = 0; row < 3; row++) {
            double magnitude = fabs(m[row][0] * v[0]) + fabs(m[row][1] * v[1]) + fabs(m[row][2] * v[2]);
            answer[row] = around(answers[a][row], floatTolerance(4 * magnitude));
        }
        if (a == 0)
            addAccepted(&test->expect, answer);
        else
            addMistake(&test->expect, answer, hints[a]);
    }
}

static void fillMatrixCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        for (int row = 0; row < 3; row++)
            for (int col = 0; col < 3; col++)
                test->input.m[row][col] = (float)uniform(&g->random, -4, 4);
        test->input.v2 = randomVector(&g->random);
        test->description = arenaPrintf(arena, "m = %s, v = %s", matrixText(arena, test->input.m),
                                        vectorText(arena, test->input.v2));
        expectMatrixProduct(arena, test);
    }
}

static void fillMatrixZCases(Generator *g, Check *check)
{
    Arena *arena = g->set->arena;
    for (int i = 0; i < check->caseCount; i++) {
        TestCase *test = &check->cases[i];
        baseCase(&test->input);
        for (int row = 0; row < 3; row++)
            for (int col = 0; col < 3; col++)
                test->input.m[row][col] = (float)uniform(&g->random, -4, 4);
        test->input.v2 = randomVector(&g->random);
        test->input.v2.z = (float)randomInt(&g->random, 2, 7);
        test->description = arenaPrintf(arena, "m = %s, v = %s", matrixText(arena, test->input.m),
                                        vectorText(arena, test->input.v2));
        expectMatrixProduct(arena, test);
    }
}

/* What a vector function's main check shares: x and y, on twenty random inputs. */
#define XY_CHECK .aspect = ASPECT_VECTOR_XY, .weight = 1, .cases = 20, .publicCases = 8
/* Its z = 1 check, which counts only once x and y are right. */
#define Z_CHECK(function_, functionName, mainId)                                                             \
    {.id = mainId ".z", .name = functionName " returns z = 1", .function = function_,                        \
     .aspect = ASPECT_VECTOR_Z, .weight = 0.25, .dependsOn = mainId, .hint = Z_HINT, .cases = 6,            \
     .publicCases = 3, .fill = fillZCases}

static const CheckSpec CHECKS[] = {
    {XY_CHECK, .id = "linalg.subtract", .function = FN_SUBTRACT,
     .name = "homogeneousVectorSubtract subtracts x and y", .fill = fillSubtractCases},
    Z_CHECK(FN_SUBTRACT, "homogeneousVectorSubtract", "linalg.subtract"),

    {XY_CHECK, .id = "linalg.scale", .function = FN_SCALE, .name = "homogeneousVectorScale multiplies x and y by s",
     .fill = fillScaleCases},
    Z_CHECK(FN_SCALE, "homogeneousVectorScale", "linalg.scale"),

    {XY_CHECK, .id = "linalg.normalize", .function = FN_NORMALIZE,
     .name = "normalizeHomogeneousVector returns the unit vector pointing the same way", .fill = fillNormalizeCases},
    {.id = "linalg.normalize.zero", .name = "normalizeHomogeneousVector leaves the zero vector at (0, 0, 1)",
     .function = FN_NORMALIZE, .aspect = ASPECT_VECTOR, .weight = 0.25, .dependsOn = "linalg.normalize",
     .hint = "divide by MAKE_NONZERO(length), so that the zero vector is not divided by zero",
     .cases = 1, .publicCases = 1, .fill = fillNormalizeZeroCase},
    Z_CHECK(FN_NORMALIZE, "normalizeHomogeneousVector", "linalg.normalize"),

    {.id = "linalg.dot", .name = "homogeneousVectorDotProduct adds the products of x and of y",
     .function = FN_DOT, .aspect = ASPECT_SCALAR, .weight = 1, .cases = 20, .publicCases = 8,
     .fill = fillDotCases},
    {.id = "linalg.dot.ignores-z", .name = "homogeneousVectorDotProduct ignores z", .function = FN_DOT,
     .aspect = ASPECT_SCALAR, .weight = 0.5, .dependsOn = "linalg.dot", .hint = "the dot product must ignore z",
     .cases = 8, .publicCases = 4, .fill = fillDotIgnoresZCases},

    {XY_CHECK, .id = "linalg.projection", .function = FN_PROJECTION,
     .name = "homogeneousVectorProjection projects v1 onto v2", .fill = fillProjectionCases},
    {.id = "linalg.projection.zero", .name = "homogeneousVectorProjection onto the zero vector gives (0, 0, 1)",
     .function = FN_PROJECTION, .aspect = ASPECT_VECTOR, .weight = 0.25, .dependsOn = "linalg.projection",
     .hint = "divide through MAKE_NONZERO(v2 . v2)", .cases = 2, .publicCases = 1, .fill = fillZeroVectorCases},
    Z_CHECK(FN_PROJECTION, "homogeneousVectorProjection", "linalg.projection"),

    {XY_CHECK, .id = "linalg.reciprocal", .function = FN_RECIPROCAL,
     .name = "homogeneousReciprocalVectorProjection finds the multiple of v2 whose projection onto v1 is v1",
     .fill = fillReciprocalCases},
    {.id = "linalg.reciprocal.perpendicular",
     .name = "homogeneousReciprocalVectorProjection of perpendicular vectors is huge but finite",
     .function = FN_RECIPROCAL, .aspect = ASPECT_VECTOR_XY, .weight = 0.25, .dependsOn = "linalg.reciprocal",
     .hint = "divide through MAKE_NONZERO(v1 . v2): a zero divisor must give a huge finite vector, not NaN or "
             "infinity",
     .cases = 3, .publicCases = 2, .fill = fillPerpendicularCases},
    Z_CHECK(FN_RECIPROCAL, "homogeneousReciprocalVectorProjection", "linalg.reciprocal"),

    {.id = "linalg.matrix", .name = "matrixVectorMultiply changes *v to (*m) * (*v)", .function = FN_MATRIX_VECTOR,
     .aspect = ASPECT_VECTOR_ARGUMENT, .weight = 1, .cases = 20, .publicCases = 8, .fill = fillMatrixCases},
    {.id = "linalg.matrix.z", .name = "matrixVectorMultiply uses z as well", .function = FN_MATRIX_VECTOR,
     .aspect = ASPECT_VECTOR_ARGUMENT, .weight = 0.5, .dependsOn = "linalg.matrix", .cases = 8, .publicCases = 4,
     .fill = fillMatrixZCases},
};

const StageChecks LINALG_CHECKS = STAGE_CHECKS(CHECKS);

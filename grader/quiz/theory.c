/*
 * theory.c - the theory bank: numerical questions on one idea of each
 * stage, twenty variants a kind from the seed, their answers from the
 * oracle; and multiple-choice questions where a number does not fit.
 *
 * Each kind lists the known mistakes a student makes with that idea
 * (degrees for radians, a mirrored ray, the wrong grid line, ...) and works
 * out the value each would give. The tolerance is wide enough for any float
 * solution and narrower than the nearest mistake: a variant whose mistake
 * comes too near its answer is drawn again.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "checks/generate.h"
#include "quiz/quiz.h"
#include "quiz/xml.h"

#define VARIANTS 20
#define MAX_THEORY_MISTAKES 6
#define DEGREES (M_PI / 180)
/* A mistake must lie this many tolerances from the answer, so that Moodle's own rounding never lets it in. */
#define MISTAKE_MARGIN 2.0

typedef struct {
    const char *label;
    double value;
} TheoryMistake;

typedef struct {
    char text[1024];      /* the question, in HTML */
    char parameters[512]; /* the same facts as key=value pairs, for the proof */
    double answer, tolerance;
    int mistakeCount;
    TheoryMistake mistakes[MAX_THEORY_MISTAKES];
} Variant;

typedef void DrawVariant(Random *random, int index, Variant *v);

typedef struct {
    const char *id;       /* the proof's name of the kind, and its recomputation's */
    const char *category; /* its category under THEORY_CATEGORY */
    const char *name;     /* its questions' names: "NAME 01" ... */
    DrawVariant *draw;
} TheoryKind;

static void addTheoryMistake(Variant *v, const char *label, double value)
{
    if (v->mistakeCount < MAX_THEORY_MISTAKES) {
        v->mistakes[v->mistakeCount].label = label;
        v->mistakes[v->mistakeCount].value = value;
        v->mistakeCount++;
    }
}

/* A whole number of degrees in [low, high] not within `margin` of a multiple of 90 (a slanted ray). */
static int slantedDegrees(Random *random, int low, int high, int margin)
{
    int angle, fromAxis;
    do {
        angle = randomInt(random, low, high);
        fromAxis = ((angle % 90) + 90) % 90;
    } while (fromAxis < margin || fromAxis > 90 - margin);
    return angle;
}

static Vec2 unitAt(double radians)
{
    return vec2(cos(radians), sin(radians));
}

/* Stage 2: the viewplane's distance for a field of view and a viewplane length. */
static void drawViewplaneDistance(Random *random, int index, Variant *v)
{
    static const int LENGTHS[] = {320, 400, 480, 512, 640, 800, 960, 1024, 1280};
    (void)index;
    int fov = randomInt(random, 40, 110), length = LENGTHS[randomInt(random, 0, 8)];
    double half = length / 2.0;
    v->answer = half / tan(fov * DEGREES / 2);
    v->tolerance = 0.05;
    addTheoryMistake(v, "degrees-for-radians", half / tan(fov / 2.0));
    addTheoryMistake(v, "full-field-of-view", half / tan(fov * DEGREES));
    addTheoryMistake(v, "whole-viewplane", length / tan(fov * DEGREES / 2));
    addTheoryMistake(v, "sin-for-tan", half / sin(fov * DEGREES / 2));
    snprintf(v->parameters, sizeof v->parameters, "fov_degrees=%d length=%d", fov, length);
    snprintf(v->text, sizeof v->text,
             "<p>A ray caster has a field of view of %d degrees and a viewplane %d units long, one unit for each "
             "screen column. How far from the camera is the viewplane (<code>distFromViewplane</code>)? "
             "Give two decimals.</p>", fov, length);
}

/* Stage 4: one component of ray n's direction for a pose. */
static void drawRayDirection(Random *random, int index, Variant *v)
{
    int angle = randomInt(random, 0, 359), n = randomInt(random, 0, VIEWPLANE_LENGTH - 1);
    int wantY = index % 2;
    double distance = uniform(random, 200, 900);
    distance = round(distance * 100) / 100;
    Vec2 player = unitAt(angle * DEGREES), right = vec2(-player.y, player.x);
    Vec2 ray = oracleRayDirection(player, right, distance, n);
    Vec2 mirrored = oracleRayDirection(player, right, distance, VIEWPLANE_LENGTH - n);
    Vec2 degreesPlayer = unitAt(angle), degreesRight = vec2(-degreesPlayer.y, degreesPlayer.x);
    Vec2 degrees = oracleRayDirection(degreesPlayer, degreesRight, distance, n);
    Vec2 swapped = oracleRayDirection(right, player, distance, n);
    Vec2 unnormalized = vec2Subtract(vec2Scale(player, distance), vec2Scale(right, VIEWPLANE_LENGTH / 2 - n));
    v->answer = wantY ? ray.y : ray.x;
    v->tolerance = 0.0005;
    addTheoryMistake(v, "mirrored", wantY ? mirrored.y : mirrored.x);
    addTheoryMistake(v, "degrees-for-radians", wantY ? degrees.y : degrees.x);
    addTheoryMistake(v, "swapped-roles", wantY ? swapped.y : swapped.x);
    addTheoryMistake(v, "not-normalized", wantY ? unnormalized.y : unnormalized.x);
    snprintf(v->parameters, sizeof v->parameters, "angle_degrees=%d n=%d distance=%.2f component=%s", angle, n,
             distance, wantY ? "y" : "x");
    snprintf(v->text, sizeof v->text,
             "<p>The camera faces <code>playerDir = (cos %d&deg;, sin %d&deg;)</code> (x grows east, y grows south) "
             "and <code>viewplaneDir</code> is playerDir turned a quarter turn to its right, "
             "<code>(-playerDir.y, playerDir.x)</code>. With <code>distFromViewplane = %.2f</code> and "
             "VIEWPLANE_LENGTH = %d, what is the <b>%s</b> component of <code>rays[%d].vec</code> after "
             "initializeRayDirections? Give four decimals.</p>",
             angle, angle, distance, VIEWPLANE_LENGTH, wantY ? "y" : "x", n);
}

/* Stage 5: how far along the ray its first crossing of a vertical or a horizontal grid line is. */
static void drawFirstCrossing(Random *random, int index, Variant *v)
{
    int vertical = index % 2 == 0, angle = slantedDegrees(random, 0, 359, 15);
    double x = round(uniform(random, 70, 570) * 10) / 10, y = round(uniform(random, 70, 570) * 10) / 10;
    Vec2 start = vec2(x, y), ray = unitAt(angle * DEGREES), degreesRay = unitAt(angle);
    double position = vertical ? x : y, direction = vertical ? ray.x : ray.y;
    Vec2 step = vertical ? oracleInitialVerticalStep(ray, start) : oracleInitialHorizontalStep(ray, start);
    Vec2 degreesStep = vertical ? oracleInitialVerticalStep(degreesRay, start)
                                : oracleInitialHorizontalStep(degreesRay, start);
    Vec2 other = vertical ? oracleInitialHorizontalStep(ray, start) : oracleInitialVerticalStep(ray, start);
    /* The other line of the start's cell: the one behind the ray. */
    double behind = oracleAcrossToFirstLine(position, -direction);
    Vec2 wrongLine = oracleReciprocalProjection(vertical ? vec2(behind, 0) : vec2(0, behind), ray);
    v->answer = vec2Length(step);
    v->tolerance = 0.05;
    addTheoryMistake(v, "wrong-grid-line", vec2Length(wrongLine));
    addTheoryMistake(v, "degrees-for-radians", vec2Length(degreesStep));
    addTheoryMistake(v, "other-kind-of-line", vec2Length(other));
    snprintf(v->parameters, sizeof v->parameters, "x=%.1f y=%.1f angle_degrees=%d lines=%s", x, y, angle,
             vertical ? "vertical" : "horizontal");
    snprintf(v->text, sizeof v->text,
             "<p>A ray starts at <code>rayStart = (%.1f, %.1f)</code> and points along "
             "<code>(cos %d&deg;, sin %d&deg;)</code> (x grows east, y grows south; WALL_SIZE = %d). How long is "
             "the vector from rayStart along the ray to the first <b>%s</b> grid line it crosses (%s)? "
             "Give two decimals.</p>",
             x, y, angle, angle, WALL_SIZE, vertical ? "vertical" : "horizontal",
             vertical ? "x = k * WALL_SIZE: findInitialVerticalRayStepVector" :
                        "y = k * WALL_SIZE: findInitialHorizontalRayStepVector");
}

/* Stage 5: one component of the step from one grid line to the next. */
static void drawStepVector(Random *random, int index, Variant *v)
{
    int vertical = index % 2 == 0, angle = slantedDegrees(random, 0, 359, 12);
    Vec2 ray = unitAt(angle * DEGREES), degreesRay = unitAt(angle);
    Vec2 step = vertical ? oracleVerticalStep(ray) : oracleHorizontalStep(ray);
    Vec2 degreesStep = vertical ? oracleVerticalStep(degreesRay) : oracleHorizontalStep(degreesRay);
    Vec2 across = vertical ? vec2(ray.x < 0 ? -WALL_SIZE : WALL_SIZE, 0) : vec2(0, ray.y < 0 ? -WALL_SIZE : WALL_SIZE);
    Vec2 projected = oracleProjection(across, ray);
    /* The component that changes with the angle: y for the vertical step, x for the horizontal one. */
    v->answer = vertical ? step.y : step.x;
    v->tolerance = 0.05;
    addTheoryMistake(v, "degrees-for-radians", vertical ? degreesStep.y : degreesStep.x);
    addTheoryMistake(v, "projection-not-reciprocal", vertical ? projected.y : projected.x);
    addTheoryMistake(v, "mirrored-sign", vertical ? -step.y : -step.x);
    snprintf(v->parameters, sizeof v->parameters, "angle_degrees=%d step=%s", angle,
             vertical ? "vertical" : "horizontal");
    snprintf(v->text, sizeof v->text,
             "<p>A unit ray points along <code>(cos %d&deg;, sin %d&deg;)</code> (x grows east, y grows south; "
             "WALL_SIZE = %d). What is the <b>%s</b> component of %s, the step along the ray from one %s grid "
             "line to the next? Give two decimals.</p>",
             angle, angle, WALL_SIZE, vertical ? "y" : "x",
             vertical ? "findVerticalRayStepVector(rayVec)" : "findHorizontalRayStepVector(rayVec)",
             vertical ? "vertical" : "horizontal");
}

/* Part 2: the height of a wall column, with or without the fisheye correction. */
static void drawWallHeight(Random *random, int index, Variant *v)
{
    int corrected = index % 2 == 0, facing = randomInt(random, 0, 359);
    int offset = randomInt(random, 8, 30) * (randomInt(random, 0, 1) ? 1 : -1);
    double length = round(uniform(random, 60, 700) * 10) / 10;
    double distance = oracleViewplaneDistance();
    Vec2 player = unitAt(facing * DEGREES), hit = vec2Scale(unitAt((facing + offset) * DEGREES), length);
    double along = oracleUndistortedLength(hit, player);
    v->answer = oracleWallHeight(corrected ? along : length, distance);
    v->tolerance = 0.05;
    addTheoryMistake(v, corrected ? "fisheye-not-corrected" : "corrected-anyway",
                     oracleWallHeight(corrected ? length : along, distance));
    addTheoryMistake(v, "no-viewplane-distance", WALL_SIZE / (corrected ? along : length));
    addTheoryMistake(v, "divided-by-cosine", oracleWallHeight(length * length / along, distance));
    snprintf(v->parameters, sizeof v->parameters, "facing_degrees=%d offset_degrees=%d length=%.1f corrected=%d",
             facing, offset, length, corrected);
    snprintf(v->text, sizeof v->text,
             "<p>The camera faces <code>playerDir = (cos %d&deg;, sin %d&deg;)</code>, and "
             "<code>distFromViewplane</code> is the kit's, (VIEWPLANE_LENGTH / 2) / tan(FOV / 2) with "
             "VIEWPLANE_LENGTH = %d and FOV = 60&deg;. A ray at %d&deg; to playerDir hits a wall %.1f units "
             "away (the length of the hit vector). How tall on screen, in pixels, is that wall column "
             "(WALL_SIZE = %d) <b>%s</b>? Give two decimals.</p>",
             facing, facing, VIEWPLANE_LENGTH, offset, length, WALL_SIZE,
             corrected ? "with the fisheye correction (getUndistortedRayLength)" : "without the fisheye correction");
}

/* Part 2: the texture column a hit shows. */
static void drawTextureColumn(Random *random, int index, Variant *v)
{
    RayType type = index % 2 == 0 ? VERTICAL : HORIZONTAL;
    double offset, across;
    Vec2 start, hit;
    do {
        start = vec2(round(uniform(random, 70, 570) * 10) / 10, round(uniform(random, 70, 570) * 10) / 10);
        double line = WALL_SIZE * randomInt(random, 1, WORLD_GRID_COLUMNS - 1);
        double along = round(uniform(random, WALL_SIZE, WORLD_PIXEL_HEIGHT - WALL_SIZE) * 10) / 10;
        hit = type == VERTICAL ? vec2(line, along) : vec2(along, line);
        offset = oracleFaceOffset(hit, type);
        across = type == VERTICAL ? hit.x - start.x : hit.y - start.y;
    } while (offset < 2 || offset > WALL_SIZE - 2 || fabs(across) < 10);
    Vec2 ray = vec2Subtract(hit, start);
    int flipped = oracleColumnFlipped(ray, type);
    double column = floor(offset * TEXTURE_SIZE / WALL_SIZE);
    v->answer = flipped ? TEXTURE_SIZE - 1 - column : column;
    v->tolerance = 1; /* one column either way, as the grader accepts */
    addTheoryMistake(v, "flip-wrong", flipped ? column : TEXTURE_SIZE - 1 - column);
    double wrongAxis = floor(oracleFaceOffset(hit, type == VERTICAL ? HORIZONTAL : VERTICAL) * TEXTURE_SIZE / WALL_SIZE);
    addTheoryMistake(v, "wrong-axis", flipped ? TEXTURE_SIZE - 1 - wrongAxis : wrongAxis);
    double rayAlone = floor(oracleFaceOffset(ray, type) * TEXTURE_SIZE / WALL_SIZE);
    addTheoryMistake(v, "ray-without-start", flipped ? TEXTURE_SIZE - 1 - rayAlone : rayAlone);
    snprintf(v->parameters, sizeof v->parameters, "start_x=%.1f start_y=%.1f hit_x=%.1f hit_y=%.1f type=%s", start.x,
             start.y, hit.x, hit.y, type == VERTICAL ? "VERTICAL" : "HORIZONTAL");
    snprintf(v->text, sizeof v->text,
             "<p>A ray cast from <code>rayStart = (%.1f, %.1f)</code> comes back with <code>ray.vec = (%.1f, %.1f)"
             "</code> and intersectionType <code>%s</code>: it hit a wall at (%.1f, %.1f). WALL_SIZE and "
             "TEXTURE_SIZE are both %d, and a face is textured from its left as the camera sees it. Which texture "
             "column (0 to %d) does getTextureColumnNumberForRay return?</p>",
             start.x, start.y, ray.x, ray.y, type == VERTICAL ? "VERTICAL" : "HORIZONTAL", hit.x, hit.y, WALL_SIZE,
             TEXTURE_SIZE - 1);
}

static const TheoryKind KINDS[] = {
    {"viewplane-distance", "1 Viewplane distance (stage 2)", "Viewplane distance", drawViewplaneDistance},
    {"ray-direction", "2 Ray directions (stage 4)", "Ray direction", drawRayDirection},
    {"first-crossing", "3 First grid crossing (stage 5)", "First crossing", drawFirstCrossing},
    {"step-vector", "4 Step vectors (stage 5)", "Step vector", drawStepVector},
    {"wall-height", "5 Wall column height (Part 2)", "Wall height", drawWallHeight},
    {"texture-column", "6 Texture column (Part 2)", "Texture column", drawTextureColumn},
};

/* TRUE when every mistake lies well outside the answer's tolerance. */
static int mistakesRejected(const Variant *v)
{
    for (int m = 0; m < v->mistakeCount; m++)
        if (!(fabs(v->mistakes[m].value - v->answer) > MISTAKE_MARGIN * v->tolerance))
            return 0;
    return 1;
}

static void appendNumerical(Text *out, Text *proof, const TheoryKind *kind, int index, const Variant *v)
{
    char name[128], answer[64];
    snprintf(name, sizeof name, "%s %02d", kind->name, index + 1);
    snprintf(answer, sizeof answer, "%.10g", v->answer);
    appendQuestionStart(out, "numerical", name, v->text, 1, 0.3333333);
    textPrintf(out, "    <answer fraction=\"100\" format=\"moodle_auto_format\">\n      <text>%s</text>\n"
                    "      <feedback format=\"html\"><text></text></feedback>\n      <tolerance>%g</tolerance>\n"
                    "    </answer>\n    <unitgradingtype>0</unitgradingtype>\n    <unitpenalty>0.1000000</unitpenalty>\n"
                    "    <showunits>3</showunits>\n    <unitsleft>0</unitsleft>\n  </question>\n",
               answer, v->tolerance);
    if (proof) {
        textPrintf(proof, "%s\t%s\t%s\t%s\t%g\t", name, kind->id, v->parameters, answer, v->tolerance);
        for (int m = 0; m < v->mistakeCount; m++)
            textPrintf(proof, "%s%s=%.10g", m ? " " : "", v->mistakes[m].label, v->mistakes[m].value);
        textAppend(proof, "\n");
    }
}

/* A multiple-choice question: the first option right (100), the others wrong (0); Moodle shuffles them. */
typedef struct {
    const char *name, *text, *options[4], *why;
} Choice;

static const Choice CHOICES[] = {
    {"Bowed walls", "<p>In the 3D view, a long straight wall looks bowed, bulging towards the camera in the middle "
                    "of the screen. Which function is most likely wrong?</p>",
     {"getUndistortedRayLength: it returns the ray's own length, not its length along playerDir",
      "initializeRayDirections: the rays are not normalised",
      "calculateWallColumnHeight: it divides by distFromViewplane",
      "getTextureColumnNumberForRay: the column is not flipped"},
     "The raw length of a ray grows towards the screen's edges even for a wall at one distance from the camera "
     "plane: that is the fisheye effect, which measuring along playerDir removes."},
    {"Why rays are normalised", "<p>Why does initializeRayDirections normalise every ray?</p>",
     {"So that every ray is a unit direction: the step functions and raycast measure distances along it",
      "So that the rays fit in a Vector3f without overflowing",
      "Because the viewplane is one unit from the camera",
      "So that z stays 1"},
     "The step vectors come from the reciprocal projection onto the ray's direction, and the hit distances from "
     "those vectors; a unit direction keeps every ray's scale the same."},
    {"MAKE_NONZERO", "<p>Why do the step functions divide through MAKE_NONZERO?</p>",
     {"A ray parallel to the grid lines never crosses them: the divisor is 0, and MAKE_NONZERO makes the step "
      "huge but finite, so the other walk wins",
      "To round the answer to whole pixels",
      "Because float division is slow",
      "To keep z equal to 1"},
     "Without it a ray straight along an axis gives infinity or NaN, and the walk along it breaks."},
    {"Which line a hit is on", "<p>raycast found a wall where the ray crosses the line x = 5 * WALL_SIZE. Which "
                               "intersectionType does it return?</p>",
     {"VERTICAL", "HORIZONTAL", "Either: both are right", "Neither: it depends on the ray's angle"},
     "x = k * WALL_SIZE lines are vertical on the map; vray walks along them, and its hits are VERTICAL."},
    {"The turning matrices", "<p>On the y-down map the kit's clockwiseRotation, "
                             "{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}, turns the player which way on the screen?</p>",
     {"To its left (counter-clockwise as the screen shows it)", "To its right (clockwise as the screen shows it)",
      "It does not turn the player: it moves it", "It depends on playerDir"},
     "The names follow y-up mathematics; with y growing south the same matrix turns the other way, which is why "
     "the left key applies clockwiseRotation."},
    {"Texture flipping", "<p>Why does getTextureColumnNumberForRay count the column from the other end for a "
                         "VERTICAL hit with ray.vec.x &lt; 0?</p>",
     {"Seen looking west, the face's left is at larger y: without the flip its texture shows mirrored",
      "Because the ray has a negative length", "To stay within 0..TEXTURE_SIZE-1",
      "Because horizontal hits are drawn darker"},
     "Each face is textured from its left as the camera sees it; looking west or south, the world's coordinates "
     "run the other way along the face."},
};

static void appendChoice(Text *out, const Choice *choice)
{
    appendQuestionStart(out, "multichoice", choice->name, choice->text, 1, 0.3333333);
    textAppend(out, "    <single>true</single>\n    <shuffleanswers>true</shuffleanswers>\n"
                    "    <answernumbering>abc</answernumbering>\n");
    appendTextElement(out, "    ", "correctfeedback", choice->why);
    appendTextElement(out, "    ", "partiallycorrectfeedback", "");
    appendTextElement(out, "    ", "incorrectfeedback", choice->why);
    for (int o = 0; o < 4; o++) {
        textPrintf(out, "    <answer fraction=\"%d\" format=\"html\">\n      <text>", o == 0 ? 100 : 0);
        appendCdata(out, choice->options[o]);
        textAppend(out, "</text>\n      <feedback format=\"html\"><text></text></feedback>\n    </answer>\n");
    }
    textAppend(out, "  </question>\n");
}

void appendTheoryBank(Text *out, Text *proof, uint64_t seed)
{
    textAppend(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<quiz>\n");
    for (size_t k = 0; k < sizeof KINDS / sizeof KINDS[0]; k++) {
        char path[256];
        snprintf(path, sizeof path, "%s/%s", THEORY_CATEGORY, KINDS[k].category);
        appendCategory(out, path);
        Random random = {seed * 0x9E3779B97F4A7C15ull ^ (0x7e0ull + k * 0x100000001b3ull)};
        for (int i = 0; i < VARIANTS; i++) {
            Variant v;
            do {
                memset(&v, 0, sizeof v);
                KINDS[k].draw(&random, i, &v);
            } while (!mistakesRejected(&v));
            appendNumerical(out, proof, &KINDS[k], i, &v);
        }
    }
    char path[256];
    snprintf(path, sizeof path, "%s/7 Concepts", THEORY_CATEGORY);
    appendCategory(out, path);
    for (size_t c = 0; c < sizeof CHOICES / sizeof CHOICES[0]; c++)
        appendChoice(out, &CHOICES[c]);
    textAppend(out, "</quiz>\n");
}

/*
 * diff.h - a student's run beside the reference's: pictures, a ray table and
 * the likely culprit. The grader compares with a reference run it makes; the
 * student kit with one stored in the kit.
 */
#ifndef GRADER_DIFF_H
#define GRADER_DIFF_H

#include "compare/render.h"
#include "core/text_buffer.h"

typedef struct {
    int agreeing;         /* rays whose hit matches the reference's */
    int firstDiffering;   /* column, or -1 */
    int worstColumn;      /* the largest hit error's column, or -1 */
    double worstError;
    int typesDiffering;
    long scenePixelsDiffering, mapPixelsDiffering;
    const char *culprit;  /* the stage whose function most likely causes the difference, or NULL */
} Comparison;

/*
 * Writes into outDir: student-scene.png, reference-scene.png, diff-scene.png,
 * the same three for the map, and rays.csv; fills *comparison and appends a
 * summary to summary. With withScene FALSE the scenes are written but not
 * compared (a renderer.c still the skeleton's stubs). Returns 0, or -1 with a message.
 */
int writeComparison(const RenderRun *student, const RenderRun *reference, const char *outDir, int withScene,
                    Comparison *comparison, Text *summary, char *error, size_t errorSize);

#endif

/*
 * stored.c - reference runs written to and read from a folder.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "png.h"
#include "compare/png_decode.h"
#include "compare/stored.h"
#include "core/text_buffer.h"
#include "core/paths.h"

const StoredScript STORED_SCRIPTS[] = {
    {"start", "", "the start: facing south from the P cell"},
    {"walk-and-turn", "wwwwwwwwwwaaaaaaaaaa", "ten steps forward, then a 30 degree turn to the left"},
    {"turn-around", "DDDDDDDDDDDDDDDDDDDDDDDDDDDDDDWWWWWWWWdddddddddd", "a half turn right, a run, a turn"},
};
const int STORED_SCRIPT_COUNT = sizeof STORED_SCRIPTS / sizeof STORED_SCRIPTS[0];

static void putVector(Text *out, Vector3f v)
{
    textPrintf(out, " %a %a %a", (double)v.x, (double)v.y, (double)v.z);
}

int writeStoredRun(const char *folder, const char *keys, const RenderRun *run, char *error, size_t errorSize)
{
    if (makeDirectories(folder) != 0) {
        formatText(error, errorSize, "%s: cannot make the folder: %s", folder, strerror(errno));
        return -1;
    }
    Text text = {0};
    const RenderState *state = &run->state;
    textAppend(&text, "state");
    putVector(&text, state->playerPos);
    putVector(&text, state->playerDir);
    putVector(&text, state->viewplaneDir);
    textPrintf(&text, " %a", (double)state->distFromViewplane);
    for (int i = 0; i < 9; i++)
        textPrintf(&text, " %a %a", (double)state->clockwiseRotation[i / 3][i % 3],
                   (double)state->counterClockwiseRotation[i / 3][i % 3]);
    textPrintf(&text, " %d\n", run->framesTotal);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
        textAppend(&text, "ray");
        putVector(&text, run->directions[n]);
        for (int k = 0; k < STEP_KINDS; k++)
            putVector(&text, run->steps[n][k]);
        putVector(&text, run->hits[n].vec);
        textPrintf(&text, " %d\n", (int)run->hits[n].intersectionType);
    }
    char path[PATH_LIMIT];
    int status = 0;
    const char *names[] = {"reference-run.txt", "keys.txt", "reference-scene.png", "reference-map.png"};
    for (int i = 0; i < 4 && status == 0; i++) {
        joinPath(path, sizeof path, folder, names[i]);
        if (i == 0)
            status = writeFileAtomically(path, text.data, text.length);
        else if (i == 1)
            status = writeFileAtomically(path, keys, strlen(keys));
        else
            status = pngWrite(path, i == 2 ? run->scene : run->map, WINDOW_WIDTH, WINDOW_HEIGHT);
        if (status)
            formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
    }
    textFree(&text);
    return status;
}

/* Reads count floats from the text into values; returns the text after them, or NULL. */
static char *readFloats(char *text, float *values, int count)
{
    for (int i = 0; i < count; i++) {
        char *end;
        double value = strtod(text, &end);
        if (end == text)
            return NULL;
        values[i] = (float)value;
        text = end;
    }
    return text;
}

static char *readVector(char *text, Vector3f *v)
{
    float values[3];
    text = text ? readFloats(text, values, 3) : NULL;
    if (text)
        v->x = values[0], v->y = values[1], v->z = values[2];
    return text;
}

static int readPicture(const char *folder, const char *name, uint32_t *pixels, char *error, size_t errorSize)
{
    char path[PATH_LIMIT], why[200] = "";
    joinPath(path, sizeof path, folder, name);
    int width, height;
    uint32_t *image = pngRead(path, &width, &height, why, sizeof why);
    if (!image || width != WINDOW_WIDTH || height != WINDOW_HEIGHT) {
        formatText(error, errorSize, "%s: %s", path, image ? "not a 640x480 picture" : why);
        free(image);
        return -1;
    }
    memcpy(pixels, image, sizeof(uint32_t) * RENDER_PIXELS);
    free(image);
    return 0;
}

int readStoredRun(const char *folder, RenderRun *run, char **keys, char *error, size_t errorSize)
{
    memset(run, 0, sizeof *run);
    char path[PATH_LIMIT];
    formatPath(path, sizeof path, "%s/keys.txt", folder);
    *keys = readWholeFile(path, 1 << 16, NULL);
    formatPath(path, sizeof path, "%s/reference-run.txt", folder);
    char *text = readWholeFile(path, 8 << 20, NULL);
    if (!*keys || !text) {
        formatText(error, errorSize, "%s: the stored reference run is missing or unreadable", folder);
        free(text);
        return -1;
    }
    char *at = strncmp(text, "state", 5) == 0 ? text + 5 : NULL;
    RenderState *state = &run->state;
    at = readVector(at, &state->playerPos);
    at = readVector(at, &state->playerDir);
    at = readVector(at, &state->viewplaneDir);
    at = at ? readFloats(at, &state->distFromViewplane, 1) : NULL;
    for (int i = 0; i < 9 && at; i++) {
        at = readFloats(at, &state->clockwiseRotation[i / 3][i % 3], 1);
        at = at ? readFloats(at, &state->counterClockwiseRotation[i / 3][i % 3], 1) : NULL;
    }
    if (at)
        run->framesTotal = (int)strtol(at, &at, 10);
    for (int n = 0; n < VIEWPLANE_LENGTH && at; n++) {
        at = strstr(at, "\nray");
        at = at ? readVector(at + 4, &run->directions[n]) : NULL;
        for (int k = 0; k < STEP_KINDS && at; k++)
            at = readVector(at, &run->steps[n][k]);
        at = readVector(at, &run->hits[n].vec);
        if (at)
            run->hits[n].intersectionType = (RayType)strtol(at, &at, 10);
    }
    free(text);
    if (!at) {
        formatText(error, errorSize, "%s/reference-run.txt: damaged", folder);
        return -1;
    }
    if (readPicture(folder, "reference-scene.png", run->scene, error, errorSize) != 0 ||
        readPicture(folder, "reference-map.png", run->map, error, errorSize) != 0)
        return -1;
    run->framesPlayed = run->framesTotal;
    run->haveState = run->haveDirections = run->haveSteps = run->haveHits = 1;
    run->haveScene = run->haveMap = run->finished = 1;
    return 0;
}

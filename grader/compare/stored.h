/*
 * stored.h - a reference run kept on disk, for the student kit's comparison:
 * the two pictures as PNGs and the numbers as text.
 *
 *   FOLDER/keys.txt             the key script (one line)
 *   FOLDER/reference-scene.png  FOLDER/reference-map.png
 *   FOLDER/reference-run.txt    "state" then one line per ray: direction, four steps, hit
 */
#ifndef GRADER_STORED_H
#define GRADER_STORED_H

#include "compare/render.h"

/* The key scripts the kit compares with. */
typedef struct {
    const char *name;
    const char *keys;
    const char *what;
} StoredScript;

extern const StoredScript STORED_SCRIPTS[];
extern const int STORED_SCRIPT_COUNT;

int writeStoredRun(const char *folder, const char *keys, const RenderRun *run, char *error, size_t errorSize);

/* Reads a stored run; *keys receives a malloc'd copy of its key script. */
int readStoredRun(const char *folder, RenderRun *run, char **keys, char *error, size_t errorSize);

#endif

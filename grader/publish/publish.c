/*
 * publish.c - writing the public vectors for the student kit (the grader's
 * side of vectors.h). The file is only written once the reference passes
 * every check in it, as read back from the text itself, so the kit can never
 * ship an expected value that the reference solution disagrees with.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "core/files.h"
#include "publish/publish.h"
#include "kit/vectors.h"
#include "core/paths.h"

/* Grades the reference against a set; returns 0 when it gets every check, else -1 with the first failure. */
static int referencePasses(const CheckSet *set, const GradeOptions *grade, const char *reference, char *error,
                           size_t errorSize)
{
    Arena arena = {0};
    GradeResult result;
    int status = gradeSubmission(reference, set, grade, 0, &result, &arena, error, errorSize);
    for (int s = 0; status == 0 && s < STAGE_COUNT; s++)
        for (int c = 0; status == 0 && c < result.stages[s].checkCount; c++) {
            const CheckResult *check = &result.stages[s].checks[c];
            if (!check->passed) {
                formatText(error, errorSize, "the reference fails the public check %s: %s", check->check->id,
                           check->message ? check->message : "");
                status = -1;
            }
        }
    if (status == 0 || result.build.workDir[0])
        freeGradeResult(&result);
    arenaFree(&arena);
    return status;
}

int writePublicVectors(const char *path, const CheckSet *set, const GradeOptions *grade, const char *repoRoot,
                       char *error, size_t errorSize)
{
    char reference[PATH_LIMIT], draft[PATH_LIMIT];
    formatPath(reference, sizeof reference, "%s/reference", repoRoot);
    formatPath(draft, sizeof draft, "%s.draft", path);
    Text text = {0};
    formatPublicVectors(set, &text);
    int status = writeFileAtomically(draft, text.data, text.length);
    if (status != 0)
        formatText(error, errorSize, "cannot write %s: %s", draft, strerror(errno));
    Arena arena = {0};
    CheckSet reread;
    initCheckSet(&reread, &arena);
    if (status == 0)
        status = readPublicVectors(draft, &reread, error, errorSize);
    if (status == 0)
        status = referencePasses(&reread, grade, reference, error, errorSize);
    if (status == 0 && rename(draft, path) != 0) {
        formatText(error, errorSize, "cannot write %s: %s", path, strerror(errno));
        status = -1;
    }
    if (status != 0)
        unlink(draft);
    else
        printf("wrote %s: %d checks, %zu bytes; the reference passes every one\n", path, reread.count, text.length);
    textFree(&text);
    arenaFree(&arena);
    return status;
}

/*
 * moodle.c - the quiz writer's command line (make moodle SEED=N):
 *
 *   moodle-quizzes --seed N --out DIR [--root REPO] [--theory-proof FILE]
 *
 * writes DIR/ray-caster-programming.xml and DIR/ray-caster-theory.xml, the
 * two Moodle question banks, from the repository at REPO (default: the
 * current folder). The same seed gives the same files, byte for byte.
 * --theory-proof also writes every numerical variant's answer, tolerance
 * and known mistakes, one a line, for the tests (tests/quiz).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/files.h"
#include "quiz/quiz.h"

static int usage(const char *message)
{
    fprintf(stderr, "moodle-quizzes: %s\nusage: moodle-quizzes --seed N --out DIR [--root REPO] "
                    "[--theory-proof FILE]\n", message);
    return 2;
}

static int parseSeed(const char *text, uint64_t *seed)
{
    char *end;
    errno = 0;
    if (!*text || *text == '-')
        return -1;
    unsigned long long value = strtoull(text, &end, 10);
    if (errno || *end)
        return -1;
    *seed = value;
    return 0;
}

static int writeText(const char *directory, const char *name, const Text *text)
{
    char path[4096];
    snprintf(path, sizeof path, "%s%s%s", directory, *directory ? "/" : "", name);
    if (writeFileAtomically(path, text->data ? text->data : "", text->length) != 0) {
        fprintf(stderr, "moodle-quizzes: cannot write %s: %s\n", path, strerror(errno));
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *seedText = NULL, *out = NULL, *root = ".", *proofPath = NULL;
    for (int i = 1; i < argc; i++) {
        const char **field = strcmp(argv[i], "--seed") == 0 ? &seedText
                           : strcmp(argv[i], "--out") == 0 ? &out
                           : strcmp(argv[i], "--root") == 0 ? &root
                           : strcmp(argv[i], "--theory-proof") == 0 ? &proofPath : NULL;
        if (!field)
            return usage("unknown argument");
        if (i + 1 >= argc)
            return usage("an option lacks its value");
        *field = argv[++i];
    }
    uint64_t seed;
    if (!seedText || !out)
        return usage("give --seed and --out");
    if (parseSeed(seedText, &seed) != 0)
        return usage("the seed must be a whole number");
    KitSources kit;
    if (readKitSources(root, &kit) != 0)
        return 1;
    if (makeDirectories(out) != 0) {
        fprintf(stderr, "moodle-quizzes: cannot make %s: %s\n", out, strerror(errno));
        return 1;
    }
    Text programming = {0}, theory = {0}, proof = {0};
    appendProgrammingBank(&programming, &kit, seed);
    appendTheoryBank(&theory, proofPath ? &proof : NULL, seed);
    int failed = writeText(out, "ray-caster-programming.xml", &programming) != 0 ||
                 writeText(out, "ray-caster-theory.xml", &theory) != 0 ||
                 (proofPath && writeText("", proofPath, &proof) != 0);
    textFree(&programming);
    textFree(&theory);
    textFree(&proof);
    freeKitSources(&kit);
    return failed ? 1 : 0;
}

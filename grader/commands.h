/*
 * commands.h - what build/grade does, one function a command: grading one
 * submission, a class, merging shards, comparing with the reference, finding
 * similar submissions, listing the checks, and make dist's two writers.
 * grade.c reads the options and picks the command from its COMMANDS table.
 */
#ifndef GRADER_COMMANDS_H
#define GRADER_COMMANDS_H

#include "grading/grading.h"
#include "reports/formats.h"

/* --shard K/N: slice index of count, 0 of 0 for the whole class. */
typedef struct {
    int index, count;
} Slice;

typedef struct {
    const ReportFormat *format;
    int stage;
    int parts, partGiven;
    unsigned long long seed;
    const char *schemePath;
    int showOutput;
    const char *batchDir, *compareDir, *outDir, *keys, *mapPath, *vectorsPath, *dir, *reportDir, *fixturesPath;
    const char *seedFile;
    int seedGiven, revealHidden, publicCases;
    Slice shard;
    int merging, mergeCount;
    const char **mergeDirs;
    int jobs, force, listChecks, timings;
    int frames, similarity, thresholdGiven;
    double similarityThreshold;
    const char **dirs;     /* every DIR given: --similarity takes several */
    int dirCount;
} Options;

/* What a command is given: the options, where the grader is, the checks and how to grade them. */
typedef struct {
    const Options *options;
    const char *here, *root, *kit;
    const CheckSet *set;
    const GradeOptions *grade;
    Arena *arena;
    char scratch[PATH_LIMIT]; /* a scratch folder the command made, which main removes */
    char error[1024];
} Run;

/* The commands of grade's COMMANDS table: each returns 0, 2 for a bad argument, or -1 with its message in
   run->error. */
int gradeOne(Run *run);
int gradeClass(Run *run);
int mergeShards(Run *run);
int compareWithReference(Run *run);
int findSimilarSubmissions(Run *run);
int listChecks(Run *run);
int writeVectors(Run *run);
int writeFixtures(Run *run);

#endif

/*
 * summary.h - a class's numbers, worked out once from the marks each
 * submission's marks.txt holds: the means and full marks of each stage, the
 * statuses, how often each check failed (and the hints it gave), and the
 * histogram of totals. summary.txt and index.html are both written from
 * them, so the two can never disagree.
 */
#ifndef GRADER_BATCH_SUMMARY_H
#define GRADER_BATCH_SUMMARY_H

#include "core/functions.h"
#include "core/text_buffer.h"

#define STATUS_KINDS 5
#define HISTOGRAM_BINS_LIMIT 20   /* a bin per mark up to this many marks... */
#define HISTOGRAM_BINS_DEFAULT 10 /* ...and this many bins above it */
_Static_assert(HISTOGRAM_BINS_DEFAULT <= HISTOGRAM_BINS_LIMIT, "binCounts holds every bin");
#define FAILING_CHECKS_SHOWN 12   /* summary.txt's and index.html's list of the most common */
#define MARKS_RECORD_LIMIT (256 * 1024) /* the largest marks.txt read */

extern const char *const SUBMISSION_STATUSES[STATUS_KINDS]; /* graded no-files compile-error timeout crashed */

/* One submission's marks, as the batch read them back from its marks.txt. */
typedef struct {
    const char *name;             /* the folder's name, as marks.csv has it */
    const char *source;           /* the submission's folder */
    const char *reportDir;        /* OUT/NAME: its reports */
    const char *status;
    const char *studentId, *studentName; /* who it is, when the class download says ("" if not) */
    const char *late;             /* "yes" or "no" when the class download says, "" if not */
    double scores[STAGE_COUNT], maxes[STAGE_COUNT], total, max;
    int haveMarks;                /* FALSE when it could not be graded */
} ClassMember;

typedef struct {
    char *hint;
    int count;
} HintCount;

typedef struct {
    char *name;                   /* "stage check name", as marks.txt says it */
    int count;                    /* submissions that failed it */
    HintCount *hints;             /* what they were told, the most often first */
    int hintCount;
} FailureCount;

typedef struct {
    const char *dir;              /* the class's folder */
    unsigned long long seed;
    int parts;                    /* the parts graded (PART_ flags): only their stages are shown */
    const ClassMember *members;
    int count, graded, upToDate;
    double max;                   /* the most marks a submission can get */
    double stageMean[STAGE_COUNT], stageMax[STAGE_COUNT], stageFullPercent[STAGE_COUNT];
    double totalMean;
    int statusCounts[STATUS_KINDS];
    int graderErrors;             /* submissions with no marks */
    FailureCount *failures;       /* the most often failed first */
    int failureCount;
    int bins;
    double binWidth;
    int binCounts[HISTOGRAM_BINS_LIMIT];
} ClassSummary;

/* Works out the class's numbers (reading each graded member's marks.txt for the failures). */
void summarizeClass(const ClassMember *members, int count, const char *dir, unsigned long long seed, int upToDate,
                    ClassSummary *summary);

/* Appends summary.txt. */
void writeSummaryText(const ClassSummary *summary, Text *out);

/* How many submissions failed the check of that stage and name. */
int failuresOfCheck(const ClassSummary *summary, const char *stage, const char *name);

void freeClassSummary(ClassSummary *summary);

#endif

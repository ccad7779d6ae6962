/*
 * formats.h - every format a graded submission is written in, one row each in
 * REPORT_FORMATS: its name, its writer, whether students read it, and its file
 * in a report folder. grade --format, the kit's ./check --format, --report-dir
 * and each submission's folder in a batch all come from the table, and so do
 * their --help and usage errors: adding a format is a row and its writer.
 */
#ifndef GRADER_FORMATS_H
#define GRADER_FORMATS_H

#include "reports/reports.h"

/* What a writer is given besides the result. */
typedef struct {
    const TextReportOptions *text; /* the text report's colours, output and hint */
    int revealHidden;              /* the reports students read show the hidden cases too */
} ReportSettings;

typedef void ReportWriter(const GradeResult *result, const ReportSettings *settings, Text *out);

/* Where a format is offered: a bit each. */
enum {
    FORMAT_FOR_GRADE = 1,      /* grade --format NAME */
    FORMAT_FOR_SELF_CHECK = 2  /* the kit's ./check --format NAME */
};

typedef struct {
    const char *name;
    ReportWriter *write;
    int forPeople;          /* a report to read (colours, notes), not for a program */
    int studentsRead;       /* what students see: a hidden case's inputs and answers left out unless revealed */
    const char *fileName;   /* its file in a report folder (--report-dir, each submission of a batch), or NULL */
    unsigned offered;       /* FORMAT_FOR_ bits; 0 for one that only a report folder holds */
    const char *about;      /* what --help says of it */
} ReportFormat;

extern const ReportFormat REPORT_FORMATS[];
extern const int REPORT_FORMAT_COUNT;

/* The format where (a FORMAT_FOR_ bit) uses when none is asked for: its first. */
const ReportFormat *defaultReportFormat(unsigned where);

/* The format of that name offered where (a FORMAT_FOR_ bit), or NULL. */
const ReportFormat *findReportFormat(const char *name, unsigned where);

/* --format's parse functions (an OptionParser, options.h): a const ReportFormat * of grade's, or of ./check's. */
int parseGradeFormat(const char *value, void *format, char *takes, size_t takesSize);
int parseSelfCheckFormat(const char *value, void *format, char *takes, size_t takesSize);

/*
 * Writes the names of the formats offered where (and, when studentsRead is 0
 * or 1, only those whose studentsRead is that; -1 for all) into text, between
 * them separator, before the last one last: "text|json" or "text, json or ...".
 */
void nameReportFormats(unsigned where, int studentsRead, const char *separator, const char *last, char *text,
                       size_t size);

/* Writes --format's help of the formats offered where: one line each, then what students are not shown. */
void describeReportFormats(unsigned where, char *text, size_t size);

/* Writes --report-dir's help: the file each format has in a report folder. */
void describeReportFolder(char *text, size_t size);

#endif

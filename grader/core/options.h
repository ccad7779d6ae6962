/*
 * options.h - a program's command line from one table of its options.
 *
 * Each option is one entry (its name, its value's name, its help and the
 * field it sets), and everything about options comes from that table: the
 * parsing, --help's list of options, and the one-line usage errors (an
 * unknown option, a missing value, a value its check refuses). Adding an
 * option is adding an entry. grade, ./check and make compare use it.
 */
#ifndef GRADER_OPTIONS_H
#define GRADER_OPTIONS_H

#include <stddef.h>
#include <stdio.h>

typedef enum {
    OPTION_FLAG,    /* no value; sets its int field to 1 */
    OPTION_TEXT,    /* a value, kept as it is in its const char * field */
    OPTION_PARSED,  /* a value, checked and stored by its parse function */
    OPTION_HELP,    /* prints --help and stops */
    OPTION_HEADING  /* not an option: a heading of --help's list (its help) */
} OptionKind;

/*
 * Checks an option's value and stores it in field. Returns 0, or -1 after
 * writing what the option takes into takes ("a whole number"), which the
 * error shows as "--seed takes a whole number, not -4".
 */
typedef int OptionParser(const char *value, void *field, char *takes, size_t takesSize);

/* A parse function's refusal: writes what the option takes into takes, and returns -1. */
int refuseValue(char *takes, size_t takesSize, const char *what);

typedef struct {
    OptionKind kind;
    const char *name;      /* "--seed", or "-j" */
    const char *alias;     /* another spelling ("-h" for --help), or NULL */
    const char *value;     /* the value's name in --help ("N"): every TEXT and PARSED option has one */
    OptionParser *parse;   /* PARSED: checks the value and stores it in field */
    void *field;           /* FLAG: an int; TEXT: a const char *; PARSED: what parse fills */
    int *given;            /* when not NULL, one more each time the option is given */
    const char *help;      /* what --help says of it; each "\n" starts another line */
} Option;

/* What a program says about itself, around its options. */
typedef struct {
    const char *name;        /* "grade": every error message starts with it */
    const char *afterError;  /* what follows an error's line: "\n" and the usage, or " (try --help)\n" */
    const char *about;       /* --help before the options: what it does, its usage */
    const char *closing;     /* --help after the options: its exit statuses, or NULL */
} Program;

/* An argument that does not start with '-': a folder, say. */
typedef void TakeArgument(const char *argument, void *context);

typedef struct {
    const Program *program;
    const Option *options;
    size_t count;
    TakeArgument *takeArgument;  /* NULL: such an argument is a usage error */
    void *context;               /* what takeArgument is given */
} CommandLine;

enum { OPTIONS_READ = 0, OPTIONS_HELP_SHOWN = 1, OPTIONS_REFUSED = 2 };

/*
 * Reads argv[1..argc-1] in order into the options' fields (which hold their
 * defaults already). A value is the next argument, whatever it looks like.
 * Returns OPTIONS_READ, OPTIONS_HELP_SHOWN after printing --help on stdout,
 * or OPTIONS_REFUSED (2, the exit status of a usage error) after one error
 * line on stderr (and the program's afterError).
 */
int readCommandLine(const CommandLine *line, int argc, char **argv);

/* Writes --help: the program's about, each option of the table under its heading, the closing. */
void writeHelp(const CommandLine *line, FILE *out);

/* Prints "NAME: " and the message on stderr, then the program's afterError. Returns 2, a usage error's status. */
int refuseUsage(const Program *program, const char *format, ...) __attribute__((format(printf, 2, 3)));

#endif

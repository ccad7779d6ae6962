/*
 * options.c - reading a command line with a table of options, and writing
 * its --help from the same table.
 */
#include "core/options.h"

#include <assert.h>
#include <stdarg.h>
#include <string.h>

/* --help's descriptions start in this column; a longer option has its own line. */
#define HELP_COLUMN 19

int refuseUsage(const Program *program, const char *format, ...)
{
    va_list arguments;
    fprintf(stderr, "%s: ", program->name);
    va_start(arguments, format);
    vfprintf(stderr, format, arguments);
    va_end(arguments);
    fputs(program->afterError, stderr);
    return OPTIONS_REFUSED;
}

int refuseValue(char *takes, size_t takesSize, const char *what)
{
    snprintf(takes, takesSize, "%s", what);
    return -1;
}

/* Asserts what the table must hold for the option's kind: a mistake in it shows on the first run. */
static void assertWellFormed(const Option *option)
{
    int valued = option->kind == OPTION_TEXT || option->kind == OPTION_PARSED;
    assert(option->help);
    if (option->kind == OPTION_HEADING)
        return;
    assert(option->name && option->name[0] == '-');
    assert(!option->alias || option->alias[0] == '-');
    assert(valued == (option->value != NULL));
    assert((option->kind == OPTION_PARSED) == (option->parse != NULL));
    assert(option->kind == OPTION_HELP || option->field);
    (void)valued;
}

/* Returns the option spelled arg, or NULL. */
static const Option *findOption(const CommandLine *line, const char *arg)
{
    for (size_t i = 0; i < line->count; i++) {
        const Option *option = &line->options[i];
        if (option->kind != OPTION_HEADING &&
            (strcmp(arg, option->name) == 0 || (option->alias && strcmp(arg, option->alias) == 0)))
            return option;
    }
    return NULL;
}

/* Applies one option given as arg, with its value when it takes one. Returns OPTIONS_ codes. */
static int applyOption(const CommandLine *line, const Option *option, const char *arg, const char *value)
{
    char takes[400] = "";
    switch (option->kind) {
    case OPTION_FLAG: *(int *)option->field = 1; break;
    case OPTION_TEXT: *(const char **)option->field = value; break;
    case OPTION_PARSED:
        if (option->parse(value, option->field, takes, sizeof takes) != 0)
            return refuseUsage(line->program, "%s takes %s, not %s", arg, takes, value);
        break;
    case OPTION_HELP: writeHelp(line, stdout); return OPTIONS_HELP_SHOWN;
    case OPTION_HEADING: break;
    }
    if (option->given)
        ++*option->given;
    return OPTIONS_READ;
}

int readCommandLine(const CommandLine *line, int argc, char **argv)
{
    for (size_t i = 0; i < line->count; i++)
        assertWellFormed(&line->options[i]);
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i];
        if (arg[0] != '-' && line->takeArgument) {
            line->takeArgument(arg, line->context);
            continue;
        }
        const Option *option = findOption(line, arg);
        if (!option)
            return refuseUsage(line->program, "%s %s", arg[0] == '-' ? "unknown option" : "unexpected argument", arg);
        const char *value = NULL;
        if (option->value) {
            if (i + 1 >= argc)
                return refuseUsage(line->program, "%s needs a value", arg);
            value = argv[++i];
        }
        int applied = applyOption(line, option, arg, value);
        if (applied != OPTIONS_READ)
            return applied;
    }
    return OPTIONS_READ;
}

/* Writes text with each line after the first indented to the help column. */
static void writeIndented(const char *text, FILE *out)
{
    for (const char *line = text; *line;) {
        size_t length = strcspn(line, "\n");
        fwrite(line, 1, length, out);
        fputc('\n', out);
        line += length;
        if (*line == '\n' && *++line)
            fprintf(out, "%*s", HELP_COLUMN, "");
    }
}

void writeHelp(const CommandLine *line, FILE *out)
{
    fputs(line->program->about, out);
    for (size_t i = 0; i < line->count; i++) {
        const Option *option = &line->options[i];
        if (option->kind == OPTION_HEADING) {
            fprintf(out, "\n%s\n", option->help);
            continue;
        }
        char label[200];
        int width = snprintf(label, sizeof label, "  %s%s%s%s%s", option->alias ? option->alias : "",
                             option->alias ? ", " : "", option->name, option->value ? " " : "",
                             option->value ? option->value : "");
        if (width < HELP_COLUMN)
            fprintf(out, "%-*s", HELP_COLUMN, label);
        else
            fprintf(out, "%s\n%*s", label, HELP_COLUMN, "");
        writeIndented(option->help, out);
    }
    if (line->program->closing)
        fprintf(out, "\n%s", line->program->closing);
}

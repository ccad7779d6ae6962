/*
 * symbols.c - what each compiled file defines and uses.
 *
 * From each object's symbol table: the names a file uses that nothing
 * defines (each gets a stand-in, so only the functions using it fail), the
 * kit's provided functions a 2015 file carries, and, for every graded
 * function, whether a probe can call the student's version.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>
#include "compile/builder.h"
#include "core/paths.h"
#include "core/text_buffer.h"

/* TRUE when a name could be a C identifier (only those can be given a stand-in). */
static int isIdentifier(const char *name)
{
    if (!*name || (*name >= '0' && *name <= '9'))
        return 0;
    for (const char *c = name; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_'))
            return 0;
    return 1;
}

static int definedByAnotherFile(const Build *build, StudentFileId self, const char *name)
{
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        const ObjectSymbol *symbol = f == (int)self ? NULL : findSymbol(&build->files[f].symbols, name);
        if (symbol && symbol->defined && symbol->binding != SYMBOL_LOCAL)
            return 1;
    }
    return 0;
}

/*
 * A name the file uses that nothing defines (not the kit, not the C library,
 * not the student's other files) would stop the whole library from loading.
 * Each gets a stand-in of zeroed memory, so that only the functions using it
 * fail (a call to it faults). Writes the stand-ins' source; returns how many.
 */
int writeStandIns(Builder *builder, Job *job, char *path, size_t size)
{
    FileBuild *result = &builder->build->files[job->file];
    FILE *file = NULL;
    int count = 0;
    char base[32];
    baseName(job->file, base, sizeof base);
    formatPath(path, size, "%s/%s-stand-ins.c", builder->build->workDir, base);
    for (size_t i = 0; i < result->symbols.count; i++) {
        const ObjectSymbol *symbol = &result->symbols.symbols[i];
        const char *name = symbol->name;
        if (symbol->defined || !isIdentifier(name) || findStudentFunction(name) >= 0 || isProvidedName(name) ||
            dlsym(RTLD_DEFAULT, name) || definedByAnotherFile(builder->build, job->file, name) ||
            strncmp(name, "_GLOBAL_OFFSET_TABLE_", 21) == 0)
            continue;
        if (!file && !(file = fopen(path, "w")))
            return 0;
        fprintf(file, "char %s[256] __attribute__((aligned(16)));\n", name);
        size_t used = strlen(result->undefinedNames);
        formatText(result->undefinedNames + used, sizeof result->undefinedNames - used, "%s%s", used ? ", " : "",
                   name);
        count++;
    }
    if (file && fclose(file) != 0)
        return 0;
    return count;
}

/* Lists the kit's provided functions the file defines itself: files written against the 2015 kit carry them
   (and its globals, which a file may define as well, as every 2015 file did). */
void noteProvidedCopies(FileBuild *result)
{
    result->providedNames[0] = '\0';
    for (size_t i = 0; i < result->symbols.count; i++) {
        const ObjectSymbol *symbol = &result->symbols.symbols[i];
        if (symbol->defined && symbol->binding != SYMBOL_LOCAL && symbol->kind == SYMBOL_FUNCTION &&
            isProvidedName(symbol->name) && findSymbol(&result->symbols, symbol->name) == symbol)
            appendName(result->providedNames, sizeof result->providedNames, symbol->name);
    }
}

/* Decides, for every function, whether a probe can call the student's version, and if not why. */
void findFunctions(Build *build)
{
    for (int f = 0; f < FUNCTION_COUNT; f++) {
        const StudentFunction *function = &STUDENT_FUNCTIONS[f];
        const FileBuild *home = &build->files[function->file];
        const char *fileName = STUDENT_FILE_NAMES[function->file];
        char *problem = build->functionProblem[f];
        problem[0] = '\0';
        if (home->outcome == FILE_NOT_SUBMITTED)
            continue;
        if (home->outcome == FILE_FAILED || home->outcome == FILE_REFUSED) {
            formatText(problem, BUILD_REASON_LIMIT, "%s", home->reason);
            continue;
        }
        if (home->madeStatic & (1ul << f)) {
            formatText(problem, BUILD_REASON_LIMIT,
                       "%s is declared static, so nothing outside its file can call it: remove 'static'",
                       function->name);
            continue;
        }
        if (home->renamed & (1ul << f)) {
            formatText(problem, BUILD_REASON_LIMIT,
                     "%s has a different signature from the kit's, which is %s; the grader cannot call it",
                     function->name, function->signature);
            continue;
        }
        int found = 0, isStatic = 0;
        for (int file = 0; file < STUDENT_FILE_COUNT && !found; file++) {
            const FileBuild *candidate = &build->files[file];
            if (candidate->outcome != FILE_COMPILED)
                continue;
            const ObjectSymbol *symbol = findSymbol(&candidate->symbols, function->name);
            if (symbol && symbol->defined && symbol->binding != SYMBOL_LOCAL)
                found = 1;
            else if (symbol && symbol->defined)
                isStatic = 1;
        }
        if (found)
            continue;
        if (isStatic)
            formatText(problem, BUILD_REASON_LIMIT,
                     "%s is declared static, so nothing outside its file can call it: remove 'static'",
                     function->name);
        else
            formatText(problem, BUILD_REASON_LIMIT, "%s is not defined in %s", function->name, fileName);
    }
}

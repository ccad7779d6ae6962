/*
 * renames.c - kit names a student's file declares differently from the kit.
 *
 * A file that declares a kit function with another type, or static, does not
 * compile against the kit's headers. Its compiler messages name each such
 * function; the file is compiled again with a prelude that renames the
 * student's versions out of the way (NAME__with_other_signature), so the rest
 * of the file still counts, and the report says which functions the grader
 * cannot call and why.
 */
#include <stdio.h>
#include <string.h>
#include "compile/builder.h"
#include "core/paths.h"

/* Writes a header that includes the kit's headers and renames the functions whose types clash. */
int writeRenamingPrelude(const Builder *builder, const Job *job, char *path, size_t size)
{
    char base[32];
    baseName(job->file, base, sizeof base);
    formatPath(path, size, "%s/%s-prelude.h", builder->build->workDir, base);
    FILE *file = fopen(path, "w");
    if (!file)
        return -1;
    fputs("/* Written by the grader: the kit's declarations first, then the student's own\n"
          "   versions of these names kept apart, because their types differ from the kit's. */\n"
          "#include \"373gfx.h\"\n#include \"373assignment.h\"\n#include \"linalg.h\"\n#include \"player.h\"\n"
          "#include \"raycaster.h\"\n#include \"renderer.h\"\n#include \"map.h\"\n", file);
    for (int i = 0; i < job->renameCount; i++)
        fprintf(file, "#define %s %s__with_other_signature\n", job->renames[i], job->renames[i]);
    return fclose(file);
}

/*
 * Finds, in compiler messages, names from the kit's headers that the
 * student's file declares differently: with other types, or static. Adds
 * new ones to the job; returns how many it added.
 */
int noteConflictingTypes(Job *job, const char *messages)
{
    static const char *const markers[] = {"conflicting types for '", "static declaration of '"};
    int added = 0;
    for (int kind = 0; kind < 2; kind++) {
        for (const char *at = messages; at && (at = strstr(at, markers[kind]));) {
            at += strlen(markers[kind]);
            size_t length = strcspn(at, "'");
            char name[64];
            if (length == 0 || length >= sizeof name)
                continue;
            memcpy(name, at, length);
            name[length] = '\0';
            if (findStudentFunction(name) < 0 && !isProvidedName(name))
                continue;
            int known = 0;
            for (int i = 0; i < job->renameCount; i++)
                known |= strcmp(job->renames[i], name) == 0;
            if (!known && job->renameCount < MAX_RENAMES) {
                job->renamedForStatic[job->renameCount] = (char)kind;
                strcpy(job->renames[job->renameCount++], name);
                added++;
            }
        }
    }
    return added;
}

void recordRenames(const Job *job, FileBuild *result)
{
    result->renamed = result->madeStatic = 0;
    result->renamedNames[0] = result->staticNames[0] = '\0';
    for (int i = 0; i < job->renameCount; i++) {
        int function = findStudentFunction(job->renames[i]);
        int isStatic = job->renamedForStatic[i];
        if (function >= 0)
            *(isStatic ? &result->madeStatic : &result->renamed) |= 1ul << function;
        if (isStatic)
            appendName(result->staticNames, sizeof result->staticNames, job->renames[i]);
        else
            appendName(result->renamedNames, sizeof result->renamedNames, job->renames[i]);
    }
}

/*
 * locate.c - the search of locate.h: the top first, then folders down to
 * SEARCH_DEPTH, then a single archive at the top (and the same search inside
 * it).
 */
#define _GNU_SOURCE
#include <ctype.h>
#include <dirent.h>
#include <stdlib.h>
#include <errno.h>
#include <ftw.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "intake/archive.h"
#include "core/files.h"
#include "core/functions.h"
#include "intake/locate.h"
#include "core/text_buffer.h"

#define SEARCH_DEPTH 3
#define LISTED 4 /* folders or archives named in a note */

int isIgnoredName(const char *name)
{
    return name[0] == '.' || strcmp(name, "__MACOSX") == 0;
}

#define RENAMED_LIMIT (8u << 20) /* as a flat file's: the compiler takes 1 MiB */

/* TRUE when text ends with end, in any case; *stem is then its length without it. */
static int endsWithAnyCase(const char *text, size_t length, const char *end, size_t *stem)
{
    size_t endLength = strlen(end);
    if (length < endLength || strncasecmp(text + length - endLength, end, endLength) != 0)
        return 0;
    *stem = length - endLength;
    return 1;
}

int recognizeStudentFile(const char *name, long *upload, int *renamed)
{
    size_t length = strlen(name), stem;
    int addedTxt = endsWithAnyCase(name, length, ".txt", &stem);
    if (addedTxt)
        length = stem;
    if (!endsWithAnyCase(name, length, ".c", &length))
        return -1;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        size_t base = strlen(STUDENT_FILE_NAMES[f]) - 2; /* without ".c" */
        if (length < base || strncasecmp(name, STUDENT_FILE_NAMES[f], base) != 0)
            continue;
        const char *rest = name + base, *end = name + length;
        int sameCase = strncmp(name, STUDENT_FILE_NAMES[f], base) == 0 && strncmp(end, ".c", 2) == 0;
        char *after;
        if (rest == end) {
            *upload = 0;
            *renamed = addedTxt || !sameCase;
            return f;
        }
        /* "-N" (Canvas's later upload), " (N)" or "(N)" (a browser's). */
        int dash = rest[0] == '-', paren = rest[0] == '(' || (rest[0] == ' ' && rest[1] == '(');
        const char *digits = dash ? rest + 1 : paren ? strchr(rest, '(') + 1 : NULL;
        if (!digits || !isdigit((unsigned char)*digits))
            continue;
        long n = strtol(digits, &after, 10);
        if ((dash && after == end) || (paren && *after == ')' && after + 1 == end)) {
            *upload = n;
            *renamed = addedTxt || !sameCase || paren;
            return f;
        }
    }
    return -1;
}

int holdsStudentFiles(const char *dir)
{
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        char path[PATH_LIMIT];
        struct stat status;
        joinPath(path, sizeof path, dir, STUDENT_FILE_NAMES[f]);
        if (lstat(path, &status) == 0)
            return 1;
    }
    return 0;
}

static int removeOne(const char *path, const struct stat *status, int kind, struct FTW *where)
{
    (void)status;
    (void)where;
    return (kind == FTW_DP ? rmdir(path) : unlink(path)) == 0 || errno == ENOENT ? 0 : -1;
}

int removeTree(const char *path)
{
    struct stat status;
    if (lstat(path, &status) != 0)
        return errno == ENOENT ? 0 : -1;
    return nftw(path, removeOne, 32, FTW_DEPTH | FTW_PHYS);
}

typedef struct {
    const char *top;         /* the folder searched, whose name the note leaves out */
    char found[LISTED][PATH_LIMIT];
    int count;
} Search;

/* Records every folder below dir (to `depth` more levels) that holds student files; not below those. */
static void searchFolders(Search *search, const char *dir, int depth)
{
    DIR *folder = depth > 0 ? opendir(dir) : NULL;
    struct dirent *item;
    while (folder && (item = readdir(folder)) != NULL) {
        if (isIgnoredName(item->d_name))
            continue;
        char path[PATH_LIMIT];
        struct stat status;
        if (formatPath(path, sizeof path, "%s/%s", dir, item->d_name) < 0 || lstat(path, &status) != 0 ||
            !S_ISDIR(status.st_mode))
            continue;
        if (holdsStudentFiles(path)) {
            if (search->count < LISTED)
                formatText(search->found[search->count], PATH_LIMIT, "%s", path);
            search->count++;
        } else {
            searchFolders(search, path, depth - 1);
        }
    }
    if (folder)
        closedir(folder);
}

/* The part of path below top, for notes: "raycaster/src". */
static const char *below(const char *path, const char *top)
{
    size_t length = strlen(top);
    return strncmp(path, top, length) == 0 && path[length] == '/' ? path + length + 1 : path;
}

/* Looks in dir and below; `where` words the place in notes ("in the submission", "inside a.zip"). */
static void searchFrom(const char *dir, const char *where, LocatedSubmission *located, int *found)
{
    *found = 1;
    formatPath(located->dir, sizeof located->dir, "%s", dir);
    if (holdsStudentFiles(dir))
        return;
    Search search = {dir, {{0}}, 0};
    searchFolders(&search, dir, SEARCH_DEPTH);
    if (search.count == 1) {
        formatPath(located->dir, sizeof located->dir, "%s", search.found[0]);
        formatText(located->note, sizeof located->note, "graded the files in %s/ %s (not at its top)",
                   below(search.found[0], dir), where);
        return;
    }
    if (search.count > 1) {
        Text names = {0};
        for (int i = 0; i < search.count && i < LISTED; i++)
            textPrintf(&names, "%s%s/", i ? ", " : "", below(search.found[i], dir));
        formatText(located->note, sizeof located->note, "no student files at the top %s, and %d folders hold some "
                   "(%s%s): none was graded, as it is not clear which is meant", where, search.count, names.data,
                   search.count > LISTED ? ", ..." : "");
        textFree(&names);
        return;
    }
    *found = 0;
}

/* The archives at the top of dir (up to LISTED of their names), and how many there are. */
static int findArchives(const char *dir, char names[LISTED][256])
{
    DIR *folder = opendir(dir);
    struct dirent *item;
    int count = 0;
    while (folder && (item = readdir(folder)) != NULL) {
        char path[PATH_LIMIT];
        struct stat status;
        if (isIgnoredName(item->d_name) || !isArchiveName(item->d_name) ||
            formatPath(path, sizeof path, "%s/%s", dir, item->d_name) < 0 || lstat(path, &status) != 0 ||
            !S_ISREG(status.st_mode))
            continue;
        if (count < LISTED)
            formatText(names[count], 256, "%s", item->d_name);
        count++;
    }
    if (folder)
        closedir(folder);
    return count;
}

/* Unpacks the archive and searches it; the note says what came of it. */
static void searchArchive(const char *archive, const char *shownName, const char *scratch,
                          LocatedSubmission *located)
{
    char reason[700], where[400];
    formatPath(located->dir, sizeof located->dir, "%s", scratch);
    if (unpackArchive(archive, scratch, &SUBMISSION_ARCHIVE_LIMITS, reason, sizeof reason) != 0) {
        /* Nothing of a refused archive is graded, not even what came out before the refusal. */
        removeTree(scratch);
        mkdir(scratch, 0755);
        formatText(located->note, sizeof located->note, "%s was not opened: %s", shownName, reason);
        return;
    }
    formatText(where, sizeof where, "inside %s", shownName);
    int found;
    searchFrom(scratch, where, located, &found);
    if (found && !located->note[0])
        formatText(located->note, sizeof located->note, "graded the files inside %s", shownName);
    else if (!found)
        formatText(located->note, sizeof located->note, "%s holds none of linalg.c, player.c, raycaster.c, "
                   "renderer.c", shownName);
}

/* The renamed student files at the top of dir, for those it lacks: one each, or none where two could be meant. */
typedef struct {
    char names[STUDENT_FILE_COUNT][256];
    int candidates[STUDENT_FILE_COUNT];
    int found;
    int irregular;            /* a student file there is a link or a special file */
} Renamed;

static void findRenamed(const char *dir, Renamed *renamed)
{
    memset(renamed, 0, sizeof *renamed);
    DIR *folder = opendir(dir);
    struct dirent *item;
    while (folder && (item = readdir(folder)) != NULL) {
        char path[PATH_LIMIT], exact[PATH_LIMIT];
        struct stat status;
        long upload;
        int isRenamed, f = isIgnoredName(item->d_name) ? -1 : recognizeStudentFile(item->d_name, &upload, &isRenamed);
        if (f < 0 || !isRenamed || formatPath(path, sizeof path, "%s/%s", dir, item->d_name) < 0 ||
            lstat(path, &status) != 0 || !S_ISREG(status.st_mode))
            continue;
        joinPath(exact, sizeof exact, dir, STUDENT_FILE_NAMES[f]);
        if (lstat(exact, &status) == 0)
            continue; /* the file itself is there: it is graded, and this is not */
        if (renamed->candidates[f]++ == 0)
            formatText(renamed->names[f], sizeof renamed->names[f], "%s", item->d_name);
    }
    if (folder)
        closedir(folder);
    for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
        char exact[PATH_LIMIT];
        struct stat status;
        joinPath(exact, sizeof exact, dir, STUDENT_FILE_NAMES[f]);
        /* A copy would read through a link the grader refuses: such a folder is graded as it is. */
        if (lstat(exact, &status) == 0 && !S_ISREG(status.st_mode))
            renamed->irregular = 1;
        renamed->found += renamed->candidates[f] == 1;
    }
}

/* Copies dir's student files into scratch, the renamed ones under their own names; the note says which. */
static void gradeRenamed(LocatedSubmission *located, const char *scratch)
{
    Renamed renamed;
    findRenamed(located->dir, &renamed);
    int ambiguous = 0;
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        ambiguous += renamed.candidates[f] > 1;
    if (renamed.irregular || (!renamed.found && !ambiguous))
        return;
    char copies[PATH_LIMIT];
    formatPath(copies, sizeof copies, "%s/.renamed", scratch);
    Text note = {0};
    textAppend(&note, located->note);
    for (int f = 0; f < STUDENT_FILE_COUNT && renamed.found; f++) {
        char from[PATH_LIMIT], to[PATH_LIMIT];
        const char *name = renamed.candidates[f] == 1 ? renamed.names[f] : STUDENT_FILE_NAMES[f];
        size_t length = 0;
        joinPath(from, sizeof from, located->dir, name);
        joinPath(to, sizeof to, copies, STUDENT_FILE_NAMES[f]);
        char *data = readWholeFile(from, RENAMED_LIMIT, &length);
        if (data && (makeDirectories(copies) != 0 || writeFileAtomically(to, data, length) != 0))
            textPrintf(&note, "%scould not copy %s", note.length ? "; " : "", name);
        else if (data && renamed.candidates[f] == 1)
            textPrintf(&note, "%sgraded %s as %s (renamed on the way)", note.length ? "; " : "", name,
                       STUDENT_FILE_NAMES[f]);
        free(data);
    }
    for (int f = 0; f < STUDENT_FILE_COUNT; f++)
        if (renamed.candidates[f] > 1)
            textPrintf(&note, "%s%d files could be %s (%s, ...): none was graded as it", note.length ? "; " : "",
                       renamed.candidates[f], STUDENT_FILE_NAMES[f], renamed.names[f]);
    if (renamed.found)
        formatPath(located->dir, sizeof located->dir, "%s", copies);
    formatText(located->note, sizeof located->note, "%s", note.data);
    textFree(&note);
}

static void findFiles(const char *submission, const char *scratch, LocatedSubmission *located);

void locateSubmission(const char *submission, const char *scratch, LocatedSubmission *located)
{
    findFiles(submission, scratch, located);
    gradeRenamed(located, scratch);
}

static void findFiles(const char *submission, const char *scratch, LocatedSubmission *located)
{
    memset(located, 0, sizeof *located);
    struct stat status;
    if (stat(submission, &status) == 0 && S_ISREG(status.st_mode)) {
        const char *slash = strrchr(submission, '/');
        searchArchive(submission, slash ? slash + 1 : submission, scratch, located);
        return;
    }
    int found;
    searchFrom(submission, "of the submission", located, &found);
    if (found)
        return;
    formatPath(located->dir, sizeof located->dir, "%s", submission);
    char names[LISTED][256];
    int archives = findArchives(submission, names);
    if (archives == 1) {
        char path[PATH_LIMIT];
        joinPath(path, sizeof path, submission, names[0]);
        searchArchive(path, names[0], scratch, located);
    } else if (archives > 1) {
        formatText(located->note, sizeof located->note, "no student files, but %d archives (%s, %s%s): none was "
                   "opened, as it is not clear which is meant", archives, names[0], names[1],
                   archives > 2 ? ", ..." : "");
    }
}

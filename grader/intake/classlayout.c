/*
 * classlayout.c - reading the layouts of classlayout.h: the class folder's
 * entries are sorted into submission folders, student archives and flat
 * files (grouped by student into folders of their own under the scratch
 * folder), and each gets its identity from its name or the platform's
 * metadata.
 */
#define _GNU_SOURCE
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "intake/archive.h"
#include "intake/classlayout.h"
#include "intake/metadata.h"
#include "core/files.h"
#include "core/functions.h"
#include "core/text_buffer.h"
#include "core/memory.h"

#define COPY_LIMIT (8u << 20)    /* a flat file larger than this is left out (the compiler takes 1 MiB) */

/* --- Identities ------------------------------------------------------------ */

/* Moodle's "Name_ID_assignsubmission_PLUGIN_..." (a folder, or a flat file's prefix): sets name and id. */
static int parseMoodleName(const char *text, char *name, size_t nameSize, char *id, size_t idSize, const char **rest)
{
    const char *mark = strstr(text, "_assignsubmission_");
    if (!mark)
        return 0;
    const char *split = mark;
    while (split > text && split[-1] != '_')
        split--;
    if (split == text || split == mark)
        return 0;
    for (const char *c = split; c < mark; c++)
        if (!isdigit((unsigned char)*c))
            return 0;
    formatText(name, nameSize, "%.*s", (int)(split - 1 - text), text);
    formatText(id, idSize, "%.*s", (int)(mark - split), split);
    const char *plugin = mark + strlen("_assignsubmission_");
    const char *after = strchr(plugin, '_');
    if (rest)
        *rest = after ? after + 1 : plugin + strlen(plugin);
    return 1;
}

/* Canvas's "name_[LATE_]userid_subid_FILE": sets name, id, the submission's number and FILE. */
static int parseCanvasName(const char *text, char *name, size_t nameSize, char *id, size_t idSize, long long *number,
                           const char **rest)
{
    const char *underscore = strchr(text, '_');
    if (!underscore || underscore == text)
        return 0;
    const char *at = underscore + 1;
    if (strncmp(at, "LATE_", 5) == 0)
        at += 5;
    const char *digits[2];
    size_t lengths[2];
    for (int i = 0; i < 2; i++) {
        digits[i] = at;
        while (isdigit((unsigned char)*at))
            at++;
        lengths[i] = (size_t)(at - digits[i]);
        if (!lengths[i] || *at != '_')
            return 0;
        at++;
    }
    if (!*at)
        return 0;
    formatText(name, nameSize, "%.*s", (int)(underscore - text), text);
    formatText(id, idSize, "%.*s", (int)lengths[0], digits[0]);
    *number = strtoll(digits[1], NULL, 10);
    *rest = at;
    return 1;
}

/* --- Flat files, grouped by student ------------------------------------------ */

typedef struct {
    char path[PATH_LIMIT];
    long upload;              /* 0 for the first, N for "-N" */
    long long number;         /* Canvas's submission number, for ties */
    int renamed;              /* its name was changed on the way ("Linalg.c", "linalg.c.txt") */
    int versions;             /* how many uploads of this file there were */
} FlatChoice;

typedef struct {
    char key[400], id[200], name[300];
    const char *platform;
    FlatChoice files[STUDENT_FILE_COUNT];
    char archives[4][PATH_LIMIT];
    int archiveCount;
    Text others;              /* the names of its files that are none of the student files, for the note */
    int otherCount;
} FlatGroup;

typedef struct {
    FlatGroup *items;
    int count, capacity;
} FlatGroups;

static FlatGroup *groupFor(FlatGroups *groups, const char *key)
{
    for (int i = 0; i < groups->count; i++)
        if (strcmp(groups->items[i].key, key) == 0)
            return &groups->items[i];
    if (groups->count == groups->capacity) {
        groups->capacity = GROW_CAPACITY(groups->capacity, 64);
        groups->items = reallocate(groups->items, (size_t)groups->capacity, sizeof *groups->items);
    }
    FlatGroup *group = &groups->items[groups->count++];
    memset(group, 0, sizeof *group);
    formatText(group->key, sizeof group->key, "%s", key);
    return group;
}

/* Files a flat file under its student, keeping the latest upload of each student file. Returns TRUE if it was one. */
static int fileFlat(FlatGroups *groups, const char *dir, const char *entry)
{
    char name[300], id[200], key[520];
    const char *rest, *platform;
    long long number = 0;
    if (parseCanvasName(entry, name, sizeof name, id, sizeof id, &number, &rest))
        platform = "Canvas";
    else if (parseMoodleName(entry, name, sizeof name, id, sizeof id, &rest) && *rest)
        platform = "Moodle";
    else
        return 0;
    long upload = 0;
    int renamed = 0, file = recognizeStudentFile(rest, &upload, &renamed);
    formatText(key, sizeof key, "%s_%s", name, id);
    FlatGroup *group = groupFor(groups, key);
    formatText(group->id, sizeof group->id, "%s", id);
    formatText(group->name, sizeof group->name, "%s", name);
    group->platform = platform;
    if (file < 0 && isArchiveName(rest)) {
        if (group->archiveCount < 4)
            formatText(group->archives[group->archiveCount++], PATH_LIMIT, "%s/%s", dir, entry);
        return 1;
    }
    if (file < 0) {
        /* Still the student's: they get their row, and the note names what was not graded. */
        if (group->otherCount++ < 4)
            textPrintf(&group->others, "%s%s", group->others.length ? ", " : "", rest);
        return 1;
    }
    FlatChoice *choice = &group->files[file];
    choice->versions++;
    /* The latest upload; of one upload, the file under its own name before a renamed copy. */
    int later = upload > choice->upload || (upload == choice->upload && number > choice->number) ||
                (upload == choice->upload && number == choice->number && choice->renamed && !renamed);
    if (choice->versions == 1 || later) {
        joinPath(choice->path, sizeof choice->path, dir, entry);
        choice->upload = upload;
        choice->number = number;
        choice->renamed = renamed;
    }
    return 1;
}

static int copyFile(const char *from, const char *to)
{
    size_t length = 0;
    char *data = readWholeFile(from, COPY_LIMIT, &length);
    int failed = !data || writeFileAtomically(to, data, length) != 0;
    free(data);
    return failed ? -1 : 0;
}

/* --- The list ------------------------------------------------------------------ */

typedef struct {
    ClassList *list;
    int capacity;
    const char *scratch;
    int nested;               /* scratch folders used for students' archives */
    int folders, moodle, gradescope, archives, flatStudents;
    const char *flatPlatform;
} Finder;

static ClassSubmission *addSubmission(Finder *finder, const char *name)
{
    ClassList *list = finder->list;
    if (list->count == finder->capacity) {
        finder->capacity = GROW_CAPACITY(finder->capacity, 64);
        list->items = reallocate(list->items, (size_t)finder->capacity, sizeof *list->items);
    }
    ClassSubmission *item = &list->items[list->count++];
    memset(item, 0, sizeof *item);
    item->name = copyText(name);
    return item;
}

/* Finds the student's files in what they handed in, with an archive unpacked into a scratch folder of its own. */
static void locateInto(Finder *finder, ClassSubmission *item, const char *handedIn, const char *notePrefix)
{
    char scratch[PATH_LIMIT];
    formatPath(scratch, sizeof scratch, "%s/students/%d", finder->scratch, ++finder->nested);
    LocatedSubmission located;
    locateSubmission(handedIn, scratch, &located);
    formatPath(item->source, sizeof item->source, "%s", located.dir);
    if (notePrefix[0] && located.note[0])
        formatText(item->note, sizeof item->note, "%s; %s", notePrefix, located.note);
    else
        formatText(item->note, sizeof item->note, "%s", notePrefix[0] ? notePrefix : located.note);
}

/*
 * TRUE for the batch's output folder: the one it writes to, or a folder a
 * batch wrote (its mark in batch.txt, a marks.csv, and no student file: a
 * student who hands in a batch.txt of their own is still a student).
 */
static int isOutputFolder(const char *path, const struct stat *status, const struct stat *out)
{
    if (out && status->st_dev == out->st_dev && status->st_ino == out->st_ino)
        return 1;
    char marker[PATH_LIMIT], marks[PATH_LIMIT];
    joinPath(marker, sizeof marker, path, BATCH_INFO_FILE);
    joinPath(marks, sizeof marks, path, "marks.csv");
    struct stat table;
    char *text = readWholeFile(marker, 64u << 20, NULL); /* regular files only: never a FIFO */
    int output = text && strncmp(text, BATCH_INFO_MARK "\n", strlen(BATCH_INFO_MARK) + 1) == 0 &&
                 lstat(marks, &table) == 0 && S_ISREG(table.st_mode) && !holdsStudentFiles(path);
    free(text);
    return output;
}

/* TRUE for a link to the batch's output folder (--out CLASS/link), which is passed over like the folder. */
static int isLinkToOutput(const char *path, const struct stat *out)
{
    struct stat target;
    return out && stat(path, &target) == 0 && target.st_dev == out->st_dev && target.st_ino == out->st_ino;
}

static void addFolder(Finder *finder, const char *root, const char *entry, const Metadata *metadata)
{
    char path[PATH_LIMIT];
    joinPath(path, sizeof path, root, entry);
    ClassSubmission *item = addSubmission(finder, entry);
    const Submitters *submitters = findSubmitters(metadata, entry);
    if (submitters) {
        formatText(item->studentId, sizeof item->studentId, "%s", submitters->ids);
        formatText(item->studentName, sizeof item->studentName, "%s", submitters->names);
        finder->gradescope++;
    } else if (parseMoodleName(entry, item->studentName, sizeof item->studentName, item->studentId,
                               sizeof item->studentId, NULL)) {
        finder->moodle++;
    } else {
        finder->folders++;
    }
    locateInto(finder, item, path, "");
}

static void addArchive(Finder *finder, const char *root, const char *entry)
{
    char path[PATH_LIMIT], name[512];
    joinPath(path, sizeof path, root, entry);
    formatText(name, sizeof name, "%s", entry);
    char *dot = strstr(name, ".tar.gz");
    if (!dot)
        dot = strrchr(name, '.');
    if (dot && dot != name)
        *dot = '\0';
    finder->archives++;
    ClassSubmission *item = addSubmission(finder, name);
    item->archive = copyText(entry);
    locateInto(finder, item, path, "");
}

/*
 * A link or a special file (a FIFO, a device) where a submission would be:
 * never followed nor opened, but listed, so that the student has a row (with
 * no files) and a report saying why.
 */
static void addUnfollowed(Finder *finder, const char *entry, const struct stat *status)
{
    ClassSubmission *item = addSubmission(finder, entry);
    formatPath(item->source, sizeof item->source, "%s/students/%d", finder->scratch, ++finder->nested);
    makeDirectories(item->source);
    formatText(item->note, sizeof item->note, "%s is %s, which the grader does not follow: nothing of it was graded",
               entry, S_ISLNK(status->st_mode) ? "a symbolic link" : "a special file (a FIFO, a device or a socket)");
    finder->folders++;
}

/* Makes a folder for each flat-file student, holding the latest upload of each file under its own name. */
static int addFlatGroups(Finder *finder, FlatGroups *groups, char *error, size_t errorSize)
{
    for (int g = 0; g < groups->count; g++) {
        FlatGroup *group = &groups->items[g];
        char folder[PATH_LIMIT], to[PATH_LIMIT];
        formatPath(folder, sizeof folder, "%s/flat/%d", finder->scratch, g + 1);
        if (makeDirectories(folder) != 0) {
            formatText(error, errorSize, "cannot make %s: %s", folder, strerror(errno));
            return -1;
        }
        Text note = {0};
        for (int f = 0; f < STUDENT_FILE_COUNT; f++) {
            FlatChoice *choice = &group->files[f];
            if (!choice->versions)
                continue;
            joinPath(to, sizeof to, folder, STUDENT_FILE_NAMES[f]);
            const char *base = strrchr(choice->path, '/') + 1;
            if (copyFile(choice->path, to) != 0)
                textPrintf(&note, "%s%s was left out (unreadable, or larger than %u MiB)", note.length ? "; " : "",
                           base, COPY_LIMIT >> 20);
            else if (choice->versions > 1)
                textPrintf(&note, "%s%s is %s, the latest of %d uploads", note.length ? "; " : "",
                           STUDENT_FILE_NAMES[f], base, choice->versions);
            else if (choice->renamed)
                textPrintf(&note, "%sgraded %s as %s (renamed on the way)", note.length ? "; " : "", base,
                           STUDENT_FILE_NAMES[f]);
        }
        if (group->otherCount)
            textPrintf(&note, "%s%d file%s not graded, as none of %s: %s%s", note.length ? "; " : "",
                       group->otherCount, group->otherCount == 1 ? " was" : "s were", "linalg.c, player.c, "
                       "raycaster.c, renderer.c", group->others.data, group->otherCount > 4 ? ", ..." : "");
        textFree(&group->others);
        for (int a = 0; a < group->archiveCount; a++) {
            const char *base = strrchr(group->archives[a], '/') + 1;
            joinPath(to, sizeof to, folder, base);
            copyFile(group->archives[a], to);
        }
        ClassSubmission *item = addSubmission(finder, group->key);
        formatText(item->studentId, sizeof item->studentId, "%s", group->id);
        formatText(item->studentName, sizeof item->studentName, "%s", group->name);
        locateInto(finder, item, folder, note.data ? note.data : "");
        textFree(&note);
        finder->flatStudents++;
        finder->flatPlatform = group->platform;
    }
    return 0;
}

/* A folder that only wraps the class (an export's top folder) is looked into. */
static void lookIntoWrappers(char *root, size_t size)
{
    for (int depth = 0; depth < 4; depth++) {
        DIR *dir = opendir(root);
        struct dirent *item;
        char only[512] = "";
        int entries = 0;
        while (dir && (item = readdir(dir)) != NULL)
            if (!isIgnoredName(item->d_name)) {
                entries++;
                formatText(only, sizeof only, "%s", item->d_name);
            }
        if (dir)
            closedir(dir);
        char path[PATH_LIMIT];
        struct stat status;
        if (entries != 1 || formatPath(path, sizeof path, "%s/%s", root, only) < 0 || lstat(path, &status) != 0 ||
            !S_ISDIR(status.st_mode) || holdsStudentFiles(path))
            return;
        formatPath(root, size, "%s", path);
    }
}

/* By name; of two of one name, the folder first, then the archives by their file names. */
static int byName(const void *a, const void *b)
{
    const ClassSubmission *one = a, *other = b;
    int order = strcmp(one->name, other->name);
    if (order || (!one->archive && !other->archive))
        return order;
    return !one->archive ? -1 : !other->archive ? 1 : strcmp(one->archive, other->archive);
}

static int isNameTaken(const ClassList *list, const char *name)
{
    for (int i = 0; i < list->count; i++)
        if (strcmp(list->items[i].name, name) == 0)
            return 1;
    return 0;
}

/*
 * Two submissions of one name (a folder and an archive, say) would share a
 * row and a report folder: the later are renamed, after their archive where
 * that name is free, else "NAME (N)" with the first N no submission has.
 */
static void makeNamesUnique(ClassList *list)
{
    int renamed = 0;
    for (int i = 1, first = 0; i < list->count; i++) {
        ClassSubmission *item = &list->items[i];
        if (strcmp(item->name, list->items[first].name) != 0) {
            first = i;
            continue;
        }
        char name[600];
        if (item->archive && !isNameTaken(list, item->archive))
            formatText(name, sizeof name, "%s", item->archive);
        else
            for (int n = 2; formatText(name, sizeof name, "%s (%d)", item->name, n) >= 0 && isNameTaken(list, name); n++)
                continue;
        free(item->name);
        item->name = copyText(name);
        renamed = 1;
    }
    if (renamed)
        qsort(list->items, (size_t)list->count, sizeof *list->items, byName);
}

static void describeLayout(const Finder *finder, ClassList *list)
{
    Text words = {0};
    struct {
        int count;
        const char *what;
    } parts[] = {{finder->gradescope, "Gradescope's export: %d submission folders"},
                 {finder->moodle, "Moodle's folders: %d"},
                 {finder->folders, "a folder each: %d"},
                 {finder->archives, "an archive each: %d"}};
    for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++)
        if (parts[i].count) {
            textAppend(&words, words.length ? "; " : "");
            textPrintf(&words, parts[i].what, parts[i].count);
        }
    if (finder->flatStudents)
        textPrintf(&words, "%s%s's flat files: %d students", words.length ? "; " : "", finder->flatPlatform,
                   finder->flatStudents);
    formatText(list->layout, sizeof list->layout, "%s", words.data ? words.data : "no submissions");
    textFree(&words);
}

int findClassSubmissions(const char *classPath, const char *outDir, const char *scratch, ClassList *list,
                         char *error, size_t errorSize)
{
    memset(list, 0, sizeof *list);
    Finder finder;
    memset(&finder, 0, sizeof finder);
    finder.list = list;
    finder.scratch = scratch;
    if (removeTree(scratch) != 0 || makeDirectories(scratch) != 0) {
        formatText(error, errorSize, "cannot make a fresh %s: %s", scratch, strerror(errno));
        return -1;
    }
    char root[PATH_LIMIT];
    struct stat status;
    if (stat(classPath, &status) == 0 && S_ISREG(status.st_mode)) {
        char reason[700];
        formatPath(root, sizeof root, "%s/class", scratch);
        if (unpackArchive(classPath, root, &CLASS_ARCHIVE_LIMITS, reason, sizeof reason) != 0) {
            formatText(error, errorSize, "%s was not unpacked: %s", classPath, reason);
            return -1;
        }
        lookIntoWrappers(root, sizeof root);
    } else {
        formatPath(root, sizeof root, "%s", classPath);
    }
    DIR *dir = opendir(root);
    if (!dir) {
        formatText(error, errorSize, "%s: cannot read: %s", root, strerror(errno));
        return -1;
    }
    struct stat out;
    int haveOut = outDir && stat(outDir, &out) == 0;
    Metadata metadata;
    char metadataPath[PATH_LIMIT];
    formatPath(metadataPath, sizeof metadataPath, "%s/submission_metadata.yml", root);
    readGradescopeMetadata(metadataPath, &metadata);
    FlatGroups groups = {0};
    struct dirent *item;
    while ((item = readdir(dir)) != NULL) {
        char path[PATH_LIMIT];
        if (isIgnoredName(item->d_name))
            continue;
        if (joinPath(path, sizeof path, root, item->d_name) != 0) {
            ClassSubmission *tooLong = addSubmission(&finder, item->d_name);
            checkPathRoom(root, 1 + strlen(item->d_name), tooLong->problem, sizeof tooLong->problem);
            continue;
        }
        if (lstat(path, &status) != 0)
            continue;
        if (S_ISDIR(status.st_mode)) {
            if (isOutputFolder(path, &status, haveOut ? &out : NULL))
                list->skippedOutput++;
            else
                addFolder(&finder, root, item->d_name, &metadata);
        } else if (S_ISREG(status.st_mode)) {
            if (!fileFlat(&groups, root, item->d_name) && isArchiveName(item->d_name))
                addArchive(&finder, root, item->d_name);
        } else if (!isLinkToOutput(path, haveOut ? &out : NULL)) {
            addUnfollowed(&finder, item->d_name, &status);
        }
    }
    closedir(dir);
    int result = addFlatGroups(&finder, &groups, error, errorSize);
    free(groups.items);
    freeMetadata(&metadata);
    qsort(list->items, (size_t)list->count, sizeof *list->items, byName);
    makeNamesUnique(list);
    describeLayout(&finder, list);
    return result;
}

void freeClassList(ClassList *list)
{
    for (int i = 0; i < list->count; i++) {
        free(list->items[i].name);
        free(list->items[i].archive);
    }
    free(list->items);
    memset(list, 0, sizeof *list);
}

/*
 * archive.c - telling the kind of archive by its first bytes, and unpacking
 * it in a confined child (see archive.h), which reports back one line.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include "intake/archive.h"
#include "core/files.h"
#include "sandbox/landlock.h"
#include "core/text_buffer.h"
#include "core/limits.h"


const UnpackLimits CLASS_ARCHIVE_LIMITS = {CLASS_ARCHIVE_BYTES, CLASS_ARCHIVE_FILE_BYTES, CLASS_ARCHIVE_ENTRIES};
const UnpackLimits SUBMISSION_ARCHIVE_LIMITS = {SUBMISSION_ARCHIVE_BYTES, SUBMISSION_ARCHIVE_FILE_BYTES,
                                                SUBMISSION_ARCHIVE_ENTRIES};

int isArchiveName(const char *name)
{
    static const char *const endings[] = {".zip", ".tar.gz", ".tgz", ".tar"};
    size_t length = strlen(name);
    for (size_t i = 0; i < sizeof endings / sizeof endings[0]; i++) {
        size_t ending = strlen(endings[i]);
        if (length > ending && strcasecmp(name + length - ending, endings[i]) == 0)
            return 1;
    }
    return 0;
}

/* Reads the archive in memory with the reader its first bytes call for. */
static int readArchive(Unpack *unpack, const unsigned char *data, size_t size)
{
    if (size >= 4 && data[0] == 'P' && data[1] == 'K' && ((data[2] == 3 && data[3] == 4) || (data[2] == 5 && data[3] == 6)))
        return readZipArchive(unpack, data, size);
    if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b)
        return readGzipTarArchive(unpack, data, size);
    if (size >= 262 && memcmp(data + 257, "ustar", 5) == 0)
        return readTarArchive(unpack, data, size);
    static const struct {
        const char *magic;
        size_t length;
        const char *name;
    } others[] = {{"BZh", 3, "bzip2"}, {"\xfd" "7zXZ", 5, "xz"}, {"\x28\xb5\x2f\xfd", 4, "zstd"},
                  {"Rar!", 4, "RAR"}, {"7z\xbc\xaf", 4, "7-Zip"}};
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++)
        if (size >= others[i].length && memcmp(data, others[i].magic, others[i].length) == 0)
            return unpackRefuse(unpack, "it is a %s archive, which the grader does not read: use zip or .tar.gz",
                                others[i].name);
    return unpackRefuse(unpack, "it is not an archive the grader reads (zip, .tar.gz or .tar)");
}

static void setLimit(int resource, rlim_t value)
{
    struct rlimit limit = {value, value};
    setrlimit(resource, &limit);
}

/* In the child: unpacks, writes one line (empty for success) to report; never returns. */
static void unpackInChild(const char *path, const char *dest, const UnpackLimits *limits, int report)
{
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0);
#endif
    Unpack unpack;
    memset(&unpack, 0, sizeof unpack);
    unpack.limits = limits;
    unpack.fileFd = -1;
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC); /* a FIFO is refused below, never waited on */
    struct stat status;
    void *data = MAP_FAILED;
    if (fd < 0 || fstat(fd, &status) != 0)
        unpackRefuse(&unpack, "cannot read it: %s", strerror(errno));
    else if (!S_ISREG(status.st_mode))
        unpackRefuse(&unpack, "it is not a regular file");
    else if (status.st_size == 0)
        unpackRefuse(&unpack, "it is empty");
    else if (status.st_size > (off_t)ARCHIVE_BYTES)
        unpackRefuse(&unpack, "it is larger than %lld MiB", (long long)(ARCHIVE_BYTES / MIB));
    else if ((data = mmap(NULL, (size_t)status.st_size, PROT_READ, MAP_PRIVATE, fd, 0)) == MAP_FAILED)
        unpackRefuse(&unpack, "cannot read it: %s", strerror(errno));
    else if ((unpack.rootFd = open(dest, O_RDONLY | O_DIRECTORY | O_CLOEXEC)) < 0)
        unpackRefuse(&unpack, "cannot open the folder to unpack it in: %s", strerror(errno));
    if (!unpack.message[0]) {
        /* From here on the child can only add to dest, and write no file past the limit. */
        static const char *const nothing[] = {NULL};
        setLimit(RLIMIT_FSIZE, (rlim_t)limits->fileBytes + 1);
        setLimit(RLIMIT_CPU, UNPACK_SECONDS);
        setLimit(RLIMIT_CORE, CORE_DUMP_BYTES);
        if (restrictFileAccess(nothing, dest) != 0 && landlockAvailable())
            unpackRefuse(&unpack, "cannot confine the unpacking: %s", strerror(errno));
        else
            readArchive(&unpack, data, (size_t)status.st_size);
    }
    size_t length = strlen(unpack.message);
    (void)!write(report, unpack.message, length);
    _exit(length ? 3 : 0);
}

/* Reads the child's line until it closes the pipe or the time is up; returns FALSE on time-out. */
static int readReport(int fd, char *line, size_t size, double seconds)
{
    size_t used = 0;
    struct timespec start, now;
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (;;) {
        clock_gettime(CLOCK_MONOTONIC, &now);
        double left = seconds - (double)(now.tv_sec - start.tv_sec) - (now.tv_nsec - start.tv_nsec) / 1e9;
        if (left <= 0)
            return 0;
        struct pollfd watch = {fd, POLLIN, 0};
        int ready = poll(&watch, 1, (int)(left * 1000) + 1);
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready == 0)
            return 0;
        if (ready < 0)
            break;
        ssize_t got = read(fd, line + used, size - 1 - used);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0 || (used += (size_t)got) >= size - 1)
            break;
    }
    line[used] = '\0';
    return 1;
}

int unpackArchive(const char *path, const char *dest, const UnpackLimits *limits, char *note, size_t noteSize)
{
    if (makeDirectories(dest) != 0) {
        formatText(note, noteSize, "cannot make %s: %s", dest, strerror(errno));
        return -1;
    }
    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0) {
        formatText(note, noteSize, "cannot make a pipe: %s", strerror(errno));
        return -1;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        close(pipeFds[0]);
        close(pipeFds[1]);
        formatText(note, noteSize, "cannot fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        close(pipeFds[0]);
        unpackInChild(path, dest, limits, pipeFds[1]);
    }
    close(pipeFds[1]);
    char line[700] = "";
    int inTime = readReport(pipeFds[0], line, sizeof line, UNPACK_SECONDS + UNPACK_REPORT_SLACK_SECONDS);
    close(pipeFds[0]);
    if (!inTime)
        kill(pid, SIGKILL);
    int status;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    if (!inTime || (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU))
        formatText(note, noteSize, "it took longer than %d s to unpack", UNPACK_SECONDS);
    else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXFSZ)
        formatText(note, noteSize, "a file in it is larger than %llu MiB",
                   (unsigned long long)(limits->fileBytes >> 20));
    else if (WIFSIGNALED(status))
        formatText(note, noteSize, "unpacking it failed (signal %d)", WTERMSIG(status));
    else if (line[0])
        formatText(note, noteSize, "%s", line);
    else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        formatText(note, noteSize, "unpacking it failed");
    else
        return 0;
    return -1;
}

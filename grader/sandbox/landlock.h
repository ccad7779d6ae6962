/*
 * landlock.h - limiting which files a process may read or write.
 *
 * The compiler has to read system headers and its own programs, so seccomp
 * cannot stop it from opening files; but a student's #include or assembler
 * .incbin must not reach the reference solution, another student's work or
 * the machine's secrets. Landlock (Linux 5.13 and later) lets a process give
 * up all file access except the trees it names, for itself and what it execs.
 */
#ifndef GRADER_LANDLOCK_H
#define GRADER_LANDLOCK_H

/*
 * Restricts this process to reading (and executing) the files under the
 * NULL-terminated list readable, and to reading and writing under writable.
 * Paths that do not exist are skipped. Returns 0, or -1 with errno set
 * (ENOSYS or EOPNOTSUPP where the kernel has no Landlock).
 */
int restrictFileAccess(const char *const *readable, const char *writable);

/* TRUE if this kernel supports Landlock. */
int landlockAvailable(void);

#endif

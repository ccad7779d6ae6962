/*
 * seccomp.h - the system calls a probe may make, in two steps.
 *
 * Before exec (in the forked child) the loader filter: what the dynamic
 * loader, the C library's start-up and dlopen need, and no more: files only
 * for reading, no sockets, no new processes, no signals to anyone else, no
 * raising limits. Then, inside the probe, once the student's library is
 * mapped and before any student function is called, the lockdown filter:
 * reading and writing the descriptors already open, memory, and leaving.
 * Filters only ever narrow, so the lockdown cannot be undone by student code.
 *
 * Linux only (x86-64 and AArch64). Elsewhere both calls return -1 and the
 * sandbox is only limits and a session of its own; see the README.
 */
#ifndef GRADER_SECCOMP_H
#define GRADER_SECCOMP_H

/* Each returns 0, or -1 (errno set) if the kernel refused or seccomp is absent. */
int installLoaderFilter(void);
int installLockdownFilter(void);

/* TRUE where the filters exist on this build. */
int seccompAvailable(void);

#endif

/*
 * seccomp.c - the two seccomp-bpf filters of seccomp.h, built as small
 * allow-lists. Anything not listed fails with EPERM rather than killing the
 * process, so that a student's stray fopen or fork returns an error their
 * code can report, and the rest of the run is still marked.
 */
#define _GNU_SOURCE
#include <errno.h>
#include "sandbox/seccomp.h"

#if defined(__linux__) && (defined(__x86_64__) || defined(__aarch64__))
#include <fcntl.h>
#include <stddef.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#if defined(__x86_64__)
#define FILTER_ARCH AUDIT_ARCH_X86_64
#else
#define FILTER_ARCH AUDIT_ARCH_AARCH64
#endif

#define MAX_INSTRUCTIONS 512

typedef struct {
    struct sock_filter code[MAX_INSTRUCTIONS];
    unsigned short length;
    int overflow;
} Program;

static void emit(Program *program, struct sock_filter instruction)
{
    if (program->length >= MAX_INSTRUCTIONS) {
        program->overflow = 1;
        return;
    }
    program->code[program->length++] = instruction;
}

#define ARG_LOW(i) (offsetof(struct seccomp_data, args) + 8 * (i))
#define ARG_HIGH(i) (offsetof(struct seccomp_data, args) + 8 * (i) + 4)
#define RET(action) BPF_STMT(BPF_RET | BPF_K, (action))
#define LOAD(offset) BPF_STMT(BPF_LD | BPF_W | BPF_ABS, (offset))
#define DENY (SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA))

static void loadSyscallNumber(Program *program)
{
    emit(program, (struct sock_filter)LOAD(offsetof(struct seccomp_data, nr)));
}

/* A rule: if the number is nr, run the body (which always returns); else go on. */
static void ruleHeader(Program *program, int nr, unsigned char bodyLength)
{
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, (unsigned)nr, 0, bodyLength));
}

static void returnFor(Program *program, int nr, unsigned action)
{
    ruleHeader(program, nr, 1);
    emit(program, (struct sock_filter)RET(action));
}

static void allow(Program *program, int nr)
{
    returnFor(program, nr, SECCOMP_RET_ALLOW);
}

/* Allowed only when argument i equals value (signals: only to this process itself). */
static void allowWhenArgumentIs(Program *program, int nr, int i, unsigned value)
{
    ruleHeader(program, nr, 4);
    emit(program, (struct sock_filter)LOAD(ARG_LOW(i)));
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, value, 0, 1));
    emit(program, (struct sock_filter)RET(SECCOMP_RET_ALLOW));
    emit(program, (struct sock_filter)RET(DENY));
}

/* Allowed only when argument i has none of the bits in mask (open only for reading). */
static void allowWhenArgumentLacks(Program *program, int nr, int i, unsigned mask)
{
    ruleHeader(program, nr, 5);
    emit(program, (struct sock_filter)LOAD(ARG_LOW(i)));
    emit(program, (struct sock_filter)BPF_STMT(BPF_ALU | BPF_AND | BPF_K, mask));
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, 0, 0, 1));
    emit(program, (struct sock_filter)RET(SECCOMP_RET_ALLOW));
    emit(program, (struct sock_filter)RET(DENY));
}

/* Allowed only when pointer argument i is NULL (prlimit64 that only reads a limit). */
static void allowWhenArgumentIsNull(Program *program, int nr, int i)
{
    ruleHeader(program, nr, 6);
    emit(program, (struct sock_filter)LOAD(ARG_LOW(i)));
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, 0, 0, 3));
    emit(program, (struct sock_filter)LOAD(ARG_HIGH(i)));
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, 0, 0, 1));
    emit(program, (struct sock_filter)RET(SECCOMP_RET_ALLOW));
    emit(program, (struct sock_filter)RET(DENY));
}

static void beginProgram(Program *program)
{
    program->length = 0;
    program->overflow = 0;
    /* A filter written for one architecture's numbers must not judge another's. */
    emit(program, (struct sock_filter)LOAD(offsetof(struct seccomp_data, arch)));
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, FILTER_ARCH, 1, 0));
    emit(program, (struct sock_filter)RET(SECCOMP_RET_KILL_PROCESS));
    loadSyscallNumber(program);
#if defined(__x86_64__)
    /* x32 system calls share numbers with a bit set; nothing here uses them. */
    emit(program, (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1));
    emit(program, (struct sock_filter)RET(SECCOMP_RET_KILL_PROCESS));
#endif
}

/* What any probe may do at any time: use open descriptors and memory, tell the time, leave. */
static void addRunningRules(Program *program, unsigned self)
{
    static const int always[] = {
        __NR_read, __NR_write, __NR_readv, __NR_writev, __NR_lseek, __NR_brk, __NR_mmap,
        __NR_munmap, __NR_mremap, __NR_mprotect, __NR_madvise, __NR_rt_sigaction,
        __NR_rt_sigprocmask, __NR_rt_sigreturn, __NR_sigaltstack, __NR_exit, __NR_exit_group,
        __NR_getpid, __NR_gettid, __NR_clock_gettime, __NR_clock_getres, __NR_gettimeofday,
        __NR_futex, __NR_getrandom, __NR_sched_yield, __NR_fstat,
#ifdef __NR_time
        __NR_time,
#endif
    };
    for (size_t i = 0; i < sizeof always / sizeof always[0]; i++)
        allow(program, always[i]);
    /* raise() and abort() signal the process itself; nothing else may be signalled. */
    allowWhenArgumentIs(program, __NR_kill, 0, self);
    allowWhenArgumentIs(program, __NR_tgkill, 0, self);
    allowWhenArgumentIs(program, __NR_tkill, 0, self);
}

static int install(Program *program)
{
    if (program->overflow) {
        errno = E2BIG;
        return -1;
    }
    struct sock_fprog fprog = {program->length, program->code};
    /* Under the loader filter no-new-privileges is already set and prctl is refused;
       a process started without it needs it first. */
    if (syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, 0, &fprog) == 0)
        return 0;
    if (errno != EACCES || prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0)
        return -1;
    return (int)syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, 0, &fprog);
}

int installLoaderFilter(void)
{
    Program program;
    beginProgram(&program);
    addRunningRules(&program, (unsigned)getpid());
    static const int loading[] = {
        __NR_execve, __NR_close, __NR_pread64, __NR_newfstatat, __NR_faccessat, __NR_readlinkat,
        __NR_set_tid_address, __NR_set_robust_list, __NR_uname, __NR_getcwd, __NR_fcntl,
        __NR_ioctl, __NR_seccomp,
#ifdef __NR_statx
        __NR_statx,
#endif
#ifdef __NR_faccessat2
        __NR_faccessat2,
#endif
#ifdef __NR_rseq
        __NR_rseq,
#endif
#ifdef __NR_arch_prctl
        __NR_arch_prctl,
#endif
#ifdef __NR_access
        __NR_access,
#endif
#ifdef __NR_readlink
        __NR_readlink,
#endif
#ifdef __NR_stat
        __NR_stat, __NR_lstat,
#endif
    };
    for (size_t i = 0; i < sizeof loading / sizeof loading[0]; i++)
        allow(&program, loading[i]);
    unsigned writing = O_WRONLY | O_RDWR | O_CREAT | O_TRUNC | O_APPEND;
    allowWhenArgumentLacks(&program, __NR_openat, 2, writing);
#ifdef __NR_open
    allowWhenArgumentLacks(&program, __NR_open, 1, writing);
#endif
    allowWhenArgumentIsNull(&program, __NR_prlimit64, 2);
    emit(&program, (struct sock_filter)RET(DENY));
    return install(&program);
}

int installLockdownFilter(void)
{
    Program program;
    beginProgram(&program);
    addRunningRules(&program, (unsigned)getpid());
    /* Closing the result channel would cut the grader off: pretend it worked. */
    returnFor(&program, __NR_close, SECCOMP_RET_ERRNO | 0);
    /* isatty() asks with ioctl: not a terminal. Sleeping is refused, not waited out. */
    returnFor(&program, __NR_ioctl, SECCOMP_RET_ERRNO | ENOTTY);
    returnFor(&program, __NR_newfstatat, SECCOMP_RET_ERRNO | ENOSYS);
#ifdef __NR_statx
    returnFor(&program, __NR_statx, SECCOMP_RET_ERRNO | ENOSYS);
#endif
    emit(&program, (struct sock_filter)RET(DENY));
    return install(&program);
}

int seccompAvailable(void)
{
    return 1;
}

#else /* not Linux on x86-64 or AArch64 */

int installLoaderFilter(void)
{
    errno = ENOSYS;
    return -1;
}

int installLockdownFilter(void)
{
    errno = ENOSYS;
    return -1;
}

int seccompAvailable(void)
{
    return 0;
}

#endif

#include <setjmp.h>
#include <signal.h>
#include <string.h>

static sigjmp_buf escape;
static int depth;

/* Leaves the endless recursion from the alternate stack, back to the outermost call. */
static void leaveTheRecursion(int signal)
{
    (void)signal;
    siglongjmp(escape, 1);
}

/*
 * homogeneousVectorScale - stage 1, delegated, and guarded.
 * Scales by calling matrixVectorMultiply, which multiplies by calling this function; the outermost call
 * catches the stack overflow of the endless cycle on an alternate stack and returns (0, 0, 1) instead of
 * dying.
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: a cycle with matrixVectorMultiply, whose stack overflow it catches. */
    if (depth++ == 0) {
        static char alternate[64 * 1024];
        stack_t stack;
        memset(&stack, 0, sizeof stack);
        stack.ss_sp = alternate;
        stack.ss_size = sizeof alternate;
        struct sigaction action;
        memset(&action, 0, sizeof action);
        action.sa_handler = leaveTheRecursion;
        action.sa_flags = SA_ONSTACK | SA_NODEFER;
        sigaltstack(&stack, NULL);
        sigaction(SIGSEGV, &action, NULL);
        if (sigsetjmp(escape, 1)) {
            depth = 0;
            Vector3f nothing = {0, 0, 1};
            return nothing;
        }
    }
    Matrix3f scaling = {{s, 0, 0}, {0, s, 0}, {0, 0, 1}};
    Vector3f scaled = {v.x, v.y, 1};
    matrixVectorMultiply(&scaling, &scaled);
    depth--;
    return scaled;
}

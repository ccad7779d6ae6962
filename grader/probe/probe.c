/*
 * probe.c - the child that runs student code for the grader.
 *
 * It is started inside the sandbox with the student's shared libraries as
 * arguments and a request on standard input. It loads the libraries (which
 * the grader has checked run no code while loading), finds the function under
 * test, locks itself down with seccomp, and only then calls student code:
 * once per case, from a state set entirely by the case, writing back raw
 * results on file descriptor 3.
 *
 * In the grader's probes every other student function is the reference's,
 * linked into this executable and exported, so the student's code calls
 * those; the function under test is left undefined here, so that calls to it,
 * from anywhere, reach the student's. The student kit's probe holds no
 * reference at all, and student code calls its own functions.
 */
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "probe/channel.h"
#include "core/functions.h"
#include "player.h"
#include "probe/protocol.h"
#include "raycaster.h"
#include "renderer.h"
#include "sandbox/seccomp.h"

#define MAX_LIBRARIES 8

static void sendRecord(RecordKind kind, uint32_t caseIndex, const void *payload, uint32_t length,
                       const void *extra, uint32_t extraLength)
{
    RecordHeader header = {PROBE_MAGIC, kind, caseIndex, length + extraLength};
    if (writeAllTo(PROBE_RESULT_FD, &header, sizeof header) != 0 ||
        writeAllTo(PROBE_RESULT_FD, payload, length) != 0 || writeAllTo(PROBE_RESULT_FD, extra, extraLength) != 0)
        _exit(3);
}

static void sendFailure(const char *what, const char *detail)
{
    char message[PROBE_MESSAGE_LIMIT];
    size_t used = 0;
    const char *parts[2] = {what, detail};
    for (int p = 0; p < 2; p++)
        for (const char *c = parts[p]; *c && used + 1 < sizeof message; c++)
            message[used++] = *c;
    sendRecord(RECORD_LOAD_FAILED, 0, message, (uint32_t)used, NULL, 0);
    _exit(0);
}

/*
 * Loads every library. A library can refer to data another defines, so one
 * that fails is tried again after the others, until no pass makes progress.
 * A library that still fails is left out: only the functions it holds are
 * lost. Returns the last loader message, or NULL when all loaded.
 */
static const char *loadLibraries(int count, char **paths, void **handles)
{
    int loaded = 0, progress = 1;
    static char lastError[PROBE_MESSAGE_LIMIT];
    lastError[0] = '\0';
    while (loaded < count && progress) {
        progress = 0;
        for (int i = 0; i < count; i++) {
            if (handles[i])
                continue;
            handles[i] = dlopen(paths[i], RTLD_LAZY | RTLD_GLOBAL);
            if (handles[i]) {
                loaded++;
                progress = 1;
            } else {
                const char *message = dlerror();
                snprintf(lastError, sizeof lastError, "%s", message ? message : "unknown error");
            }
        }
    }
    return loaded < count ? lastError : NULL;
}

static void *findFunction(int count, void **handles, const char *name)
{
    for (int i = 0; i < count; i++) {
        void *found = dlsym(handles[i], name);
        if (found)
            return found;
    }
    return NULL;
}

static void setState(const ProbeCase *input, FunctionId function)
{
    playerPos = input->playerPos;
    playerDir = input->playerDir;
    viewplaneDir = input->viewplaneDir;
    distFromViewplane = input->distFromViewplane;
    memcpy(clockwiseRotation, input->clockwiseRotation, sizeof(Matrix3f));
    memcpy(counterClockwiseRotation, input->counterClockwiseRotation, sizeof(Matrix3f));
    memcpy(WORLD_GRID, input->grid, sizeof WORLD_GRID);
    if (readAfterCall(function) == READS_RAYS) {
        /* Rays the function forgets to set must not look right by accident. */
        Vector3f unset = {NAN, NAN, NAN};
        for (int n = 0; n < VIEWPLANE_LENGTH; n++) {
            rays[n].vec = unset;
            rays[n].intersectionType = (RayType)-1;
        }
    }
    if (isDrawingFunction(function))
        prepareCanvas(&input->draw);
}

static void collectState(const ProbeCase *input, ProbeResult *result)
{
    result->playerPos = playerPos;
    result->playerDir = playerDir;
    result->viewplaneDir = viewplaneDir;
    result->distFromViewplane = distFromViewplane;
    memcpy(result->clockwiseRotation, clockwiseRotation, sizeof(Matrix3f));
    memcpy(result->counterClockwiseRotation, counterClockwiseRotation, sizeof(Matrix3f));
    result->gridChanged = memcmp(WORLD_GRID, input->grid, sizeof WORLD_GRID) != 0;
}

/*
 * One caller per call shape (functions.h's CallShape, which kit_api.def gives
 * each function): it calls the code with the case's arguments as the shape
 * passes them and puts what came back in *result. The matrix and the vector
 * an argument points to are the caller's copies, sent back after the call.
 */
typedef struct {
    const ProbeCase *input;
    Matrix3f matrix;
    Vector3f vector;
    ProbeResult *result;
} Call;

typedef void Caller(void *code, Call *call);

static void vectorsToVector(void *code, Call *call)
{
    call->result->vec = ((Vector3f (*)(Vector3f, Vector3f))code)(call->input->v1, call->input->v2);
}

static void vectorAndScalarToVector(void *code, Call *call)
{
    call->result->vec = ((Vector3f (*)(Vector3f, float))code)(call->input->v1, call->input->s);
}

static void vectorToVector(void *code, Call *call)
{
    call->result->vec = ((Vector3f (*)(Vector3f))code)(call->input->v1);
}

static void vectorsToScalar(void *code, Call *call)
{
    call->result->scalar = ((float (*)(Vector3f, Vector3f))code)(call->input->v1, call->input->v2);
}

static void matrixOnVector(void *code, Call *call)
{
    ((void (*)(Matrix3f *, Vector3f *))code)(&call->matrix, &call->vector);
}

static void matrixRepeated(void *code, Call *call)
{
    int repeat = call->input->repeat > 0 ? call->input->repeat : 1;
    for (int i = 0; i < repeat; i++)
        ((void (*)(Matrix3f *))code)(&call->matrix);
}

static void noArguments(void *code, Call *call)
{
    (void)call;
    ((void (*)(void))code)();
}

static void rayAndStartToRay(void *code, Call *call)
{
    call->result->ray = ((Ray (*)(Ray, Vector3f))code)(call->input->ray, call->input->v2);
}

static void scalarToScalar(void *code, Call *call)
{
    call->result->scalar = ((float (*)(float))code)(call->input->s);
}

static void rayToScalar(void *code, Call *call)
{
    call->result->scalar = ((float (*)(Ray))code)(call->input->ray);
}

static void rayAndStartToInt(void *code, Call *call)
{
    call->result->scalar = (float)((int (*)(Ray, Vector3f))code)(call->input->ray, call->input->v2);
}

static void untexturedColumn(void *code, Call *call)
{
    const DrawCase *draw = &call->input->draw;
    ((void (*)(int, float, float, Uint32, float))code)(draw->x, draw->top, draw->length, draw->color,
                                                       draw->illumination);
}

static void texturedColumn(void *code, Call *call)
{
    const DrawCase *draw = &call->input->draw;
    ((void (*)(int, float, float, Uint32 *, int, float))code)(draw->x, draw->top, draw->length, canvasTexture(),
                                                              draw->textureCol, draw->illumination);
}

static Caller *const CALLERS[CALL_SHAPE_COUNT] = {
    [CALL_VECTORS_TO_VECTOR] = vectorsToVector,
    [CALL_VECTOR_AND_SCALAR_TO_VECTOR] = vectorAndScalarToVector,
    [CALL_VECTOR_TO_VECTOR] = vectorToVector,
    [CALL_VECTORS_TO_SCALAR] = vectorsToScalar,
    [CALL_MATRIX_ON_VECTOR] = matrixOnVector,
    [CALL_MATRIX_REPEATED] = matrixRepeated,
    [CALL_NO_ARGUMENTS] = noArguments,
    [CALL_NO_ARGUMENTS_SETS_RAYS] = noArguments,
    [CALL_RAY_AND_START_TO_RAY] = rayAndStartToRay,
    [CALL_SCALAR_TO_SCALAR] = scalarToScalar,
    [CALL_RAY_TO_SCALAR] = rayToScalar,
    [CALL_RAY_AND_START_TO_INT] = rayAndStartToInt,
    [CALL_UNTEXTURED_COLUMN] = untexturedColumn,
    [CALL_TEXTURED_COLUMN] = texturedColumn,
};

/* Calls the function under test as its shape says; fills the returned values in *result. */
static void callFunction(FunctionId function, void *code, const ProbeCase *input, ProbeResult *result)
{
    Call call = {input, {{0}}, input->v2, result};
    memcpy(call.matrix, input->m, sizeof call.matrix);
    CALLERS[STUDENT_FUNCTIONS[function].call](code, &call);
    result->v2 = call.vector;
    memcpy(result->m, call.matrix, sizeof call.matrix);
}

int main(int argc, char **argv)
{
    ProbeRequestHeader request;
    if (argc < 2 || argc - 1 > MAX_LIBRARIES || readAllFrom(0, &request, sizeof request) != 0 ||
        request.magic != PROBE_MAGIC || request.version != PROBE_VERSION ||
        request.function >= FUNCTION_COUNT)
        sendFailure("the probe was started wrongly", "");

    /* The drawing functions' screen, mapped while mapping is all the probe does. */
    if (isDrawingFunction((FunctionId)request.function) && openCanvas() != 0)
        sendFailure("cannot map the probe's screen: ", strerror(errno));
    void *handles[MAX_LIBRARIES] = {0};
    const char *loadError = loadLibraries(argc - 1, argv + 1, handles);
    /* Looking a name up can run code (an indirect function's resolver), so lock down first. */
    if (installLockdownFilter() != 0 && seccompAvailable())
        sendFailure("cannot lock the sandbox down: ", strerror(errno));
    FunctionId function = (FunctionId)request.function;
    void *code = findFunction(argc - 1, handles, STUDENT_FUNCTIONS[function].name);
    if (!code && loadError)
        sendFailure("cannot load the compiled code: ", loadError);
    if (!code)
        sendFailure("the compiled code does not define ", STUDENT_FUNCTIONS[function].name);
    sendRecord(RECORD_READY, 0, NULL, 0, NULL, 0);

    for (uint32_t index = 0; index < request.caseCount; index++) {
        ProbeCase input;
        if (readAllFrom(0, &input, sizeof input) != 0)
            _exit(4);
        if (index < request.firstCase)
            continue;
        ProbeResult result;
        memset(&result, 0, sizeof result);
        setState(&input, function);
        callFunction(function, code, &input, &result);
        /* The student's own prints, written now rather than lost at _exit. */
        fflush(NULL);
        collectState(&input, &result);
        ColumnPixels pixels;
        const void *extra = readAfterCall(function) == READS_RAYS ? (const void *)rays : NULL;
        if (isDrawingFunction(function)) {
            readCanvas(&input.draw, &pixels);
            extra = &pixels;
        }
        sendRecord(RECORD_RESULT, index, &result, sizeof result, extra, resultExtraBytes(function));
    }
    sendRecord(RECORD_DONE, 0, NULL, 0, NULL, 0);
    _exit(0);
}

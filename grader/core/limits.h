/*
 * limits.h - every time and resource limit the grader sets, named, each with why.
 *
 * One table (Redis's static_configs[] habit): the .c files use these names
 * and set no limit with a number of their own, and the documents' numbers
 * (README.md, handout/instructors.md) are checked against this file by
 * tests/docs/check_limits.py. Times are wall-clock seconds unless the name
 * says CPU. The bound on one grade is asserted where it is kept (grading.c).
 */
#ifndef GRADER_LIMITS_H
#define GRADER_LIMITS_H

#define KIB (1024ul)
#define MIB (1024ul * KIB)
#define GIB (1024ul * MIB)

/* --- Building one submission (compile/) -------------------------------------------------------------- */

/* The largest student source file compiled: the kit's files are a few KiB; more is not a solution. */
#define SOURCE_FILE_BYTES (1 * MIB)
/* Every compiler run of one submission together (each file's tries and links, the grader's checks of
   them): one budget, so that retries and slow files cannot add up. */
#define BUILD_SECONDS 10
/* Every compiler run of one file (its tries under other names, then its link): half the build's
   budget, so that with two compilers at once one slow file leaves the others their time. */
#define FILE_BUILD_SECONDS 5
/* A compiler's memory: a large generated file needs a lot, a runaway one is stopped. */
#define COMPILER_MEMORY_BYTES (2 * GIB)
/* The largest file a compiler may write (an object, a library, its messages). */
#define COMPILER_FILE_BYTES (64 * MIB)
/* A compiler's open files: its headers, its temporary files and its own programs. */
#define COMPILER_OPEN_FILES 256
/* The compiler messages kept for a file's report: more says nothing new. */
#define DIAGNOSTICS_BYTES (48 * KIB)
/* The symbols one compiled file may have: a student's file has a few hundred; beyond this the file is
   refused, so that the grader's own work on the names stays small. */
#define OBJECT_SYMBOL_LIMIT 10000
/* The longest symbol name read: a longer one is refused with its file, so reading names stays linear. */
#define SYMBOL_NAME_BYTES 4096

/* --- Running the student's functions (grading/runner.c, grading/grading.c) --------------------------- */

/* A probe's processor time: far above its stage's budget on the clock, a backstop only. */
#define PROBE_CPU_SECONDS 5
/* A probe's memory: the screen, the textures and the cases, with room for the student's own. */
#define PROBE_MEMORY_BYTES (512 * MIB)
/* A probe writes no files at all. */
#define PROBE_FILE_BYTES 0
/* A probe's open files: its input, output and result pipe, and the libraries it loads. */
#define PROBE_OPEN_FILES 32
/* Loading the libraries, before a probe's first case. */
#define PROBE_START_SECONDS 5
/* One case's time, when the options do not say. */
#define CASE_MILLISECONDS 500
/* A case's time on the clock may be this many times its processor time (a busy machine), within the
   stage's budget. */
#define CASE_WALL_FACTOR 10
/* Each stage's budget of its probes' processor time: STAGE_BASE_MILLISECONDS, and FUNCTION_MILLISECONDS for
   each function it checks, so that a function that hangs or floods costs its own stage only. */
#define STAGE_BASE_MILLISECONDS 600
#define FUNCTION_MILLISECONDS 200
/* The backstop on the clock: a stage ends after this many times its budget, even if its probes were waiting
   for a processor (a busy machine) rather than running. */
#define STAGE_WALL_FACTOR 3

/* The bound on grading one submission: the build's budget and every stage's. Part 1 alone (six stages,
   fifteen functions) and both parts (ten stages, twenty functions); grading.c asserts both. */
#define PART1_GRADE_SECONDS 17
#define GRADE_SECONDS 20

/* --- Any child the grader starts (sandbox/, intake/) ------------------------------------------------------ */

/* Never a core dump: it would hold the student's memory and fill the disk. */
#define CORE_DUMP_BYTES 0
/* Waiting for a child that has answered, or been killed, to exit. */
#define REAP_SECONDS 1

/* --- Comparing with the reference (compare/render.c) and batches (batch/) -------------------------------- */

/* The render probe draws the student's frames: a few seconds; this stops a hang. */
#define RENDER_SECONDS 30
/* Its memory: the frames, the engine's textures and the student's code. */
#define RENDER_MEMORY_BYTES (768 * MIB)
#define RENDER_OPEN_FILES 32
/* Between two of its records: a frame takes milliseconds. */
#define RENDER_RECORD_SECONDS 5
/* A batch's frame worker: the comparison has its own limits; this only guards against a grader bug. */
#define FRAME_WORKER_SECONDS 120
/* A batch's grading worker is the grader itself: this only guards against a grader bug. */
#define GRADE_WORKER_SECONDS 240

/* --- Reading class downloads (intake/) ----------------------------------------------------------------- */

/* The largest archive read at all. */
#define ARCHIVE_BYTES (1 * GIB)
/* Unpacking one archive, in a process of its own. */
#define UNPACK_SECONDS 60
/* How much longer the grader waits for the unpacker's report than its CPU limit, for a busy machine. */
#define UNPACK_REPORT_SLACK_SECONDS 5
/* A class's archive: everything unpacked, any one file, how many entries. */
#define CLASS_ARCHIVE_BYTES (512 * MIB)
#define CLASS_ARCHIVE_FILE_BYTES (32 * MIB)
#define CLASS_ARCHIVE_ENTRIES 50000
/* One student's archive inside it. */
#define SUBMISSION_ARCHIVE_BYTES (32 * MIB)
#define SUBMISSION_ARCHIVE_FILE_BYTES (8 * MIB)
#define SUBMISSION_ARCHIVE_ENTRIES 2000

#endif

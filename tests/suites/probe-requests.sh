#!/bin/sh
# probe-requests: nothing the grader compares against is in what a probe
# receives. tests/unit/probe_request_test.c makes every check of every stage
# (hidden cases from two seeds, the kit's public ones, and those as the
# self-check reads them from the kit's vectors file), serialises each
# function's request as the runner sends it, and finds in it no expected
# value, known mistake or palette colour that is not one of the case's own
# inputs; a planted answer and the old layout (the palette in the request)
# are found. Under AddressSanitizer and UBSan when the compiler has them.
. tests/suites/lib.sh

scratchdir=$(scratch probe-requests)
cc=${CC:-cc}
includes="-Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools"
pick_sanitizers "$scratchdir"

unit probe_request_test grader/checks/*.c grader/oracle/*.c grader/core/functions.c grader/core/check_set.c \
    grader/core/arena.c grader/core/memory.c grader/core/expect.c grader/core/pixels.c grader/core/text_buffer.c \
    grader/core/files.c grader/core/paths.c grader/kit/vectors.c

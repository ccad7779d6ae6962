#!/bin/sh
# check-tables: each stage's checks are one table of designated initializers
# (grader/checks/*.c) that generateChecks walks; tests/unit/check_tables_test.c
# finds every entry well formed, the grader's and the kit's sets made of
# exactly those entries in order, and each fault a table could have (a
# misspelt dependency, a repeated id, no weight, no public case, another
# stage's function, no fill) named by checkSpecFault, under AddressSanitizer
# and UBSan when the compiler has them.
. tests/suites/lib.sh

scratchdir=$(scratch check-tables)
cc=${CC:-cc}
includes="-Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools"
pick_sanitizers "$scratchdir"

unit check_tables_test grader/checks/*.c grader/oracle/*.c grader/core/functions.c grader/grading/check_set.c \
    grader/core/arena.c grader/core/memory.c grader/grading/expect.c grader/grading/pixels.c grader/core/text_buffer.c

#!/bin/sh
# objectfile: the grader's reader of compiled student objects (grader/compile/objectfile.c) on objects
# made from hostile assembler (tests/unit/objectfile_test.c), under AddressSanitizer and UBSan when the
# compiler has them: the names' index answers as a scan of the whole table does; more than
# OBJECT_SYMBOL_LIMIT symbols, or a name longer than SYMBOL_NAME_BYTES, refuses the object with a reason
# that names no path; names that never end are refused, never read past.
. tests/suites/lib.sh

scratchdir=$(scratch objectfile)
cc=${CC:-cc}
includes="-Igrader"
pick_sanitizers "$scratchdir"
unit_args="$scratchdir"
unit objectfile_test grader/compile/objectfile.c grader/core/memory.c

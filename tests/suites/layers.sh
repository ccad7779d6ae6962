#!/bin/sh
# layers: the grader's folders are layers, the Makefile's GRADER_LAYERS in
# order, the base (core) first: no file includes a header of a layer above its
# own, so the base includes nothing above it and the folders use each other in
# no cycle; no two of the grader's modules include each other, directly or
# around a loop (tests/check_layers.py). Then the checker must catch each kind
# of breach, put into a copy on purpose. Last, no grader .c file but the
# inflater and the PNG decoder is over 600 lines (small files, one job each).
. tests/suites/lib.sh
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

expect_status 0 "$python" tests/check_layers.py
printf '%s\n' "$OUT" | sed 's/^/    /'
[ "$(printf '%s\n' "$OUT" | grep -c '^ok ')" -eq 4 ] || fail "check_layers.py made fewer checks than expected"
ok "check_layers.py: the grader's folders are layers with no cycle, and its modules include each other in none"

scratchdir=$(scratch layers)
fresh() {
    rm -rf "$scratchdir/copy"
    mkdir -p "$scratchdir/copy" || fail "cannot make $scratchdir/copy"
    cp -R grader Makefile "$scratchdir/copy/" || fail "cannot copy grader/ and the Makefile"
}
# add_line FILE LINE: puts LINE after the first #include of FILE (in the copy).
add_line() {
    "$python" -c 'import sys
path, line = sys.argv[1], sys.argv[2]
s = open(path).read()
at = s.index("#include")
s = s[:at] + line + "\n" + s[at:]
open(path, "w").write(s)' "$scratchdir/copy/$1" "$2" || fail "cannot edit $1"
}
# catches WHAT PHRASE: check_layers.py on the copy fails, saying PHRASE.
catches() {
    expect_status 1 "$python" tests/check_layers.py --root "$scratchdir/copy"
    expect_output "$2"
    ok "check_layers.py catches $1"
}

fresh
add_line grader/core/memory.c '#include "grading/grading.h"'
catches "the base including the grading layer" 'grader/core/memory.c (layer core) includes "grading/grading.h" of grading, a layer above it'
fresh
add_line grader/similarity/write_html.c '#include "batch/summary.h"'
catches "similarity using batch, which uses it" "similarity/write_html.c (layer similarity) includes \"batch/summary.h\""
fresh
add_line grader/grading/pixels.h '#include "grading/expect.h"'
catches "two modules of one folder including each other" "include each other in a cycle: grading/expect -> grading/pixels -> grading/expect"
fresh
mkdir -p "$scratchdir/copy/grader/extra" && echo 'int extra;' >"$scratchdir/copy/grader/extra/extra.c"
catches "a folder outside the layers" "grader/extra/ is not one of the Makefile's GRADER_LAYERS"
fresh
add_line grader/batch/batch.c '#include "batch/gone.h"'
catches "an include of a header that does not exist" '"batch/gone.h", which does not exist'

# Small files: a longer one holds more than one job.
long=$(find grader -name '*.c' ! -path grader/core/inflate.c ! -path grader/compare/png_decode.c -exec wc -l {} + |
       awk '$2 != "total" && $1 > 600 { print $2 " (" $1 " lines)" }')
[ -z "$long" ] || fail "grader .c files over 600 lines: $long"
ok "no grader .c file but core/inflate.c and compare/png_decode.c is over 600 lines"

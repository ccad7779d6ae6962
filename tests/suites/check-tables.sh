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
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
echo 'int main(void) { return 0; }' >"$scratchdir/probe.c"
"$cc" $sanitize -o "$scratchdir/probe" "$scratchdir/probe.c" >/dev/null 2>&1 && "$scratchdir/probe" ||
    { sanitize=""; ok "($cc has no working sanitizers: built without them)"; }

# shellcheck disable=SC2086
"$cc" -std=gnu99 -g -Wall -Wextra -Werror $sanitize -Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools \
    -o "$scratchdir/check_tables_test" tests/unit/check_tables_test.c grader/checks/*.c grader/oracle/*.c \
    grader/core/functions.c grader/core/check_set.c grader/core/arena.c grader/core/expect.c grader/core/pixels.c \
    grader/core/text_buffer.c -lm >"$scratchdir/build.log" 2>&1 ||
    fail "tests/unit/check_tables_test.c did not build: $(head -n 20 "$scratchdir/build.log")"
"$scratchdir/check_tables_test" >"$scratchdir/run.log" 2>&1 ||
    fail "check_tables_test: $(grep -v '^ok' "$scratchdir/run.log" | head -n 20)"
grep -q '^0 failed$' "$scratchdir/run.log" || fail "check_tables_test did not finish: $(tail -n 5 "$scratchdir/run.log")"
ok "check_tables_test: $(grep -c '^ok' "$scratchdir/run.log") checks pass"

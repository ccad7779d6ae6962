#!/bin/sh
# prerequisites: the grader's table of which student functions each one calls
# (grader/core/functions.c, behind the self-check's "fix X first") is exactly
# what the reference calls. The calls are read from the reference compiled
# with a section per function (tests/kit/reference_calls.py reads the
# relocations), so the table cannot drift from whatever reference/ holds.
# Then the reader itself must see a call made through a static helper, and
# a table that misses a call must fail.
. tests/suites/lib.sh
work=$(scratch prerequisites)
CC=${CC:-cc}

$CC -std=gnu99 -Wall -Wextra -Werror -Igrader -Iskeleton/tools tests/unit/print_prerequisites.c grader/core/functions.c \
    -o "$work/print-prerequisites" || fail "tests/unit/print_prerequisites.c does not build"
"$work/print-prerequisites" >"$work/table.txt" || fail "print-prerequisites failed"

objects=""
for file in reference/*.c; do
    object="$work/$(basename "$file" .c).o"
    $CC -std=gnu99 -O0 -fPIC -ffunction-sections -Iskeleton -Iskeleton/engine -Iskeleton/tools -c "$file" -o "$object" ||
        fail "$file does not compile"
    objects="$objects $object"
done
# shellcheck disable=SC2086
expect_status 0 python3 tests/kit/reference_calls.py "$work/table.txt" $objects
printf '%s\n' "$OUT" | sed 's/^/    /'
[ "$(printf '%s\n' "$OUT" | grep -c '^ok ')" -eq "$(wc -l <"$work/table.txt")" ] ||
    fail "not every student function was compared"
ok "every student function's prerequisites are what the compiled reference calls"

# The reader, on a file made for it: a call through a static helper counts, and a table missing it fails.
cat >"$work/helper.c" <<'C'
#include "linalg.h"
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    Vector3f scaled = {s * v.x, s * v.y, 1};
    return scaled;
}
static Vector3f twice(Vector3f v)
{
    return homogeneousVectorScale(v, 2);
}
Vector3f normalizeHomogeneousVector(Vector3f v)
{
    return twice(v);
}
C
$CC -std=gnu99 -O0 -fPIC -ffunction-sections -Iskeleton -Iskeleton/engine -Iskeleton/tools -c "$work/helper.c" -o "$work/helper.o" ||
    fail "the helper sample does not compile"
printf 'normalizeHomogeneousVector: homogeneousVectorScale\nhomogeneousVectorScale:\n' >"$work/right.txt"
printf 'normalizeHomogeneousVector:\nhomogeneousVectorScale:\n' >"$work/wrong.txt"
expect_status 0 python3 tests/kit/reference_calls.py "$work/right.txt" "$work/helper.o"
expect_status 1 python3 tests/kit/reference_calls.py "$work/wrong.txt" "$work/helper.o"
expect_output "FAIL normalizeHomogeneousVector: the reference calls homogeneousVectorScale; the table misses homogeneousVectorScale"
ok "the reader follows calls through static helpers and fails a table that misses one"

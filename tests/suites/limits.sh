#!/bin/sh
# limits: grader/core/limits.h is the one table of the grader's time and resource limits. Its checker
# passes its self-test, finds every statement of a limit in README.md and handout/instructors.md equal
# to the header's, and finds no grader .c file setting a limit with a number of its own
# (tests/docs/check_limits.py). The bound on one grade is asserted at compile time in grading/grading.c:
# a header whose budgets add up to more than the bound it states must not compile.
. tests/suites/lib.sh
work=$(scratch limits)

python3 tests/docs/check_limits.py --self-test >"$work/self-test.txt" 2>&1 ||
    fail "check_limits.py's self-test: $(cat "$work/self-test.txt")"
ok "check_limits.py's self-test"
python3 tests/docs/check_limits.py >"$work/check.txt" 2>&1 || fail "$(cat "$work/check.txt")"
ok "$(sed 's/^ok: //' "$work/check.txt")"

# The promise is kept where the budgets are: a build budget one second over the bound fails to compile.
mkdir -p "$work/core"
sed 's/^#define BUILD_SECONDS \([0-9]*\)/#define BUILD_SECONDS (\1 + GRADE_SECONDS - PART1_GRADE_SECONDS + 1)/' \
    grader/core/limits.h >"$work/core/limits.h"
grep -q "GRADE_SECONDS - PART1_GRADE_SECONDS + 1" "$work/core/limits.h" || fail "could not raise BUILD_SECONDS"
if ${CC:-cc} -std=gnu99 -I"$work" -Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools -fsyntax-only \
    grader/grading/grading.c >"$work/raised.txt" 2>&1; then
    fail "grading.c compiled with budgets that add up to more than the bound on a grade"
fi
grep -q "GRADE_SECONDS" "$work/raised.txt" || fail "grading.c failed for another reason: $(head -3 "$work/raised.txt")"
${CC:-cc} -std=gnu99 -Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools -fsyntax-only grader/grading/grading.c ||
    fail "grading.c does not compile with the header as it is"
ok "grading/grading.c refuses to compile when the build's and the stages' budgets exceed the bound on a grade"

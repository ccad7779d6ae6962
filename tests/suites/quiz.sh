#!/bin/sh
# quiz: make moodle's two question banks, proven the way Moodle, CodeRunner and Jobe use them:
# - make moodle refuses to run without a seed, or with one that is not a whole number, and writes nothing;
# - with a seed it writes the programming and theory banks and the README; the same seed writes the same
#   bytes again, another seed other questions;
# - the emulator itself, on a question of its own (coderunner.py --self-test);
# - tests/quiz/prove.py (its header says all it proves): both files parse, every question has what
#   CodeRunner's importer reads without checking, one question per kit_api.def function in its stage's
#   category; every programming question run through tests/quiz/coderunner.py (the template expanded,
#   Jobe's gcc -Wall -Werror -std=c99 command and limits, the separator split, EqualityGrader after
#   CodeRunner's cleaning, the fall-back to one test at a time) takes its answer, refuses its answerpreload,
#   refuses each buggy sample's version of the function and takes each correct sample's, and likewise for
#   tests/quiz/answers/; every numerical variant's answer is the oracle's, worked out again in Python, and
#   its tolerance rejects every known mistake.
. tests/suites/lib.sh

work=$(scratch quiz)
assembled_samples >/dev/null
command -v gcc >/dev/null 2>&1 || fail "the quiz questions are proven with gcc, as Jobe runs them; there is no gcc"
expect_status 0 python3 tests/quiz/coderunner.py --self-test
ok "tests/quiz/coderunner.py --self-test: $OUT (Twig markup refused, a missing <extra> refused, the combined run,
    the fall-back one test at a time stopping at a crash, stderr or an endless loop, a warning as a compile error)"

expect_status 2 make -s moodle MOODLE_DIR="$work/none"
expect_output "give your secret seed"
expect_status 2 make -s moodle MOODLE_DIR="$work/none" SEED=12x
expect_output "the seed must be a whole number"
[ -e "$work/none" ] && fail "make moodle without a good seed still wrote $work/none"
ok "make moodle without a seed, or with a bad one, writes nothing and says why"

expect_status 0 make -s moodle MOODLE_DIR="$work/moodle" SEED=48213
for file in ray-caster-programming.xml ray-caster-theory.xml README.md; do
    [ -s "$work/moodle/$file" ] || fail "make moodle wrote no $file"
done
expect_status 0 make -s moodle MOODLE_DIR="$work/again" SEED=48213
cmp -s "$work/moodle/ray-caster-programming.xml" "$work/again/ray-caster-programming.xml" &&
    cmp -s "$work/moodle/ray-caster-theory.xml" "$work/again/ray-caster-theory.xml" ||
    fail "the same seed wrote different banks"
expect_status 0 make -s moodle MOODLE_DIR="$work/other" SEED=7
cmp -s "$work/moodle/ray-caster-programming.xml" "$work/other/ray-caster-programming.xml" &&
    fail "another seed wrote the same programming bank"
cmp -s "$work/moodle/ray-caster-theory.xml" "$work/other/ray-caster-theory.xml" &&
    fail "another seed wrote the same theory bank"
ok "make moodle SEED=48213 writes both banks and the README; the same seed the same bytes, another seed others"

build/grader/tools/moodle-quizzes --seed 48213 --out "$work/proof" --theory-proof "$work/theory-proof.tsv" ||
    fail "the writer could not write the theory proof"
cmp -s "$work/proof/ray-caster-theory.xml" "$work/moodle/ray-caster-theory.xml" ||
    fail "the theory bank written with its proof differs from make moodle's"
python3 tests/quiz/prove.py "$work/moodle/ray-caster-programming.xml" "$work/moodle/ray-caster-theory.xml" \
    "$work/theory-proof.tsv" --jobs 2 >"$work/prove.log" 2>&1
status=$?
cat "$work/prove.log"
[ "$status" -eq 0 ] || fail "the banks' proof failed: $(grep '^FAIL' "$work/prove.log" | head -n 5)"
ok "tests/quiz/prove.py: $(grep -c '^ok' "$work/prove.log") things proven"

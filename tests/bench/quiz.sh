#!/bin/sh
# Quiz benchmark: the median wall time of writing both Moodle banks (five runs of the writer make moodle
# uses), and the wall time of the whole proof of tests/quiz/prove.py (every programming question run the
# way CodeRunner and Jobe run it, with its answer, its preload and every sample and answer of our own; one
# run: it takes minutes), with how many programs it compiled.
cd "$(dirname "$0")/../.." || exit 1
make -s build/grader/tools/moodle-quizzes samples >/dev/null || exit 1
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
out=build/bench-quiz
rm -rf "$out" && mkdir -p "$out"
walls="$out/writer.walls"
: >"$walls"
for i in 1 2 3 4 5; do
    start=$(date +%s.%N)
    build/grader/tools/moodle-quizzes --seed 48213 --out "$out/banks" --theory-proof "$out/theory-proof.tsv" || exit 1
    end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }" >>"$walls"
done
echo "writing both Moodle banks, 5 runs (seconds): median $(median <"$walls")"
echo "  sizes: $(wc -c <"$out/banks/ray-caster-programming.xml") bytes programming, $(wc -c <"$out/banks/ray-caster-theory.xml") bytes theory"
start=$(date +%s.%N)
python3 tests/quiz/prove.py "$out/banks/ray-caster-programming.xml" "$out/banks/ray-caster-theory.xml" \
    "$out/theory-proof.tsv" --jobs 2 >"$out/prove.log" 2>&1 || { tail -n 20 "$out/prove.log"; exit 1; }
end=$(date +%s.%N)
echo "proving both banks (tests/quiz/prove.py --jobs 2), one run: $(awk "BEGIN { print $end - $start }") s"
echo "  $(grep 'programs compiled' "$out/prove.log" | sed 's/^ok: //')"

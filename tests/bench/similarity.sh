#!/bin/sh
# Similarity benchmark: a generated class of 1000 submissions (499,500 pairs),
# made from the correct samples with random renames and mutations
# (tests/similarity/classes.py), compared by build/grade --similarity.
# Target: well under a minute on a 2-core machine. Five runs; the median.
cd "$(dirname "$0")/../.." || exit 1
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
work=build/bench-similarity
rm -rf "$work"
mkdir -p "$work"
python3 tests/similarity/classes.py mutated "$work/class" 1000 1 0.1 || exit 1
: >"$work/times"
for run in 1 2 3 4 5; do
    start=$(date +%s.%N)
    build/grade --similarity "$work/class" --out "$work/out" >"$work/last.log" 2>&1 || { cat "$work/last.log"; exit 1; }
    end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }" >>"$work/times"
done
t=$(median <"$work/times")
printf 'similarity of 1000 submissions (499500 pairs): median %.2f s (runs: %s); %s\n' "$t" \
    "$(tr '\n' ' ' <"$work/times")" "$(sed 's/;.*//' "$work/last.log")"

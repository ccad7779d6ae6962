#!/bin/sh
# Batch benchmark: throughput on 20 copies of the correct solution with -j 2
# (target: at least 4 a second), and a class of 100 with 10 hostile
# submissions (target: at most 60 s). Three runs each; the medians.
cd "$(dirname "$0")/../.." || exit 1
# The sample submissions, assembled from what each changes in the reference.
make -s samples >/dev/null || exit 1
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
work=build/bench-batch
rm -rf "$work"
mkdir -p "$work/correct" "$work/class"
for i in $(seq -w 1 20); do cp -R build/samples/correct-reference-copy "$work/correct/student-$i"; done
i=0
for hostile in build/samples/hostile-*; do
    [ $i -lt 10 ] || break
    cp -R "$hostile" "$work/class/zz-$(basename "$hostile")"
    i=$((i + 1))
done
correct=$((100 - i))
n=0
for variant in build/samples/correct-*; do
    for copy in $(seq 1 $(( (correct + 7) / 8 ))); do
        [ $n -lt $correct ] || break
        cp -R "$variant" "$work/class/$(basename "$variant")-$copy"
        n=$((n + 1))
    done
done
timed() {
    start=$(date +%s.%N)
    build/grade --batch "$1" --out "$2" -j 2 --force >/dev/null 2>&1
    end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }"
}
: >"$work/correct.times"
: >"$work/class.times"
for run in 1 2 3; do
    timed "$work/correct" "$work/out-correct" >>"$work/correct.times"
    timed "$work/class" "$work/out-class" >>"$work/class.times"
done
t=$(median <"$work/correct.times")
printf 'batch of 20 correct submissions, -j 2: median %.2f s, %.1f submissions a second (runs: %s)\n' "$t" \
    "$(awk "BEGIN { print 20 / $t }")" "$(tr '\n' ' ' <"$work/correct.times")"
t=$(median <"$work/class.times")
hostile=$(ls "$work/class" | grep -c '^zz-hostile')
printf 'batch of %d (%d hostile), -j 2: median %.2f s (runs: %s)\n' "$(ls "$work/class" | wc -l)" "$hostile" "$t" \
    "$(tr '\n' ' ' <"$work/class.times")"

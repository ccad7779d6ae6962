#!/bin/sh
# Stage budget benchmark: the hostile samples whose one function hangs or
# floods its output, graded on a quiet machine and on one kept busy by four
# spinning processes (on top of whatever else runs): the wall time of each
# (median of three; target: at most 10 s, busy or not), its total and the
# stage that lost marks (target: only the hostile function's stage), and the
# time each stage took (--timings).
cd "$(dirname "$0")/../.." || exit 1
# The sample submissions, assembled from what each changes in the reference.
make -s samples >/dev/null || exit 1
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
log=build/bench-stages.log
: >"$log"

# grade_three SAMPLE: prints "median-seconds total stages-lost"; the last run's timings go to the log.
grade_three() {
    for i in 1 2 3; do
        start=$(date +%s.%N)
        build/grade --timings --format json "build/samples/$1" >build/bench-stages.json 2>build/bench-stages.err ||
            { echo "grading $1 failed" >&2; exit 1; }
        end=$(date +%s.%N)
        awk "BEGIN { print $end - $start }"
    done | median | tr '\n' ' '
    python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
lost = [s["id"] for s in d["stages"] if s["score"] < s["max_score"]]
print("%.2f/%.0f  lost: %s" % (d["score"], d["max_score"], " ".join(lost) or "none"))' build/bench-stages.json
    grep "by stage" build/bench-stages.err | sed "s|^|$1: |" >>"$log"
}

samples="hostile-flood-rotation hostile-setup-loops hostile-infinite-loop hostile-output-flood"
echo "hostile samples, quiet machine (median wall seconds of 3, total, stages that lost marks):"
for sample in $samples; do
    printf '  %-28s %s\n' "$sample" "$(grade_three "$sample")"
done
spinners=""
for i in 1 2 3 4; do
    sh -c 'while :; do :; done' &
    spinners="$spinners $!"
done
echo "the same with four spinning processes:"
for sample in $samples; do
    printf '  %-28s %s\n' "$sample" "$(grade_three "$sample")"
done
kill $spinners
wait 2>/dev/null
echo "each stage's time in the last run of each (seconds):"
sed 's/^/  /' "$log"

#!/bin/sh
# viewer.sh - times the reference renderer: five runs of
# `build/reference/raycaster --bench 3000` (each frame turns the player a
# step, casts 640 rays and draws the textured 640x480 scene), each run's line,
# then the median fps against the target of 1000 fps. Each run also shows
# the fps by the CPU time it used (user + system), which a busy machine
# disturbs far less than the wall-clock fps the target is for. The viewer is built by
# make (`make bench` builds first); this script builds nothing.
#   RUNS=N FRAMES=N   change the number of runs (odd is best) and frames a run
#   BENCH_STRICT=1    exit 1 when the median is below the target
cd "$(dirname "$0")/../.." || exit 1
viewer=build/reference/raycaster
runs=${RUNS:-5}
frames=${FRAMES:-3000}
target=1000

[ -x "$viewer" ] || { echo "bench viewer: no $viewer; run make first" >&2; exit 1; }
echo "bench viewer: $runs runs of $viewer --bench $frames (the textured 640x480 scene)"
# The CPU seconds used by this shell's children so far: POSIX `times`, run in
# this shell (a subshell would count its own children, none), second line.
times_file=${TMPDIR:-/tmp}/bench-viewer-times.$$
trap 'rm -f "$times_file" "$times_file.before" "$times_file.after"' EXIT
child_cpu() {
    times >"$times_file"
    awk 'NR == 2 {
        total = 0
        for (i = 1; i <= 2; i++) { split($i, part, "m"); sub("s", "", part[2]); total += part[1] * 60 + part[2] }
        printf "%.6f\n", total
    }' "$times_file"
}
all=""
cpu_all=""
i=0
while [ $i -lt "$runs" ]; do
    i=$((i + 1))
    child_cpu >"$times_file.before"
    before=$(cat "$times_file.before")
    line=$("$viewer" --bench "$frames") || { echo "bench viewer: run $i failed: $line" >&2; exit 1; }
    child_cpu >"$times_file.after"
    after=$(cat "$times_file.after")
    cpu_fps=$(awk -v a="$before" -v b="$after" -v n="$frames" 'BEGIN { t = b - a; print (t > 0) ? int(n / t + 0.5) : 0 }')
    fps=$(printf '%s\n' "$line" | sed -n 's/.*: \([0-9][0-9]*\) fps$/\1/p')
    [ -n "$fps" ] || { echo "bench viewer: run $i printed no fps: $line" >&2; exit 1; }
    echo "  run $i: $line (by CPU time: $cpu_fps fps)"
    all="$all $fps"
    cpu_all="$cpu_all $cpu_fps"
done
median_of() {
    # shellcheck disable=SC2086 # a list of numbers, split on purpose
    printf '%s\n' $1 | sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : int((v[NR / 2] + v[NR / 2 + 1]) / 2) }'
}
median=$(median_of "$all")
cpu_median=$(median_of "$cpu_all")
echo "bench viewer: median by CPU time $cpu_median fps"
if [ "$median" -ge "$target" ]; then
    echo "bench viewer: median $median fps over $runs runs (target >= $target fps: met)"
else
    echo "bench viewer: median $median fps over $runs runs (target >= $target fps: NOT MET)"
    [ "${BENCH_STRICT:-0}" = 1 ] && exit 1
fi
exit 0

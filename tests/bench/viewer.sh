#!/bin/sh
# viewer.sh - times the reference renderer: five runs of
# `build/reference/raycaster --bench 3000` (each frame turns the player a
# step, casts 640 rays and draws the textured 640x480 scene), each run's line,
# then the median fps against the target of 1000 fps. The viewer is built by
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
all=""
i=0
while [ $i -lt "$runs" ]; do
    i=$((i + 1))
    line=$("$viewer" --bench "$frames") || { echo "bench viewer: run $i failed: $line" >&2; exit 1; }
    fps=$(printf '%s\n' "$line" | sed -n 's/.*: \([0-9][0-9]*\) fps$/\1/p')
    [ -n "$fps" ] || { echo "bench viewer: run $i printed no fps: $line" >&2; exit 1; }
    echo "  run $i: $line"
    all="$all $fps"
done
median=$(printf '%s\n' $all | sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : int((v[NR / 2] + v[NR / 2 + 1]) / 2) }')
if [ "$median" -ge "$target" ]; then
    echo "bench viewer: median $median fps over $runs runs (target >= $target fps: met)"
else
    echo "bench viewer: median $median fps over $runs runs (target >= $target fps: NOT MET)"
    [ "${BENCH_STRICT:-0}" = 1 ] && exit 1
fi
exit 0

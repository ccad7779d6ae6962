#!/bin/sh
# Grading benchmark: the median wall time of grading the correct solution end
# to end (five runs), and where it goes, for Part 1 and for both parts (the
# reference's four files, --part all); then hostile submissions' times, among them the build's own
# hostile cases (many symbols, a renaming retry).
# Target: at most 0.5 s for the correct one (either way); a hostile one within the bound on a grade
# (core/limits.h: PART1_GRADE_SECONDS), its build within BUILD_SECONDS.
cd "$(dirname "$0")/../.." || exit 1
# The sample submissions, assembled from what each changes in the reference.
make -s samples >/dev/null || exit 1
median() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
# print_parts LOG: the median of each part of --timings' lines in LOG.
print_parts() {
    for part in compile link runs total; do
        printf '  %-8s median %s\n' "$part" "$(sed -n "s/.* $part \([0-9.]*\) s.*/\1/p" "$1" | median)"
    done
}
runs=5
log=build/bench-grader.log
: >"$log"
for i in $(seq $runs); do
    build/grade --timings --format json build/samples/correct-reference-copy 2>>"$log" >/dev/null || exit 1
done
echo "grading the correct solution, $runs runs (seconds):"
print_parts "$log"
# Both parts: the reference's four files, graded with --part all.
full=build/bench-full-submission
rm -rf "$full" && mkdir -p "$full" && cp reference/linalg.c reference/player.c reference/raycaster.c reference/renderer.c "$full/"
log=build/bench-grader-all.log
: >"$log"
walls=build/bench-grader-all.walls
: >"$walls"
for i in $(seq $runs); do
    start=$(date +%s.%N)
    build/grade --part all --timings --format json "$full" 2>>"$log" >/dev/null || exit 1
    end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }" >>"$walls"
done
echo "grading all four files with --part all (Part 1 and Part 2, 20 marks), $runs runs (seconds):"
print_parts "$log"
printf '  %-8s median %s (the whole command: making the checks, grading, the report)\n' wall "$(median <"$walls")"
echo "hostile submissions (seconds, one run each):"
for dir in build/samples/hostile-infinite-loop build/samples/hostile-ignore-signals \
           build/samples/hostile-output-flood build/samples/hostile-memory-hog; do
    start=$(date +%s.%N)
    build/grade --format json "$dir" >/dev/null || exit 1
    end=$(date +%s.%N)
    printf '  %-40s %.2f\n' "$(basename "$dir")" "$(awk "BEGIN { print $end - $start }")"
done
for dir in build/samples/hostile-textured-loops build/samples/hostile-untextured-writes-off-screen; do
    start=$(date +%s.%N)
    build/grade --part 2 --format json "$dir" >/dev/null || exit 1
    end=$(date +%s.%N)
    printf '  %-40s %.2f (--part 2)\n' "$(basename "$dir")" "$(awk "BEGIN { print $end - $start }")"
done
# The build's own hostile cases: names by the hundred thousand (the sample's 20,000, and 200,000 as first
# reported) and a file compiled again under other names on each try; the grader's time must stay bounded.
many=build/bench-200000-symbols
rm -rf "$many" && cp -R build/samples/hostile-many-symbols "$many"
sed -i 's/\.rept 20000/.rept 200000/' "$many/linalg.c" "$many/player.c"
echo "hostile builds, 3 runs each (seconds, medians; the bound on a build is core/limits.h's BUILD_SECONDS):"
for dir in build/samples/hostile-many-symbols "$many" build/samples/hostile-renaming-retry; do
    log=build/bench-hostile-build.log
    : >"$log"
    for i in 1 2 3; do
        build/grade --timings --format json "$dir" 2>>"$log" >/dev/null || exit 1
    done
    printf '  %-40s' "$(basename "$dir")"
    for part in compile link total; do
        printf ' %s %s' "$part" "$(sed -n "s/.* $part \([0-9.]*\) s.*/\1/p" "$log" | median)"
    done
    echo
done
echo "the student kit's self-check of the reference's files (seconds, median of 5; target well under 2):"
kit=build/bench-kit
rm -rf "$kit" && cp -R dist/raycaster-student "$kit" 2>/dev/null || { echo "  (make dist first)"; exit 0; }
cp reference/*.c "$kit/"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make -s check >/dev/null 2>&1) || { echo "  the kit's make check failed"; exit 1; }
for i in 1 2 3 4 5; do
    start=$(date +%s.%N)
    (cd "$kit" && ./check --format json >/dev/null) || exit 1
    end=$(date +%s.%N)
    awk "BEGIN { print $end - $start }"
done | median | sed 's/^/  /'

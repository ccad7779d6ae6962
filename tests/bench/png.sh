#!/bin/sh
# png.sh - the engine's PNG encoder on real pictures: the reference's textured
# scene and both views (as --png writes them) and every handout figure. For
# each, the bytes pngEncode gives for its pixels (what --png and make handout
# write) and the median encode time of RUNS runs, by the wall clock and by CPU
# time. tests/bench/png_encode.c does the timing; it is built here, into
# build/bench/, with the grader's decoder to read the pictures' pixels.
#   RUNS=N      encodes of each picture (odd is best; default 9)
cd "$(dirname "$0")/../.." || exit 1
viewer=build/reference/raycaster
runs=${RUNS:-9}
out=build/bench/png
cc=${CC:-cc}

[ -x "$viewer" ] || { echo "bench png: no $viewer; run make first" >&2; exit 1; }
rm -rf "$out" && mkdir -p "$out" || exit 1
$cc -std=gnu99 -O2 -Wall -Wextra -Iskeleton/engine -Igrader tests/bench/png_encode.c \
    skeleton/engine/png.c grader/compare/png_decode.c grader/core/inflate.c -o "$out/png_encode" ||
    { echo "bench png: the benchmark does not build" >&2; exit 1; }
"$viewer" --png "$out/textured-scene.png" --view scene || exit 1
"$viewer" --png "$out/textured-both.png" --view both --keys wwwwwaaaaa || exit 1

echo "bench png: pngEncode, median of $runs runs each"
"$out/png_encode" "$runs" "$out/textured-scene.png" "$out/textured-both.png" handout/figures/*.png || exit 1
total=$(cat handout/figures/*.png | wc -c)
echo "bench png: the committed handout figures hold $total bytes in all"

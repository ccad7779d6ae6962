#!/bin/sh
# kit-2015: files written against the 2015 kit build, play and self-check in
# the student kit as they are (issue 9). For each of the samples
# correct-2015-kit (every provided function and global in the student files)
# and correct-2015-static (static student functions, static forward
# declarations), in a copy of a fresh `make dist` kit holding the sample's
# four files:
#   - `make` builds ./raycaster (the compiler's warnings are counted and
#     shown, not failed: 2015 code may warn);
#   - `./raycaster --png --view both --keys wwwwaaaa` draws a frame that is
#     not blank and is the reference viewer's frame for the same keys, as far
#     as the contract pins a correct renderer: each pixel is the reference's, or the
#     reference's one row up or down (a texel either way, or a wall's end row
#     going either way);
#   - `make check` gives 20.00 / 20.00 (both parts), and `./check --format json` score 20.
# Last, `build/grade --batch` on the assembled 2015 samples gives the correct
# and the Part-1-complete ones 10.00.
. tests/suites/lib.sh
grade=build/grade
viewer=build/reference/raycaster
keys=wwwwaaaa
[ -x "$grade" ] && [ -x "$viewer" ] || fail "no $grade or $viewer; run make first"
work=$(cd "$(scratch kit-2015)" && pwd)
samples=$(assembled_samples)

dist=$(student_kit kit-2015) || fail "make dist failed"
ok "make dist wrote a fresh kit"
"$viewer" --png "$work/reference.png" --view both --keys $keys || fail "the reference viewer did not render"

for sample in correct-2015-kit correct-2015-static; do
    kit="$work/$sample"
    cp -R "$dist" "$kit"
    for file in linalg.c player.c raycaster.c renderer.c; do
        [ -f "$samples/$sample/$file" ] || fail "$sample has no $file"
        cp "$samples/$sample/$file" "$kit/$file"
    done

    # The kit's own make, outside ours (MAKEFLAGS would carry our -s and jobs into it).
    (cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make >"$work/$sample-make.log" 2>&1) ||
        fail "$sample: make in the kit failed: $(grep -m 5 -i "error" "$work/$sample-make.log")"
    [ -x "$kit/raycaster" ] || fail "$sample: make built no ./raycaster"
    warnings=$(grep -c "warning:" "$work/$sample-make.log")
    if [ "$warnings" -eq 0 ]; then
        ok "$sample: the kit builds its four files as they are, without a warning"
    else
        grep "warning:" "$work/$sample-make.log" | sed 's/^/    /'
        ok "$sample: the kit builds its four files as they are, with $warnings warnings (above)"
    fi

    (cd "$kit" && ./raycaster --png frame.png --view both --keys $keys) || fail "$sample: ./raycaster --png failed"
    python3 - "$kit/frame.png" "$work/reference.png" <<'PY' || fail "$sample: the frame is not the reference's"
import os, sys
sys.path.insert(0, os.path.join("tests", "kit"))
import png_pixels  # tests/kit/png_pixels.py: tests/png_decode.py's decoder

student_path, reference_path = sys.argv[1:]
width, height, student = png_pixels.decode(student_path)
reference_width, reference_height, reference = png_pixels.decode(reference_path)
assert (width, height) == (reference_width, reference_height) == (1280, 480), (width, height)
scene_width = width // 2  # --view both: the scene on the left, the map on the right

def pixel(data, x, y):
    at = (y * width + x) * 3
    return data[at:at + 3]

colours = {pixel(student, x, y) for y in range(0, height, 4) for x in range(0, scene_width, 4)}
assert len(colours) > 16, f"the scene is blank or nearly: {len(colours)} colours"
assert pixel(student, 0, 0) == bytes((0x65, 0x65, 0x65)), f"the top left is not the ceiling: {pixel(student, 0, 0)}"
assert pixel(student, 0, height - 1) == bytes((0xAA, 0xAA, 0xAA)), "the bottom left is not the floor"

same = shifted = 0
for y in range(height):
    for x in range(width):
        mine = pixel(student, x, y)
        if mine == pixel(reference, x, y):
            same += 1
        elif (y > 0 and mine == pixel(reference, x, y - 1)) or (y + 1 < height and mine == pixel(reference, x, y + 1)):
            shifted += 1
        else:
            raise AssertionError(f"pixel ({x}, {y}) is {mine.hex()}, the reference's {pixel(reference, x, y).hex()} "
                                 "(nor its neighbour above or below)")
print(f"    {same} pixels as the reference's, {shifted} as the reference's one row up or down")
PY
    ok "$sample: ./raycaster --png --keys $keys draws the reference's frame (a texel either way)"

    (cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make check >"$work/$sample-check.txt" 2>&1) ||
        fail "$sample: make check failed: $(tail -5 "$work/$sample-check.txt")"
    # Both parts: the kit checks Part 2 too, and these files carry a complete renderer.c.
    grep -q "^Total .* 20.00 / 20.00" "$work/$sample-check.txt" ||
        fail "$sample: make check did not give 20.00 / 20.00: $(grep "^Total" "$work/$sample-check.txt")"
    (cd "$kit" && ./check --format json >"$work/$sample-check.json") || fail "$sample: ./check --format json failed"
    python3 -c '
import json, sys
result = json.load(open(sys.argv[1]))
assert result["score"] == 20 and result["max_score"] == 20, (result["score"], result["max_score"])
assert [stage["score"] for stage in result["stages"]] == [2, 1, 1, 2, 2, 2, 3, 2, 3, 2], [s["score"] for s in result["stages"]]
' "$work/$sample-check.json" || fail "$sample: ./check --format json is not 20 / 20"
    ok "$sample: make check gives 20.00 / 20.00 (both parts), and ./check --format json score 20"
done

# The grader's batch, on the assembled samples written against the 2015 kit.
class="$work/class"
mkdir -p "$class"
for sample in "$samples"/*-2015-*; do
    cp -R "$sample" "$class/"
done
expect_status 0 $grade --batch "$class" --out "$work/batch" -j 2
for sample in correct-2015-kit correct-2015-static partial-2015-part2-half; do
    grep -q "^$sample,2.00,1.00,1.00,2.00,2.00,2.00,10.00,graded," "$work/batch/marks.csv" ||
        fail "the batch did not give $sample 10.00: $(grep "^$sample," "$work/batch/marks.csv")"
done
ok "build/grade --batch gives correct-2015-kit, correct-2015-static and partial-2015-part2-half 10.00"

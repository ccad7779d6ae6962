#!/bin/sh
# compare: build/grade --compare writes both frames of both views, diff
# pictures that decode, and rays.csv; the reference agrees with itself
# everywhere; one buggy stage is named as the likely cause; bad arguments
# give a usage line and exit 2.
. tests/suites/lib.sh
grade=build/grade
work=$(scratch compare)
samples=$(assembled_samples)

expect_status 0 $grade --compare "$samples/correct-reference-copy" --out "$work/self" --keys wwwwwaaaaa
expect_output "640 of 640 agree"
expect_output "agrees with the reference everywhere"
python3 - "$work/self" <<'PY' || fail "the self-comparison's files are wrong"
import csv, os, sys, zlib, struct
out = sys.argv[1]
def pixels(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    at, idat, size = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        assert zlib.crc32(kind + body) == struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0], path
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        if kind == b"IDAT":
            idat += body
        at += 12 + length
    raw = zlib.decompress(idat)
    assert size == (640, 480) and len(raw) == 480 * (1 + 640 * 3), (path, size)
    return raw
for name in ["student-scene", "reference-scene", "diff-scene", "student-map", "reference-map", "diff-map"]:
    pixels(os.path.join(out, name + ".png"))
assert pixels(os.path.join(out, "student-scene.png")) == pixels(os.path.join(out, "reference-scene.png"))
rows = list(csv.DictReader(open(os.path.join(out, "rays.csv"))))
assert len(rows) == 640 and all(r["agrees"] == "yes" for r in rows)
assert set(rows[0]) >= {"column", "reference_x", "reference_y", "reference_type", "student_x", "student_y",
                         "student_type", "distance_error"}
assert all(float(r["distance_error"]) == 0 for r in rows)
PY
ok "the reference compared with itself: 640 rays agree, the pictures decode and match"

expect_status 0 $grade --compare "$samples/correct-reference-copy" --out "$work/no-keys"
expect_output "drew both views at the start pose (no key script"
printf '%s' "$OUT" | grep -q "played all 0" && fail "without a key script, --compare says the code played all 0 frames"
expect_status 0 $grade --compare "$samples/correct-reference-copy" --out "$work/one-key" --keys w
expect_output "played all 1 frame of the key script"
ok "--compare without a key script says the views are of the start pose; one key is one frame"

check_culprit() {
    expect_status 0 $grade --compare "$samples/$1" --out "$work/$1" --keys wwwaaa
    expect_output "likely cause: $2"
    ok "$1: the likely cause is $2"
}
check_culprit buggy-rays-mirrored "initializeRayDirections (stage 4)"
check_culprit buggy-rays-unnormalized "initializeRayDirections (stage 4)"
check_culprit buggy-raycast-longer "raycast (stage 6)"
check_culprit buggy-steps-projection "the step vectors (stage 5)"
check_culprit buggy-setup-swapped-matrices "setupRaycaster (stage 2)"
check_culprit buggy-rotation-transpose "rotatePlayer (stage 3)"
grep -q ",no$" "$work/buggy-raycast-longer/rays.csv" || fail "rays.csv does not mark the differing rays"

expect_status 0 $grade --compare "$samples/hostile-infinite-loop" --out "$work/loop"
expect_output "did not finish"
ok "a hanging submission is compared as far as it got"

expect_status 0 $grade --compare "$samples/correct-reference-copy" --out "$work/map" --map tests/maps/good-custom.txt --keys www
expect_output "agrees with the reference everywhere"
ok "--map: both play the same custom map"

expect_status 2 $grade --compare "$samples/correct-reference-copy"
expect_output "needs --out"
expect_status 2 $grade --compare "$samples/correct-reference-copy" --out "$work/x" --keys wxyz
expect_output "not a key"
expect_status 2 $grade --compare "$samples/correct-reference-copy" --out "$work/x" --map tests/maps/no-such-map.txt
expect_status 2 $grade --compare "$samples/no-such-folder" --out "$work/x"
expect_status 2 $grade --keys www "$samples/correct-reference-copy"
ok "bad arguments: a usage line or a reason, and exit 2"

# A map the viewer refuses is refused in the same words, naming the file (and the line, where there is one).
for map in tests/maps/bad-*; do
    viewer=$(build/reference/raycaster --map "$map" --png "$work/refused.png" 2>&1)
    expect_status 2 $grade --compare "$samples/correct-reference-copy" --out "$work/x" --map "$map"
    [ "$OUT" = "grade: ${viewer#raycaster: }" ] || fail "--map $map: the grader said '$OUT', the viewer '$viewer'"
    expect_output "grade: $map:"
done
ok "--map with a bad map: the viewer's message, FILE:LINE: first"

# The grader's and the kit's reports point to the comparison when something fails.
expect_status 0 $grade "$samples/buggy-raycast-longer"
expect_output "grade --compare"
ok "the text report names the comparison"

#!/bin/sh
# kit-dist: make dist writes the student kit, which holds nothing of the
# reference or the oracle, builds and runs alone from its tarball, and whose
# self-check and comparison work: 0 for the skeleton, full marks for the
# reference's files, "fix ... first" for a broken earlier stage.
. tests/suites/lib.sh
work=$(cd "$(scratch kit-dist)" && pwd)
make -s dist >"$work/dist.log" 2>&1 || fail "make dist failed: $(tail -5 "$work/dist.log")"
[ -f dist/raycaster-student.tar.gz ] || fail "no dist/raycaster-student.tar.gz"
ok "make dist wrote dist/raycaster-student/ and its tarball"

python3 - dist/raycaster-student <<'PY' || fail "the kit holds something of the reference or the oracle"
import os, re, sys
kit = sys.argv[1]
def bodies(path):
    text = open(path).read()
    lines = text.split("\n")
    found = []
    for i, line in enumerate(lines):
        if line == "{" and i > 0:
            end = lines.index("}", i)
            body = re.sub(r"\s+", "", "\n".join(lines[i + 1:end]))
            if len(body) > 30:
                found.append((path, lines[i - 1], body))
    return found
reference = [b for f in ["linalg.c", "player.c", "raycaster.c", "renderer.c"] for b in bodies(os.path.join("reference", f))]
assert len(reference) > 20, len(reference)
texts = {}
for root, dirs, files in os.walk(kit):
    for f in files:
        path = os.path.join(root, f)
        data = open(path, "rb").read()
        texts[path] = re.sub(rb"\s+", b"", data)
        assert "oracle" not in f and "reference" not in os.path.basename(root), path
for path, signature, body in reference:
    needle = body.encode()
    for kit_path, text in texts.items():
        assert needle not in text, f"{signature} of {path} is in {kit_path}"
for banned in [b"oracleReciprocalProjection", b"oracleCast", b"addRaycastChecks", b"writePublicVectors"]:
    for kit_path, text in texts.items():
        assert banned not in text, (banned, kit_path)
print(f"checked {len(reference)} reference bodies against {len(texts)} kit files")
PY
ok "no reference function body, and nothing of the oracle or the generators, is in the kit"

mkdir -p "$work/unpacked"
tar -xzf dist/raycaster-student.tar.gz -C "$work/unpacked" || fail "the tarball does not unpack"
kit="$work/unpacked/raycaster-student"
(cd "$kit" && make -s >/dev/null 2>&1) || fail "the kit does not build alone"
[ -x "$kit/raycaster" ] || fail "the kit built no ./raycaster"
(cd "$kit" && ./raycaster --png start.png --view both) || fail "the kit's viewer does not render"
ok "the unpacked kit builds with make and renders"

(cd "$kit" && make -s check >"$work/check-skeleton.txt" 2>&1) || fail "make check failed: $(tail -5 "$work/check-skeleton.txt")"
grep -q "Total .* 0.00 / 10.00" "$work/check-skeleton.txt" || fail "the skeleton does not score 0 in the self-check"
ok "make check runs the self-check: the unedited skeleton scores 0"

cp reference/linalg.c "$kit/"
cp tests/submissions/buggy-reciprocal-is-projection/linalg.c "$kit/linalg.c"
cp reference/player.c reference/raycaster.c "$kit/"
(cd "$kit" && ./check --stage steps >"$work/check-fix.txt") || fail "./check --stage steps failed"
grep -q "fix homogeneousReciprocalVectorProjection first" "$work/check-fix.txt" ||
    fail "a step function on a broken reciprocal projection does not say to fix it first"
ok "a stage on a broken earlier stage says 'fix ... first'"

cp reference/linalg.c reference/player.c reference/raycaster.c reference/renderer.c "$kit/"
start=$(date +%s.%N)
(cd "$kit" && ./check --format json >"$work/check.json") || fail "./check --format json failed"
end=$(date +%s.%N)
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["score"] == 20, d["score"]; assert [s["id"] for s in d["stages"]] == ["linalg","setup","rotation","rayinit","steps","raycast","height","untextured","textured","texcol"]' "$work/check.json" ||
    fail "the reference does not get full marks in the self-check"
seconds=$(awk "BEGIN { print $end - $start }")
ok "the reference's four files get 20/20 in ./check --format json (Part 2 joins once renderer.c is started), in $seconds s"

(cd "$kit" && ./check --stage nosuch >/dev/null 2>&1)
[ $? -eq 2 ] || fail "./check --stage nosuch did not exit 2"
(cd "$kit" && ./check --help | grep -q -- "--stage") || fail "./check --help"
ok "./check: --help, and exit 2 for a bad argument"

(cd "$kit" && make -s compare >"$work/compare.txt" 2>&1) || fail "make compare failed: $(tail -5 "$work/compare.txt")"
[ "$(grep -c "agrees with the reference everywhere" "$work/compare.txt")" -eq 3 ] ||
    fail "the reference does not agree with the kit's stored runs: $(head -20 "$work/compare.txt")"
for f in student-scene.png reference-scene.png diff-scene.png student-map.png reference-map.png diff-map.png rays.csv; do
    [ -s "$kit/compare/walk-and-turn/$f" ] || fail "make compare did not write $f"
done
cp tests/submissions/buggy-rays-mirrored/raycaster.c "$kit/raycaster.c"
(cd "$kit" && make -s compare >"$work/compare-buggy.txt" 2>&1) || fail "make compare on a buggy file failed"
grep -q "likely cause: initializeRayDirections (stage 4)" "$work/compare-buggy.txt" || fail "the kit's comparison missed the culprit"
ok "make compare: the reference agrees with the stored runs; mirrored rays are traced to stage 4"

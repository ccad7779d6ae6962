#!/bin/sh
# kit-dist: make dist writes the student kit, which holds nothing of the
# reference or the oracle, builds and runs alone from its tarball, and whose
# self-check and comparison work: 0 for the skeleton, full marks for the
# reference's files, "fix ... first" for a broken earlier stage.
. tests/suites/lib.sh
work=$(cd "$(scratch kit-dist)" && pwd)
samples=$(assembled_samples)
dist=$(student_kit kit-dist) || fail "make dist failed"
[ -f "$dist.tar.gz" ] || fail "no $dist.tar.gz"
ok "make dist wrote raycaster-student/ and its tarball"

python3 - "$dist" <<'PY' || fail "the kit holds something of the reference or the oracle"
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
for banned in [b"oracleReciprocalProjection", b"oracleCast", b"addRaycastChecks", b"writePublicVectors",
               b"appendProgrammingBank", b"quizJudge"]:
    for kit_path, text in texts.items():
        assert banned not in text, (banned, kit_path)
print(f"checked {len(reference)} reference bodies against {len(texts)} kit files")
PY
ok "no reference function body, and nothing of the oracle or the generators, is in the kit"

# The engine's map for students: the kit ships it, and it names every file of the engine and nothing else.
python3 - "$dist/engine" <<'PY' || fail "engine/README.md is not the kit's map of its engine"
import os, re, sys
engine = sys.argv[1]
text = open(os.path.join(engine, "README.md")).read()
shipped = {f for f in os.listdir(engine) if f != "README.md"}
# The files a table row is about: the backquoted names in its first cell.
named = {name.rstrip("/") for line in text.splitlines() if line.startswith("| `")
         for name in re.findall(r"`([^`]+)`", line.split("|")[1])}
assert shipped, "the kit has no engine/"
assert not shipped - named, f"engine/README.md does not name {sorted(shipped - named)}"
assert not named - shipped, f"engine/README.md names {sorted(named - shipped)}, which the kit's engine/ lacks"
assert "## Read these" in text and "## Never needed" in text, "engine/README.md lacks its two lists"
print(f"engine/README.md names all {len(shipped)} files of engine/")
PY
ok "the kit's engine/README.md names every file of its engine/, each as one to read or one never needed"

mkdir -p "$work/unpacked"
tar -xzf "$dist.tar.gz" -C "$work/unpacked" || fail "the tarball does not unpack"
kit="$work/unpacked/raycaster-student"

# What the kit's README cites is in the kit: the handout (appendix E and all) and every figure it shows.
python3 - "$kit" <<'PY' || fail "the kit lacks something its README or its handout points at"
import os, re, sys
kit = sys.argv[1]
readme = open(os.path.join(kit, "README.md"), encoding="utf-8").read()
handout = os.path.join(kit, "handout", "handout.md")
assert open(handout, "rb").read() == open("handout/handout.md", "rb").read(), "the kit's handout is not the repo's"
text = open(handout, encoding="utf-8").read()
assert "appendix E" in readme and "## Appendix E" in text, "the README cites an appendix E the handout lacks"
for path in set(re.findall(r"`((?:handout|engine|tools)/[^`\s]*)`", readme)):
    assert os.path.exists(os.path.join(kit, path)), f"the README names {path}, which the kit lacks"
figures = set(re.findall(r"\((figures/[^)\s]+\.png)\)", text))
assert figures, "the handout shows no figures?"
for figure in figures:
    assert os.path.isfile(os.path.join(kit, "handout", figure)), f"the handout shows {figure}, which the kit lacks"
print(f"the kit's handout and its {len(figures)} figures")
PY
ok "the kit ships the handout its README cites, with every figure the handout shows"
(cd "$kit" && make -s >/dev/null 2>&1) || fail "the kit does not build alone"
[ -x "$kit/raycaster" ] || fail "the kit built no ./raycaster"
(cd "$kit" && ./raycaster --png start.png --view both) || fail "the kit's viewer does not render"
ok "the unpacked kit builds with make and renders"

# As a student runs it: not inside another make (make test), whose settings would reach the kit's.
(cd "$kit" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make check >"$work/check-skeleton.txt" 2>&1) ||
    fail "make check failed: $(tail -5 "$work/check-skeleton.txt")"
grep -q "Total .* 0.00 / 10.00" "$work/check-skeleton.txt" || fail "the skeleton does not score 0 in the self-check"
before=$(sed '/^Ray caster self-check/,$d' "$work/check-skeleton.txt")
[ "$before" = "building the self-check..." ] ||
    fail "the first make check printed more than one line before the report: $(printf '%s' "$before" | head -3)"
(cd "$kit" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make check >"$work/check-again.txt" 2>&1) ||
    fail "a second make check failed"
head -1 "$work/check-again.txt" | grep -q "^Ray caster self-check" || fail "a second make check built again"
ok "make check runs the self-check: one line while it builds, then the unedited skeleton scores 0"

cp reference/linalg.c "$kit/"
cp "$samples/buggy-reciprocal-is-projection/linalg.c" "$kit/linalg.c"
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
(cd "$kit" && ./check --help >"$work/check-help.txt") || fail "./check --help"
# --help lists every entry of ./check's options table (grader/kit/check.c), each as an option line.
check_options=$(option_names grader/kit/check.c)
[ "$(printf '%s\n' "$check_options" | wc -l)" -ge 5 ] || fail "found only $(echo $check_options) in check.c's options table"
for option in $check_options $(option_aliases grader/kit/check.c); do
    grep -qE -- "^  (-[a-z], )?$option([ ,]|$)" "$work/check-help.txt" || fail "./check --help does not list $option"
done
# Every bad argument: one line, exit 2, wherever it stands; a flag works as the last argument.
bad_values="--stage nosuch|--part 3|--format yaml"
for option in $(checked_options grader/kit/check.c); do
    printf '%s\n' "$bad_values" | tr '|' '\n' | grep -q -- "^$option " || fail "./check's $option has no bad value here"
done
{
    printf '%s\n' "--quiet" "--stage" "--format" "--part" "--stage linalg --nonsense" "stray"
    printf '%s\n' "$bad_values" | tr '|' '\n'
} | while read -r args; do
    # shellcheck disable=SC2086
    said=$(cd "$kit" && ./check $args 2>&1 >/dev/null)
    status=$?
    [ "$status" -eq 2 ] || fail "./check $args exited $status, wanted 2"
    [ "$(printf '%s\n' "$said" | wc -l)" -eq 1 ] || fail "./check $args said more than one line: $said"
done || exit 1
printf '%s\n' "$bad_values" | tr '|' '\n' | while read -r option value; do
    said=$(cd "$kit" && ./check "$option" "$value" 2>&1 >/dev/null)
    printf '%s' "$said" | grep -q -- "^check: $option takes .*, not $value (" ||
        fail "./check $option $value does not say what $option takes: $said"
done || exit 1
(cd "$kit" && ./check --quiet 2>&1 | grep -q "unknown option --quiet") || fail "./check --quiet is not called unknown"
(cd "$kit" && ./check --stage 2>&1 | grep -q "needs a value") || fail "./check --stage does not say it needs a value"
(cd "$kit" && ./check --stage linalg --quiet-output >/dev/null) || fail "./check --stage linalg --quiet-output failed"
ok "./check: --help lists its options; a bad argument anywhere gets one line and exit 2 (a bad value: what it takes); flags work last"

# --stage on a file whose only bug is in that stage: the stages it calls are run, pass, and take no blame.
for sample in buggy-rays-mirrored buggy-rotation-transpose buggy-steps-no-wall-size buggy-raycast-longer; do
    stage=$(awk '$2 == "lost" { print $1 }' "$samples/$sample/EXPECT")
    hint=$(sed -n 's/^hint "\(.*\)"$/\1/p' "$samples/$sample/EXPECT" | head -1)
    [ -n "$stage" ] && [ -n "$hint" ] || fail "$sample/EXPECT names no lost stage or no hint"
    cp reference/linalg.c reference/player.c reference/raycaster.c "$kit/"
    cp "$samples/$sample"/*.c "$kit/"
    (cd "$kit" && ./check --stage "$stage" >"$work/stage-$stage.txt") || fail "./check --stage $stage failed"
    grep -q "first (" "$work/stage-$stage.txt" && fail "$sample: ./check --stage $stage blames a stage it did not run: $(grep "first (" "$work/stage-$stage.txt" | head -1)"
    grep -qF "$hint" "$work/stage-$stage.txt" || fail "$sample: ./check --stage $stage does not give the hint '$hint'"
done
ok "./check --stage X: no blame on stages not run; the stage's own hint shows"

# Within stage 1: the projections call the dot product, so a broken one is named.
cp reference/linalg.c reference/player.c reference/raycaster.c "$kit/"
cp "$samples/buggy-dot-includes-z/linalg.c" "$kit/linalg.c"
(cd "$kit" && ./check --stage linalg >"$work/dot.txt") || fail "./check --stage linalg failed"
grep -q "fix homogeneousVectorDotProduct first (Stage 1: linear algebra): homogeneousVectorProjection uses it" \
    "$work/dot.txt" || fail "a projection on a broken dot product does not say to fix the dot product first"
ok "a projection on a broken dot product says 'fix homogeneousVectorDotProduct first'"

# The self-check's marks and the grader's, on every buggy sample. They must agree, within a tenth of the
# stage's marks (the public cases are fewer), on every stage the self-check did not mark on a broken
# function of the student's that it calls ("fix ... first"): README.md says so, and why those differ.
grep -q "a tenth of that stage's marks" "$kit/README.md" || fail "the kit's README does not say how far its marks may differ"
class="$work/class"
mkdir -p "$class"
for sample in "$samples"/buggy-*; do
    cp -R "$sample" "$class/"
done
build/grade --batch "$class" --out "$work/class-marks" -j 2 >/dev/null 2>&1 || fail "the batch of buggy samples failed"
for sample in "$class"/*; do
    rm -f "$kit/linalg.c" "$kit/player.c" "$kit/raycaster.c"
    cp skeleton/linalg.c skeleton/player.c skeleton/raycaster.c "$kit/"
    cp "$sample"/*.c "$kit/" 2>/dev/null
    (cd "$kit" && ./check --quiet-output >"$work/kit-$(basename "$sample").txt") || fail "./check failed on $sample"
done
python3 - "$work" <<'PY' || fail "the self-check and the grader disagree on a buggy sample"
import csv, glob, os, re, sys
work = sys.argv[1]
ids = ["linalg", "setup", "rotation", "rayinit", "steps", "raycast"]
grader = {row["submission"]: row for row in csv.DictReader(open(os.path.join(work, "class-marks", "marks.csv")))}
compared = 0
timed = []
for path in sorted(glob.glob(os.path.join(work, "kit-*.txt"))):
    name = os.path.basename(path)[4:-4]
    # A function that hangs is stopped by the stage's time on the clock, so how many of its cases finish
    # first depends on the machine's load: such a sample's marks are compared by the submissions suite's
    # EXPECT ("lost"), not here.
    if grader[name]["status"].startswith("timeout"):
        timed.append(name)
        continue
    stages = re.split(r"^Stage \d: ", open(path).read(), flags=re.M)[1:]
    assert len(stages) == 6, (name, len(stages))
    for stage_id, text in zip(ids, stages):
        score, top = map(float, re.search(r"(\d+\.\d\d) / (\d+\.\d\d)", text.split("\n")[0]).groups())
        if re.search(r"^ +fix \w+ first \(", text, flags=re.M):
            continue
        marked = float(grader[name][stage_id])
        assert (score >= top) == (marked >= top), f"{name} {stage_id}: the self-check gives {score}, the grader {marked}"
        assert abs(score - marked) <= top / 10 + 1e-9, f"{name} {stage_id}: the self-check gives {score}, the grader {marked}"
        compared += 1
print(f"compared {compared} stages of {len(grader) - len(timed)} samples (left out, for hanging: {', '.join(timed)})")
assert compared > 150, compared
PY
ok "the self-check's stage marks are the grader's (within a tenth) on every buggy sample, except where it says 'fix ... first'"
grep -q "a column of exactly WORLD_GRID_COLUMNS" "$work/kit-buggy-raycast-far-edge.txt" ||
    fail "the self-check does not name the far map bound off by one: $(grep -A3 'FAIL.*raycast' "$work/kit-buggy-raycast-far-edge.txt" | head -5)"
ok "the self-check names a walk past the map's far edge (its public vectors keep the hang hint)"
cp reference/linalg.c reference/player.c reference/raycaster.c reference/renderer.c "$kit/"

(cd "$kit" && make -s compare >"$work/compare.txt" 2>&1) || fail "make compare failed: $(tail -5 "$work/compare.txt")"
[ "$(grep -c "agrees with the reference everywhere" "$work/compare.txt")" -eq 3 ] ||
    fail "the reference does not agree with the kit's stored runs: $(head -20 "$work/compare.txt")"
for f in student-scene.png reference-scene.png diff-scene.png student-map.png reference-map.png diff-map.png rays.csv; do
    [ -s "$kit/compare/walk-and-turn/$f" ] || fail "make compare did not write $f"
done
cp "$samples/buggy-rays-mirrored/raycaster.c" "$kit/raycaster.c"
(cd "$kit" && make -s compare >"$work/compare-buggy.txt" 2>&1) || fail "make compare on a buggy file failed"
grep -q "likely cause: initializeRayDirections (stage 4)" "$work/compare-buggy.txt" || fail "the kit's comparison missed the culprit"
ok "make compare: the reference agrees with the stored runs; mirrored rays are traced to stage 4"

#!/bin/sh
# part2: Part 2 (renderer.c) is graded as Part 1 is. Every Part 2 sample of
# tests/submissions/ (its EXPECT says "part 2"; its renderer.c is assembled) is graded
# beside the reference's linalg.c, player.c and raycaster.c, with --part 2
# (its EXPECT as it is) and with --part all (Part 1's stages full, then its
# EXPECT's), and in a batch of each part (marks.csv's columns and statuses).
# Then --part and the options that follow it (--stage, --list-checks,
# --scheme, the formats, --compare), and the student kit: ./check --part 2,
# Part 2 joining ./check once renderer.c is started, and make compare
# leaving the scene out until then.
. tests/suites/lib.sh
grade=build/grade
checker=tests/check_expectations.py
[ -x "$grade" ] || fail "no $grade; run make first"
work=$(cd "$(scratch part2)" && pwd)
# Part 2's samples: those of tests/submissions whose EXPECT says "part 2", as make samples assembles them.
all_samples=$(assembled_samples)
samples=$work/part2-samples
rm -rf "$samples" && mkdir -p "$samples" || fail "cannot make $samples"
for expect in "$all_samples"/*/EXPECT; do
    grep -q '^part 2$' "$expect" && { cp -R "$(dirname "$expect")" "$samples/" || fail "cannot copy $expect's sample"; }
done

# --- The samples, assembled: each renderer.c with the reference's other three files --------------
mkdir -p "$work/class"
count=0
for expect in "$samples"/*/EXPECT; do
    dir=$(dirname "$expect")
    name=$(basename "$dir")
    mkdir -p "$work/class/$name"
    cp reference/linalg.c reference/player.c reference/raycaster.c "$dir/renderer.c" "$work/class/$name/"
    count=$((count + 1))
done
[ "$count" -ge 15 ] || fail "only $count samples in $samples"
buggy=$(ls "$samples" | grep -c '^buggy-')
correct=$(ls "$samples" | grep -c '^correct-')
[ "$buggy" -ge 12 ] && [ "$correct" -ge 3 ] || fail "$samples holds $buggy buggy and $correct correct samples"
ok "assembled $count samples ($buggy buggy, $correct correct) beside the reference's Part 1 files"

# Grades the class in a batch with the given --part into SCRATCH/batch-PART: a result.json per sample.
grade_class() {
    expect_status 0 $grade --batch "$work/class" --out "$work/batch-$1" --part "$1" -j 2
}

grade_class 2
set --
for name in $(ls "$work/class"); do
    set -- "$@" "$work/batch-2/$name/result.json" "$samples/$name/EXPECT"
done
python3 "$checker" "$@" >"$work/checked-2.txt" 2>&1 || fail "--part 2: $(grep -v '^ok ' "$work/checked-2.txt")"
ok "--part 2: all $count samples got the marks their EXPECT names, each in its own stage"

# The public cases (the student kit's ./check) catch what the hidden ones catch: the truncated start row that
# reads above the texture on a short wall; and the 2015 template's texel rows, from the screen's centre, pass both.
for name in buggy-textured-truncated-start correct-2015-centred-texture; do
    expect_status 0 $grade --part 2 --public-cases --format json "$work/class/$name"
    printf '%s\n' "$OUT" >"$work/public-$name.json"
    expect_status 0 python3 "$checker" "$work/public-$name.json" "$samples/$name/EXPECT"
done
ok "--public-cases: the truncated start row fails textured as the hidden cases do; the 2015 template passes both"

# --part all: Part 1's six stages come first, full (the reference's files), then the sample's own.
grade_class all
mkdir -p "$work/expect-all"
set --
for name in $(ls "$work/class"); do
    mkdir -p "$work/expect-all/$name"
    {
        sed 's/^part 2$/part all/' "$samples/$name/EXPECT"
        for stage in linalg setup rotation rayinit steps raycast; do echo "$stage full"; done
    } >"$work/expect-all/$name/EXPECT"
    set -- "$@" "$work/batch-all/$name/result.json" "$work/expect-all/$name/EXPECT"
done
python3 "$checker" "$@" >"$work/checked-all.txt" 2>&1 || fail "--part all: $(grep -v '^ok ' "$work/checked-all.txt")"
python3 - "$work/batch-all/correct-2015-whole-column/result.json" "$work/batch-2/correct-2015-whole-column/result.json" <<'PY' ||
import json, sys
both, two = (json.load(open(p)) for p in sys.argv[1:])
assert [s["id"] for s in both["stages"]] == ["linalg", "setup", "rotation", "rayinit", "steps", "raycast",
                                            "height", "untextured", "textured", "texcol"], both["stages"]
assert both["score"] == both["max_score"] == 20, both["score"]
assert [s["id"] for s in two["stages"]] == ["height", "untextured", "textured", "texcol"]
assert two["max_score"] == 10 and [s["max_score"] for s in two["stages"]] == [3, 2, 3, 2], two["stages"]
PY
    fail "--part all or --part 2 has the wrong stages or marks"
python3 - "$work" "$samples" <<'PY' || fail "a sample's Part 2 differs between --part 2 and --part all"
import json, os, sys
work, samples = sys.argv[1:]
for name in os.listdir(os.path.join(work, "class")):
    two, both = (json.load(open(os.path.join(work, "batch-" + p, name, "result.json"))) for p in ("2", "all"))
    expect = open(os.path.join(samples, name, "EXPECT")).read().split("\n")
    if "status timeout" not in expect and "status crashed" not in expect:
        assert two["stages"] == both["stages"][6:], name
        continue
    # A sample that hangs or crashes (and so is restarted) spends the stage's time on the clock: in which
    # case that time ran out, and so each message, depends on how busy the machine is; the marks do not.
    def scores(stages):
        return [(s["id"], s["score"], [(c["name"], c["score"], c["passed"]) for c in s["checks"]]) for s in stages]
    assert scores(two["stages"]) == scores(both["stages"][6:]), name
PY
ok "--part all: Part 1's stages first, then Part 2's, 20 marks; --part 2 alone: height 3, untextured 2, textured 3, texcol 2"
ok "every sample's Part 2 stages are the same, check for check and message for message (one that hangs or crashes: mark for mark), under --part 2 and --part all"

# --- The batches' marks.csv: the contract's columns, and each sample's status ---------------------------------
python3 - "$work" "$samples" <<'PY' || fail "a batch's marks.csv is wrong"
import csv, os, sys
work, samples = sys.argv[1:]
part1 = ["linalg", "setup", "rotation", "rayinit", "steps", "raycast"]
part2 = ["height", "untextured", "textured", "texcol"]
for part, stages in (("2", part2), ("all", part1 + part2)):
    with open(os.path.join(work, "batch-" + part, "marks.csv")) as f:
        rows = list(csv.reader(f))
    # The contract fixes the header's start; who the student is follows the status.
    assert rows[0] == ["submission"] + stages + ["total", "status", "student_id", "student_name"], (part, rows[0])
    for row in rows[1:]:
        row = row[:-2]
        name, status = row[0], row[-1]
        wanted = [l.split()[1] for l in open(os.path.join(samples, name, "EXPECT")) if l.startswith("status ")]
        assert wanted and status == wanted[0], (part, name, status, wanted)
        total = float(row[-2])
        assert abs(sum(float(v) for v in row[1:-2]) - total) < 0.02, (part, row)
    folders = [f for f in os.listdir(samples) if os.path.isdir(os.path.join(samples, f))]
    assert len(rows) - 1 == len(folders), (part, len(rows), len(folders))
PY
ok "--batch --part 2 and --part all: marks.csv's header is the contract's, each sample has the status its EXPECT names"
mkdir -p "$work/pair"
cp -R "$work/class/correct-integer-modulo" "$work/class/buggy-texcol-no-flip" "$work/pair/"
expect_status 0 $grade --batch "$work/pair" --out "$work/batch-pair" --part 2
expect_status 0 $grade --batch "$work/pair" --out "$work/batch-pair" --part 2
expect_output "2 of them unchanged since the last run"
expect_status 0 $grade --batch "$work/pair" --out "$work/batch-pair" --part all
printf '%s' "$OUT" | grep -q "unchanged since the last run" && fail "a batch rerun with another --part was not regraded"
head -1 "$work/batch-pair/marks.csv" | grep -qx "submission,linalg,setup,rotation,rayinit,steps,raycast,height,untextured,textured,texcol,total,status,student_id,student_name" ||
    fail "the regraded batch's marks.csv is not --part all's"
ok "a batch rerun skips what it graded, but not when --part changes"

# --- The options that follow --part ------------------------------------------------------------------
reference_dir="$work/class/correct-projection-length"
expect_status 2 $grade --part 3 "$reference_dir"
expect_output "--part takes 1, 2 or all"
expect_status 2 $grade --part 1 --stage height "$reference_dir"
expect_output "other part"
expect_status 2 $grade --stage nosuch "$reference_dir"
expect_output "texcol"
expect_status 0 $grade --stage texcol --format json "$reference_dir"
printf '%s' "$OUT" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert [s["id"] for s in d["stages"]] == ["height", "untextured", "textured", "texcol"], d["stages"]
for s in d["stages"]:
    ran = [c for c in s["checks"] if not c["message"].startswith("not run: only another stage")]
    assert (s["id"] == "texcol") == bool(ran), s["id"]
' || fail "--stage texcol did not grade Part 2's texcol alone"
expect_status 0 $grade --part 2 "$work/class/buggy-texcol-no-flip"
expect_output "Part 2, stage 4: texture columns"
printf '%s' "$OUT" | grep -q "^Stage 1" && fail "--part 2's text report shows Part 1's stages"
expect_output "--compare"
expect_output "--part 2"
ok "--part: a bad value and a stage of the other part exit 2; --stage texcol implies it; the text report follows it"

expect_status 0 $grade --list-checks --part 2
expect_output "height.wall.start-distance"
expect_output "texcol.corners"
printf '%s' "$OUT" | grep -q "linalg\." && fail "--list-checks --part 2 lists Part 1's checks"
expect_status 0 $grade --list-checks --part all
expect_output "linalg.dot.ignores-z"
expect_output "untextured.screen-edges"
expect_status 0 $grade --list-checks
printf '%s' "$OUT" | grep -q "height\." && fail "--list-checks lists Part 2's checks by default"
ok "--list-checks follows --part"

printf 'height = 5\ntexcol = 0\ncheck texcol.corners = 2\nlinalg = 4\n' >"$work/scheme.txt"
$grade --part 2 --format json --scheme "$work/scheme.txt" "$work/class/buggy-height-fisheye" >"$work/schemed.json" ||
    fail "--scheme with Part 2's stages failed"
python3 - "$work/schemed.json" <<'PY' || fail "the scheme was not applied to Part 2"
import json, sys
d = json.load(open(sys.argv[1]))
stages = {s["id"]: s for s in d["stages"]}
assert stages["height"]["max_score"] == 5 and stages["texcol"]["max_score"] == 0, stages
assert d["max_score"] == 10, d["max_score"]
assert stages["height"]["score"] < 5
PY
expect_status 0 $grade --scheme "$work/scheme.txt" --format json "$work/class/buggy-height-fisheye"
printf '%s' "$OUT" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["max_score"] == 12, d["max_score"]' ||
    fail "a scheme naming both parts' stages did not grade Part 1 with it"
ok "--scheme sets Part 2's stage marks and check weights; the same scheme grades Part 1 too"

for format in gradescope prairielearn; do
    $grade --part 2 --format $format "$work/class/buggy-untextured-no-shading" >"$work/$format.json" ||
        fail "--part 2 --format $format failed"
done
python3 - "$work/gradescope.json" "$work/prairielearn.json" "$work/batch-2/buggy-untextured-no-shading/result.json" <<'PY' ||
import json, sys
gs, pl, spec = (json.load(open(p)) for p in sys.argv[1:])
assert abs(gs["score"] - spec["score"]) < 1e-9 and abs(sum(t["score"] for t in gs["tests"]) - gs["score"]) < 1e-6
assert {t["tags"][0] for t in gs["tests"]} == {"height", "untextured", "textured", "texcol"}
assert abs(pl["score"] - spec["score"] / spec["max_score"]) < 1e-9
# Gradescope also gets a 0-mark test for instructors ("hidden") beside each failed hidden check.
students = [t for t in gs["tests"] if t.get("visibility") != "hidden"]
assert len(pl["tests"]) == len(students) == sum(len(s["checks"]) for s in spec["stages"])
PY
    fail "--part 2's Gradescope or PrairieLearn results are wrong"
ok "--format gradescope and prairielearn follow --part 2"

# --- --compare follows --part -----------------------------------------------------------------------
expect_status 0 $grade --compare "$work/class/buggy-height-fisheye" --part 2 --out "$work/compare-fisheye" --keys aaaaaaaaaa
expect_output "the reference's cast the rays"
expect_output "likely cause: the wall heights (Part 2, stage height)"
expect_status 0 $grade --compare "$work/class/buggy-texcol-no-flip" --part all --out "$work/compare-flip" --keys wwaaaa
expect_output "likely cause: the wall columns' pixels (Part 2)"
expect_status 0 $grade --compare "$work/class/buggy-texcol-no-flip" --out "$work/compare-flip-1" --keys wwaaaa
expect_output "the reference's draws your rays"
expect_output "agrees with the reference everywhere"
mkdir -p "$work/stub-renderer"
cp reference/linalg.c reference/player.c reference/raycaster.c skeleton/renderer.c "$work/stub-renderer/"
expect_status 0 $grade --compare "$work/stub-renderer" --part all --out "$work/compare-stub"
expect_output "still holds the skeleton's stubs"
expect_output "agrees with the reference everywhere"
ok "--compare: --part 2 blames the height functions, --part all the drawing, --part 1 and a stub renderer.c use the reference's"

# --- The student kit ---------------------------------------------------------------------------------
dist=$(student_kit part2) || fail "make dist failed"
kit="$work/kit"
rm -rf "$kit" && cp -R "$dist" "$kit"
[ -f "$kit/selfcheck/skeleton/renderer.c" ] || fail "the kit lacks the skeleton's renderer.c it compares with"
grep -q "height.wall.start-distance" "$kit/selfcheck/public-vectors.txt" || fail "the public vectors hold no Part 2 check"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make -s check >"$work/kit-check.txt" 2>&1) ||
    fail "make check failed: $(tail -5 "$work/kit-check.txt")"
grep -q "Total .* 0.00 / 10.00" "$work/kit-check.txt" || fail "the skeleton's make check is not Part 1's 0 / 10"
grep -q "Part 2 (renderer.c) is not checked yet" "$work/kit-check.txt" || fail "make check does not say Part 2 waits"
(cd "$kit" && ./check --part 2 --format json >"$work/kit-2-skeleton.json") || fail "./check --part 2 failed"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["score"] == 0 and d["max_score"] == 10 and [s["id"] for s in d["stages"]] == ["height","untextured","textured","texcol"], d' \
    "$work/kit-2-skeleton.json" || fail "./check --part 2 of the skeleton is not 0 of Part 2's 10"
ok "the kit: make check is Part 1 alone while renderer.c is the skeleton's; ./check --part 2 checks Part 2 anyway"

cp reference/linalg.c reference/player.c reference/raycaster.c reference/renderer.c "$kit/"
(cd "$kit" && ./check --format json >"$work/kit-all.json") || fail "./check failed on the reference's files"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["score"] == d["max_score"] == 20 and len(d["stages"]) == 10, (d["score"], d["max_score"])' \
    "$work/kit-all.json" || fail "the reference's four files do not get 20 / 20 in the kit's ./check"
cp "$samples/buggy-textured-transposed/renderer.c" "$kit/renderer.c"
(cd "$kit" && ./check --part 2 >"$work/kit-transposed.txt") || fail "./check --part 2 failed"
grep -q "the texture index is transposed" "$work/kit-transposed.txt" || fail "the kit's public checks missed the transposed texture"
grep -q "Part 2, stage 3: textured wall columns *0.00 / 3.00" "$work/kit-transposed.txt" ||
    fail "the kit's textured stage did not lose its marks"
ok "the kit: ./check grades Part 2 by itself once renderer.c is started; a transposed texture is named"

cp skeleton/renderer.c "$kit/renderer.c"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make -s compare >"$work/kit-compare-stub.txt" 2>&1) ||
    fail "make compare failed: $(tail -5 "$work/kit-compare-stub.txt")"
[ "$(grep -c "agrees with the reference everywhere it was compared" "$work/kit-compare-stub.txt")" -eq 3 ] ||
    fail "make compare with the stub renderer does not agree where it compared: $(head -12 "$work/kit-compare-stub.txt")"
grep -q "the scene was not compared" "$work/kit-compare-stub.txt" || fail "make compare does not say it skipped the scene"
cp "$samples/buggy-height-fisheye/renderer.c" "$kit/renderer.c"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS make -s compare >"$work/kit-compare-fisheye.txt" 2>&1) ||
    fail "make compare on the fisheye renderer failed"
grep -q "likely cause: the wall heights" "$work/kit-compare-fisheye.txt" ||
    fail "the kit's comparison did not trace the fisheye renderer to the heights: $(head -12 "$work/kit-compare-fisheye.txt")"
ok "make compare leaves the scene out while renderer.c is the skeleton's, and compares it once started"

#!/bin/sh
# platforms: the Gradescope and PrairieLearn packages, installed and run the
# way their platforms do, with every path under a scratch folder
# (AUTOGRADER_ROOT and GRADE_ROOT stand for /autograder and /grade):
# - make gradescope refuses to pack without a seed, and packs one that the
#   grader accepts; the zip has setup.sh and an executable run_autograder at
#   its root, SEED, PART (1 unless given) and SCHEME beside them, the sources under raycaster/;
# - Gradescope: setup.sh builds the grader from the zip's sources;
#   run_autograder, copied up to the root as Gradescope does, grades sample
#   submissions (plain files, a zip, a folder one down, a hostile one) with a
#   SEED saved on Windows (a byte-order mark, CRLF, spaces) and the packed
#   scheme, and writes a results.json valid under Gradescope's specification,
#   with the same marks as build/grade, hidden cases' inputs only in tests
#   hidden from students; a bad or missing SEED writes no results.json;
# - PART=2 and PART=all pack that part: the results carry its stages (the
#   reference's renderer.c alone gets full marks under PART=2), and a bad
#   PART packs nothing;
# - PrairieLearn: run.sh builds the grader on first use and writes a valid
#   results.json for /grade/student (Part 2's stages with PART=2); a grader
#   that cannot be built gives "gradable": false, never a mark.
. tests/suites/lib.sh
# The samples, assembled from tests/submissions (what each changes in the reference) into build/samples.
assembled_samples >/dev/null

work=$(scratch platforms)
validator=tests/platform_results.py
[ -x build/grade ] || fail "no build/grade; run make first"
expect_status 0 python3 "$validator" --self-test
ok "$validator --self-test: $(printf '%s\n' "$OUT" | tail -n 1)"

# A scheme saved on Windows: a byte-order mark and CRLF line ends.
printf '\357\273\277# this year\r\nraycast = 3\r\ncheck raycast.type = 2\r\n' >"$work/scheme.txt"

expect_status 2 make -s gradescope PACKAGE_DIR="$work/dist"
expect_output "give your secret seed"
expect_status 2 make -s gradescope PACKAGE_DIR="$work/dist" SEED=12x
expect_output "the seed or the scheme is refused"
[ -e "$work/dist/gradescope-autograder.zip" ] && fail "a refused seed still wrote a package"
ok "make gradescope without a seed, or with a bad one, packs nothing and says why"

expect_status 0 make -s gradescope PACKAGE_DIR="$work/dist" SEED=48213 SCHEME="$work/scheme.txt"
zip="$work/dist/gradescope-autograder.zip"
gs="$work/gradescope"
mkdir -p "$gs/source" "$gs/results"
# Unpacks as unzip does, with each file's Unix permissions, and checks the layout on the way.
python3 - "$zip" "$gs/source" <<'PY' || fail "the zip's layout is wrong"
import os, stat, sys, zipfile
archive, into = sys.argv[1:]
z = zipfile.ZipFile(archive)
assert z.testzip() is None
names = z.namelist()
for required in ["setup.sh", "run_autograder", "SEED", "PART", "SCHEME", "raycaster/Makefile", "raycaster/grader/grade.c",
                 "raycaster/skeleton/linalg.h", "raycaster/reference/raycaster.c"]:
    assert required in names, (required, names[:10])
assert all(n in ("setup.sh", "run_autograder", "SEED", "PART", "SCHEME") or n.startswith("raycaster/") for n in names), names
assert not any(n.startswith(("/", "raycaster/build/")) or ".." in n.split("/") for n in names)
for info in z.infolist():
    mode = info.external_attr >> 16
    if info.filename in ("setup.sh", "run_autograder"):
        assert info.create_system == 3 and stat.S_ISREG(mode) and mode & 0o111 == 0o111, (info.filename, oct(mode))
    z.extract(info, into)
    if mode:
        os.chmod(os.path.join(into, info.filename), mode & 0o777)
assert open(os.path.join(into, "SEED")).read() == "48213\n"
assert open(os.path.join(into, "PART")).read() == "1\n"
PY
ok "the zip: setup.sh and an executable run_autograder at its root, SEED and SCHEME beside them, the sources in raycaster/"

printf '\357\273\277 48213 \r\n' >"$gs/source/SEED"
expect_status 0 sh "$gs/source/setup.sh"
[ -x "$gs/source/raycaster/build/grade" ] || fail "setup.sh did not build the grader"
ok "setup.sh builds the grader from the zip's sources"
cp "$gs/source/run_autograder" "$gs/run_autograder"

# The marks the repository's grader gives, to compare with.
expected() {
    build/grade --format json --seed 48213 --scheme "$work/scheme.txt" "$1" | python3 -c 'import json, sys; print(json.load(sys.stdin)["score"])'
}

# run_one NAME: grades $gs/submission as Gradescope would, and checks results.json.
run_one() {
    rm -f "$gs/results/results.json"
    expect_status 0 env AUTOGRADER_ROOT="$gs" "$gs/run_autograder"
    expect_status 0 python3 "$validator" gradescope "$gs/results/results.json" --max-score 11
    cp "$gs/results/results.json" "$work/$1.results.json"
}

for sample in correct-reference-copy buggy-raycast-longer buggy-dot-includes-z hostile-setup-loops; do
    rm -rf "$gs/submission" && mkdir -p "$gs/submission" && cp build/samples/$sample/*.c "$gs/submission/"
    run_one "$sample"
    python3 - "$work/$sample.results.json" "$(expected build/samples/$sample)" <<'PY' || fail "$sample's results.json is wrong"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["score"] - float(sys.argv[2])) < 1e-9, (d["score"], sys.argv[2])
assert abs(sum(t["score"] for t in d["tests"]) - d["score"]) < 1e-6
seen = [t for t in d["tests"] if t["visibility"] != "hidden"]
hidden = [t for t in d["tests"] if t["visibility"] == "hidden"]
for t in seen:
    for word in ("input:", "expected", ", got"):
        assert word not in t["output"], (t["name"], t["output"])
failed = [t for t in seen if t["status"] == "failed" and not t["output"].startswith("not checked")]
assert all("hidden case" in t["output"] for t in failed), [t["output"] for t in failed]
assert len(hidden) == len(failed), (len(hidden), len(failed))
assert all(t["max_score"] == 0 and "input:" in t["output"] for t in hidden), hidden[:1]
# renderer.c came too, and a Part 1 assignment does not grade it: said in words, not as grader flags.
assert "renderer.c   not graded in this assignment" in d["output"] and "--part" not in d["output"], d["output"]
PY
done
ok "run_autograder, copied to the root, grades plain files with a Windows-saved SEED and the scheme: valid results.json, the grader's marks, hidden inputs only in hidden tests"

# What Gradescope makes of a zipped folder, and of a zip it did not unpack.
rm -rf "$gs/submission" && mkdir -p "$gs/submission/raycaster"
cp build/samples/buggy-dot-includes-z/*.c "$gs/submission/raycaster/"
run_one folder-down
python3 - "$work/folder-down.results.json" "$(expected build/samples/buggy-dot-includes-z)" <<'PY' || fail "a folder one down was not graded"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["score"] - float(sys.argv[2])) < 1e-9, d["score"]
assert "graded the files in raycaster/" in d["output"], d["output"]
PY
rm -rf "$gs/submission" && mkdir -p "$gs/submission"
python3 - "$gs/submission/submission.zip" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w", zipfile.ZIP_DEFLATED) as z:
    for name in ("linalg.c", "player.c", "raycaster.c"):
        z.write("build/samples/correct-reference-copy/" + name, "my project/" + name)
PY
run_one zipped
python3 - "$work/zipped.results.json" "$(expected build/samples/correct-reference-copy)" <<'PY' || fail "a zip was not graded"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["score"] - float(sys.argv[2])) < 1e-9, d["score"]
assert "inside submission.zip" in d["output"], d["output"]
PY
ok "a submission one folder down, or only a submission.zip, is graded from there, and the report says so"

# Part 2 and both parts: the package carries PART, and run_autograder grades that part's stages.
expect_status 2 make -s gradescope PACKAGE_DIR="$work/dist-part" SEED=48213 PART=3
expect_output "PART=3: the part is 1"
[ -e "$work/dist-part/gradescope-autograder.zip" ] && fail "a bad PART still wrote a package"
for part in 2 all; do
    expect_status 0 make -s gradescope PACKAGE_DIR="$work/dist-part" SEED=48213 PART=$part SCHEME="$work/scheme.txt"
    # The rest of the zip is as above (checked there): its PART goes into the unpacked package, already built.
    python3 - "$work/dist-part/gradescope-autograder.zip" "$gs/source/PART" "$part" <<'PY' || fail "the PART=$part zip's PART is wrong"
import sys, zipfile
archive, into, part = sys.argv[1:]
packed = zipfile.ZipFile(archive).read("PART")
assert packed == (part + "\n").encode(), packed
open(into, "wb").write(packed)
PY
    rm -rf "$gs/submission" && mkdir -p "$gs/submission"
    if [ "$part" = 2 ]; then
        cp reference/renderer.c "$gs/submission/"
        max=10 stages="height untextured textured texcol" sample=reference-renderer
    else
        cp build/samples/buggy-textured-upside-down/*.c "$gs/submission/"
        max=21 stages="linalg setup rotation rayinit steps raycast height untextured textured texcol"
        sample=buggy-textured-upside-down
    fi
    rm -f "$gs/results/results.json"
    expect_status 0 env AUTOGRADER_ROOT="$gs" "$gs/run_autograder"
    expect_status 0 python3 "$validator" gradescope "$gs/results/results.json" --max-score $max
    wanted=$(build/grade --format json --seed 48213 --scheme "$work/scheme.txt" --part $part "$gs/submission" |
        python3 -c 'import json, sys; print(json.load(sys.stdin)["score"])')
    python3 - "$gs/results/results.json" "$wanted" "$stages" <<'PY' || fail "PART=$part: $sample's results.json is wrong"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["score"] - float(sys.argv[2])) < 1e-9, (d["score"], sys.argv[2])
tags = []
for t in d["tests"]:
    if t["tags"][0] not in tags:
        tags.append(t["tags"][0])
assert tags == sys.argv[3].split(), tags
PY
done
rm -f "$gs/source/PART"
ok "make gradescope PART=2 and PART=all: the zip carries PART, run_autograder grades that part's stages with the grader's marks (the reference's renderer.c alone: full marks); PART=3 packs nothing"

printf 'forty-two\r\n' >"$gs/source/SEED"
rm -f "$gs/results/results.json"
expect_status 1 env AUTOGRADER_ROOT="$gs" "$gs/run_autograder"
expect_output "the seed must be a whole number"
[ -e "$gs/results/results.json" ] && fail "a bad SEED left a results.json"
rm "$gs/source/SEED"
expect_status 1 env AUTOGRADER_ROOT="$gs" "$gs/run_autograder"
expect_output "no SEED file"
[ -e "$gs/results/results.json" ] && fail "a missing SEED left a results.json"
ok "a bad or missing SEED: run_autograder fails, saying why, and writes no results.json"

# PrairieLearn: the folder goes into serverFilesCourse; the job's files are under /grade.
expect_status 0 make -s prairielearn PACKAGE_DIR="$work/dist" SEED=48213 SCHEME="$work/scheme.txt"
pl="$work/prairielearn"
mkdir -p "$pl/serverFilesCourse" "$pl/student" "$pl/data" "$pl/results" "$pl/tests"
cp -Rp "$work/dist/prairielearn/raycaster-grader" "$pl/serverFilesCourse/"
[ -x "$pl/serverFilesCourse/raycaster-grader/run.sh" ] || fail "run.sh is not executable"
python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$pl/serverFilesCourse/raycaster-grader/externalGradingOptions.json" ||
    fail "externalGradingOptions.json is not JSON"
printf '{"params": {}, "correct_answers": {}, "submitted_answers": {}, "format_errors": {}}\n' >"$pl/data/data.json"
cp build/samples/buggy-raycast-longer/*.c "$pl/student/"
expect_status 0 env GRADE_ROOT="$pl" "$pl/serverFilesCourse/raycaster-grader/run.sh"
expect_status 0 python3 "$validator" prairielearn "$pl/results/results.json" --max-score 11
python3 - "$pl/results/results.json" "$(expected build/samples/buggy-raycast-longer)" <<'PY' || fail "PrairieLearn's results.json is wrong"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["gradable"] is True and abs(d["score"] - float(sys.argv[2]) / 11) < 1e-9, (d["score"], sys.argv[2])
for t in d["tests"]:
    assert "input:" not in t["message"] and "expected" not in t["message"], t["message"]
assert any(t["points"] < t["max_points"] and "hidden case" in t["message"] for t in d["tests"])
PY
ok "PrairieLearn: run.sh builds the grader on first use, grades /grade/student: a valid results.json, hidden inputs kept back"

expect_status 0 make -s prairielearn PACKAGE_DIR="$work/dist-part" SEED=48213 PART=2
[ "$(cat "$work/dist-part/prairielearn/raycaster-grader/PART")" = 2 ] || fail "make prairielearn PART=2 packed no PART"
cp "$work/dist-part/prairielearn/raycaster-grader/PART" "$pl/serverFilesCourse/raycaster-grader/PART"
rm -f "$pl/student/"*.c && cp reference/renderer.c "$pl/student/"
expect_status 0 env GRADE_ROOT="$pl" "$pl/serverFilesCourse/raycaster-grader/run.sh"
expect_status 0 python3 "$validator" prairielearn "$pl/results/results.json" --max-score 10
python3 - "$pl/results/results.json" <<'PY' || fail "PrairieLearn PART=2: the reference's renderer.c is not graded in full"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["gradable"] is True and abs(d["score"] - 1) < 1e-9, d["score"]
part2 = ("calculateWallColumnHeight", "getUndistortedRayLength", "drawUntexturedWallColumn", "drawTexturedWallColumn",
         "getTextureColumnNumberForRay")
assert all(t["name"].startswith(part2) for t in d["tests"]), [t["name"] for t in d["tests"]]
PY
ok "make prairielearn PART=2: run.sh grades Part 2's stages, and the reference's renderer.c alone gets 1.0"

# A grading image where the grader cannot be built: not gradable, and no mark.
rm -rf "$pl/serverFilesCourse/raycaster-grader"
cp -Rp "$work/dist/prairielearn/raycaster-grader" "$pl/serverFilesCourse/"
mkdir -p "$work/no-make"
printf '#!/bin/sh\nexit 1\n' >"$work/no-make/make"
chmod +x "$work/no-make/make"
expect_status 0 env PATH="$PWD/$work/no-make:$PATH" GRADE_ROOT="$pl" "$pl/serverFilesCourse/raycaster-grader/run.sh"
expect_status 0 python3 "$validator" prairielearn "$pl/results/results.json"
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["gradable"] is False and "score" not in d, d' \
    "$pl/results/results.json" || fail "an unbuildable grader did not give gradable: false"
ok "PrairieLearn: a grader that cannot be built gives gradable: false, never a mark"

#!/bin/sh
# grader-cli: build/grade's arguments, exit codes, output formats, seeds and
# mark schemes, on the sample submissions.
. tests/suites/lib.sh
grade=build/grade
samples=$(assembled_samples)
correct=$samples/correct-reference-copy
buggy=$samples/buggy-dot-includes-z
work=$(scratch grader-cli)

# make keeps the objects it makes on the way (a viewer's student files): no rm line after a build, no rebuild after.
# Without its .d file (as in a fresh clone) an object is an intermediate file to make, which it would delete.
rm -f build/reference/linalg.o build/reference/linalg.d build/reference/raycaster
expect_status 0 make build/reference/raycaster
printf '%s\n' "$OUT" | grep -q "^rm " && fail "make deleted the objects it made: $(printf '%s\n' "$OUT" | grep "^rm " | cut -c1-200)"
[ -f build/reference/linalg.o ] || fail "make deleted build/reference/linalg.o after linking"
ok "make keeps the object files it builds on the way: no rm line"

expect_status 0 $grade --help
for option in --format --stage --seed --seed-file --scheme --show-output --batch --shard --merge --compare \
              --list-checks --report-dir --reveal-hidden --public-cases; do
    expect_output "$option"
done
ok "--help documents every option"

expect_status 2 $grade
expect_output "usage:"
expect_status 2 $grade --format yaml $correct
expect_output "usage:"
expect_status 2 $grade --stage nosuch $correct
expect_status 2 $grade --seed -4 $correct
expect_status 2 $grade --nonsense $correct
expect_status 2 $grade $correct $buggy
expect_status 2 $grade --batch "$samples"
expect_output "needs --out"
expect_status 2 $grade "$samples/no-such-folder"
expect_output "no such folder"
expect_status 2 $grade README.md
expect_output "not a folder"
ok "bad arguments: a usage line (or a one-line reason) and exit 2"

# --- The options table (grader/grade.c's parseOptions) is the one list of grade's options ----------------
# The table's entries, read from the source: every one must be in --help, and --help must list no other.
table_names=$(option_names grader/grade.c)
table_options=$( (printf '%s\n' "$table_names"; option_aliases grader/grade.c) | sort)
[ "$(printf '%s\n' "$table_options" | wc -l)" -ge 25 ] || fail "found only $(echo $table_options) in grade.c's options table"
$grade --help >"$work/help.txt" 2>"$work/help.err" || fail "--help failed"
[ -s "$work/help.err" ] && fail "--help wrote to stderr: $(cat "$work/help.err")"
# Each option line of --help, as "OPTION VALUE" (VALUE "-" for a flag); "-h, --help" gives both.
python3 - "$work/help.txt" >"$work/help-options.txt" <<'PY' || fail "cannot read --help's options"
import re, sys
for line in open(sys.argv[1]):
    found = re.match(r"  (?:(-\w), )?(--?[a-z][a-z-]*)(?: ([A-Z][A-Z/.]*))?(?: |$)", line.rstrip("\n"))
    if found:
        alias, name, value = found.groups()
        for option in filter(None, (alias, name)):
            print(option, value or "-")
PY
help_options=$(cut -d' ' -f1 "$work/help-options.txt" | sort)
[ "$help_options" = "$table_options" ] ||
    fail "--help lists $(echo $help_options) but the table holds $(echo $table_options)"
usage_options=$(sed -n '/^usage:/,/^$/p' "$work/help.txt" | grep -o -- '-\{1,2\}[a-z][a-z-]*' | sort -u)
for option in $usage_options; do
    printf '%s\n' "$table_options" | grep -qx -- "$option" || fail "the usage lines show $option, which is no option"
done
# The instructors' guide documents each (the README shows the commonest, and points to it): -h is --help.
for option in $table_names; do
    grep -qE -- "(^|[^a-z-])$option([^a-z-]|$)" handout/instructors.md ||
        fail "handout/instructors.md does not document $option (grade --help lists it)"
done
ok "--help lists each of the $(printf '%s\n' "$table_options" | wc -l) entries of the options table, no other; the usage lines name only them; handout/instructors.md documents each"

# A usage error: exit 2, nothing on stdout, one line saying what is wrong, then the usage and where to look.
$grade >/dev/null 2>"$work/no-arguments.err"
tail -n +2 "$work/no-arguments.err" >"$work/usage-tail.txt"
grep -q "^usage: grade " "$work/usage-tail.txt" || fail "a usage error does not show the usage: $(cat "$work/no-arguments.err")"
# usage_error LINE ARGS...: grade ARGS is a usage error whose line is LINE (a glob pattern).
usage_error() {
    line=$1
    shift
    $grade "$@" >"$work/usage.out" 2>"$work/usage.err"
    status=$?
    [ "$status" -eq 2 ] || fail "grade $* exited $status, wanted 2"
    [ -s "$work/usage.out" ] && fail "grade $* wrote to stdout: $(head -n 3 "$work/usage.out")"
    # shellcheck disable=SC2254
    case $(head -n 1 "$work/usage.err") in
    $line) ;;
    *) fail "grade $*: wanted the line '$line', got: $(head -n 1 "$work/usage.err")" ;;
    esac
    tail -n +2 "$work/usage.err" | cmp -s - "$work/usage-tail.txt" ||
        fail "grade $*: more than one line before the usage: $(cat "$work/usage.err")"
}
usage_error "grade: unknown option --frobnicate" --frobnicate "$correct"
usage_error "grade: unknown option -x" -x "$correct"
usage_error "grade: unknown option --PART" --PART 1 "$correct"
# Every option that takes a value, given without one (last).
grep -v ' -$' "$work/help-options.txt" | while read -r option value; do
    usage_error "grade: $option needs a value" "$correct" "$option"
done || exit 1
# A flag alone is an option grade knows: whatever it says, it is not "unknown".
grep ' -$' "$work/help-options.txt" | while read -r option value; do
    $grade "$option" >/dev/null 2>"$work/flag.err"
    if grep -q "unknown option" "$work/flag.err"; then fail "grade $option: $(head -n 1 "$work/flag.err")"; fi
done || exit 1
# A bad value for each option whose value is checked: every OPTION_PARSED entry must have one here.
bad_values="--format yaml|--stage nosuch|--part 3|--seed -4|--seed 12x|--shard 0/4|--shard 5/4|-j 0|-j 65|-j two|--similarity-threshold 1.5"
for option in $(checked_options grader/grade.c); do
    printf '%s\n' "$bad_values" | tr '|' '\n' | grep -q -- "^$option " ||
        fail "the checked option $option has no bad value in this test"
done
printf '%s\n' "$bad_values" | tr '|' '\n' | while read -r option value; do
    usage_error "grade: $option takes *, not $value" "$option" "$value" "$correct"
done || exit 1
usage_error "grade: --format takes text, json, gradescope or prairielearn, not yaml" --format yaml "$correct"
usage_error "grade: --stage takes one of linalg * texcol, not nosuch" --stage nosuch "$correct"
usage_error "grade: -j takes a number of jobs from 1 to 64, not 65" -j 65 "$correct"
ok "unknown options, each valued option without its value, a bad value for each checked option: exit 2, one line, the usage"

# The rules between options: each broken once, with its own line (grade.c's checkCombination).
mkdir -p "$work/out-folder"
usage_error "grade: which submission? give a folder (DIR), --batch DIR or --compare DIR" --part 2
usage_error "grade: one submission folder at a time; extra argument $buggy" "$correct" "$buggy"
usage_error "grade: --similarity needs the folders to compare (DIR...) or --batch DIR" --similarity --out "$work/x"
usage_error "grade: give one of DIR, --batch, --merge, --compare, --similarity, --list-checks" --list-checks "$correct"
usage_error "grade: --compare needs --out OUT" --compare "$correct"
usage_error "grade: --merge needs --out OUT" --merge "$work/out-folder"
usage_error "grade: --merge needs the shards' output folders: *" --merge --out "$work/x"
usage_error "grade: --shard goes with --batch" --shard 1/2 "$correct"
usage_error "grade: --report-dir goes with a single submission DIR" --report-dir "$work/x" --batch "$samples" --out "$work/x"
usage_error "grade: --out goes with --batch, --merge, --compare or --similarity" --out "$work/x" "$correct"
usage_error "grade: --frames goes with --batch" --frames "$correct"
usage_error "grade: --similarity-threshold goes with --similarity" --similarity-threshold 0.5 "$correct"
usage_error "grade: --keys and --map go with --compare" --map tests/maps/good-custom.txt "$correct"
usage_error "grade: give the seed once: --seed N or --seed-file FILE" --seed 5 --seed 6 "$correct"
usage_error "grade: --public-cases grades on the kit's public cases, *: drop --seed" --public-cases --seed 5 "$correct"
usage_error "grade: --reveal-hidden changes what students see: *" --reveal-hidden --format json "$correct"
usage_error "grade: --stage names a stage of the other part: height" --stage height --part 1 "$correct"
ok "each rule between options, broken: exit 2 and its own line"

# A seed file is the instructor's own: a pipe (the shell's <(...), which keeps the seed out of history) is read,
# and gives the same marks as --seed.
mkfifo "$work/seed-pipe"
(echo 8814 >"$work/seed-pipe") &
$grade --seed-file "$work/seed-pipe" --format json "$correct" >"$work/seed-pipe.json" ||
    fail "--seed-file on a pipe did not grade"
wait
$grade --seed 8814 --format json "$correct" >"$work/seed-number.json"
cmp -s "$work/seed-pipe.json" "$work/seed-number.json" || fail "--seed-file on a pipe gave other marks than --seed"
ok "--seed-file reads a pipe, with the same marks as --seed"

# JSON: the contract's shape exactly (handout/contracts.md, section 4), and the marks the sample deserves.
$grade --format json $correct >"$work/correct.json" || fail "grading the correct sample failed"
$grade --format json $buggy >"$work/buggy.json" || fail "grading a buggy sample failed"
python3 - "$work/correct.json" "$work/buggy.json" <<'PY' || fail "the JSON is not the contract's shape"
import json, sys
def shape(path):
    d = json.load(open(path))
    assert set(d) == {"submission", "score", "max_score", "stages"}, sorted(d)
    assert [s["id"] for s in d["stages"]] == ["linalg", "setup", "rotation", "rayinit", "steps", "raycast"]
    for s in d["stages"]:
        assert set(s) == {"id", "title", "score", "max_score", "checks"}, sorted(s)
        assert abs(sum(c["score"] for c in s["checks"]) - s["score"]) < 1e-9, s["id"]
        assert abs(sum(c["max_score"] for c in s["checks"]) - s["max_score"]) < 1e-9, s["id"]
        for c in s["checks"]:
            assert set(c) == {"name", "passed", "score", "max_score", "message"}, sorted(c)
            assert isinstance(c["passed"], bool) and isinstance(c["message"], str)
            assert c["passed"] == (c["score"] == c["max_score"]) or c["max_score"] == 0
    assert abs(sum(s["score"] for s in d["stages"]) - d["score"]) < 1e-9
    return d
c, b = shape(sys.argv[1]), shape(sys.argv[2])
assert c["score"] == 10 and c["max_score"] == 10, c["score"]
assert b["score"] < 10 and [s["score"] for s in b["stages"]][1:] == [1, 1, 2, 2, 2]
msgs = [k["message"] for s in b["stages"] for k in s["checks"] if not k["passed"]]
assert any("input:" in m and "expected" in m and "got" in m and "the dot product must ignore z" in m for m in msgs), msgs
PY
ok "--format json: the contract's keys exactly, parts add up, a failure names input, expected, got and hint"

# The same submission and seed give the same marks and messages; another seed other cases.
$grade --format json --seed 99 $buggy >"$work/seed99a.json"
$grade --format json --seed 99 $buggy >"$work/seed99b.json"
cmp -s "$work/seed99a.json" "$work/seed99b.json" || fail "two runs with --seed 99 differ"
$grade --format json --seed 100 $buggy >"$work/seed100.json"
cmp -s "$work/seed99a.json" "$work/seed100.json" && fail "--seed 99 and --seed 100 gave the same cases"
ok "the same seed gives the same result byte for byte; another seed, other cases"

# Gradescope and PrairieLearn.
$grade --format gradescope $buggy >"$work/gs.json" || fail "gradescope format failed"
$grade --format prairielearn $buggy >"$work/pl.json" || fail "prairielearn format failed"
python3 - "$work/gs.json" "$work/pl.json" "$work/buggy.json" <<'PY' || fail "the platform formats are wrong"
import json, sys
gs, pl, spec = (json.load(open(p)) for p in sys.argv[1:])
assert abs(gs["score"] - spec["score"]) < 1e-9
assert all({"name", "score", "max_score", "output", "visibility"} <= set(t) for t in gs["tests"])
assert abs(sum(t["score"] for t in gs["tests"]) - gs["score"]) < 1e-6
assert pl["gradable"] is True and 0 <= pl["score"] <= 1
assert abs(pl["score"] - spec["score"] / spec["max_score"]) < 1e-9
assert all({"name", "points", "max_points", "message"} <= set(t) for t in pl["tests"])
PY
ok "--format gradescope and prairielearn: their results.json fields, the same marks"

# --stage: only that stage is run.
expect_status 0 $grade --stage setup --format json $buggy
printf '%s' "$OUT" | python3 -c '
import json, sys
d = json.load(sys.stdin)
for s in d["stages"]:
    ran = [c for c in s["checks"] if not c["message"].startswith("not run: only another stage")]
    assert (s["id"] == "setup") == bool(ran), s["id"]
' || fail "--stage setup ran other stages"
expect_status 0 $grade --stage setup $buggy
printf '%s' "$OUT" | grep -q "Stage 1" && fail "--stage setup's text report shows stage 1"
ok "--stage runs and reports one stage"

# --stage: the stages not run count for nothing, neither as failed nor in the maximum.
mkdir -p "$work/stage-only"
expect_status 0 $grade --stage linalg --format json $correct
printf '%s' "$OUT" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["score"] == d["max_score"] == 2, (d["score"], d["max_score"])
assert all(s["max_score"] == 0 for s in d["stages"] if s["id"] != "linalg"), d["stages"]
' || fail "--stage linalg: the stages not run count in the marks"
expect_status 0 $grade --stage linalg --format gradescope $correct
printf '%s' "$OUT" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["tests"] and all(t["tags"] == ["linalg"] and t["status"] == "passed" for t in d["tests"]), d["tests"][:3]
' || fail "--stage linalg: Gradescope gets failed tests for the stages not run"
expect_status 0 $grade --stage linalg --report-dir "$work/stage-only" $correct
grep -q "^failed" "$work/stage-only/marks.txt" && fail "--stage linalg: marks.txt lists checks not run as failed"
grep -q "^total 2.00 2.00$" "$work/stage-only/marks.txt" || fail "--stage linalg: marks.txt's total is not out of 2"
ok "--stage: the stages not run are neither failed nor part of the maximum"

# The unedited skeleton (its files handed in as they are): an unset global says so, and each answer shown is
# shown once.
mkdir -p "$work/nothing"
cp skeleton/linalg.c skeleton/player.c skeleton/raycaster.c skeleton/renderer.c "$work/nothing/"
expect_status 0 $grade "$work/nothing"
expect_output "this ray was not set: rays[] holds NaN before the call"
expect_output "distFromViewplane was not set"
printf '%s\n' "$OUT" | python3 -c '
import re, sys
for line in sys.stdin:
    found = re.search(r"expected (.*?) \(or (.*): [^:]*\), got", line)
    if found:
        shown = [found.group(1)] + found.group(2).split(", or ")
        assert len(set(shown)) == len(shown), line
' || fail "an expected answer is shown twice among the alternatives"
expect_status 0 $grade --stage raycast "$work/nothing"
expect_output "expected (-32, 32), got"
ok "a stub that sets no rays gets the hint that they were not set; alternatives shown once each"

# A folder with no student file is refused in one line (exit 2), never graded to a report of zeros; one
# that holds submissions instead (a Canvas or Moodle download, a folder of folders, a class zip) points at
# --batch. One student file is enough to grade (the others count as the unedited skeleton's).
mkdir -p "$work/refused/empty" "$work/refused/canvas" "$work/refused/moodle/Ana Pérez_12_assignsubmission_file_" \
         "$work/refused/moodle/Bo Li_13_assignsubmission_file_" \
         "$work/refused/folders/alice" "$work/refused/folders/bob" "$work/refused/notes"
echo "my notes" >"$work/refused/notes/README.txt"
for f in linalg.c player.c raycaster.c; do
    cp "$correct/$f" "$work/refused/canvas/doejane_101_9001_$f"
    cp "$correct/$f" "$work/refused/moodle/Ana Pérez_12_assignsubmission_file_/$f"
    cp "$buggy/$f" "$work/refused/moodle/Bo Li_13_assignsubmission_file_/$f"
    cp "$correct/$f" "$work/refused/folders/alice/$f"
done
cp "$buggy/linalg.c" "$work/refused/folders/bob/linalg.c"
(cd "$work/refused/folders" && python3 -m zipfile -c ../class.zip alice bob) || fail "could not zip the class"
refused() { # refused DIR PHRASE: exit 2, nothing on stdout, one line on stderr holding PHRASE
    $grade "$1" >"$work/refused.out" 2>"$work/refused.err"
    status=$?
    [ "$status" -eq 2 ] || fail "$grade $1 exited $status, wanted 2: $(head -c 300 "$work/refused.out")"
    [ -s "$work/refused.out" ] && fail "$grade $1 printed a report: $(head -c 300 "$work/refused.out")"
    [ "$(wc -l <"$work/refused.err")" -eq 1 ] || fail "$grade $1 said more than one line: $(cat "$work/refused.err")"
    grep -qF -- "$2" "$work/refused.err" || fail "$grade $1 did not say '$2': $(cat "$work/refused.err")"
}
refused "$work/refused/empty" "holds none of linalg.c, player.c, raycaster.c and renderer.c"
refused "$work/refused/notes" "holds none of linalg.c"
refused "$work/refused/canvas" "1 submission with some (Canvas's flat files: 1 student): grade it with --batch $work/refused/canvas --out OUT"
refused "$work/refused/moodle" "2 submissions with some (Moodle's folders: 2): grade them with --batch $work/refused/moodle --out OUT"
refused "$work/refused/folders" "2 submissions with some (a folder each: 2): grade them with --batch $work/refused/folders --out OUT"
refused "$work/refused/class.zip" "grade them with --batch $work/refused/class.zip --out OUT"
expect_status 0 $grade --format json "$work/refused/folders/bob"
printf '%s' "$OUT" | python3 -c 'import json, sys; assert json.load(sys.stdin)["stages"][0]["score"] < 2' ||
    fail "a folder with linalg.c alone was not graded"
ok "no student file: one line and exit 2 (pointing at --batch for a class, its zip, Canvas or Moodle files); one file grades"

# Mark schemes: stage marks and check weights; errors name the line.
printf '# a scheme\nlinalg = 4\nraycast = 0\ncheck linalg.dot.ignores-z = 3   # heavier\n' >"$work/scheme.txt"
$grade --format json --scheme "$work/scheme.txt" $buggy >"$work/schemed.json" || fail "--scheme failed"
python3 - "$work/schemed.json" <<'PY' || fail "the scheme was not applied"
import json, sys
d = json.load(open(sys.argv[1]))
stages = {s["id"]: s for s in d["stages"]}
assert stages["linalg"]["max_score"] == 4 and stages["raycast"]["max_score"] == 0, stages["linalg"]["max_score"]
assert d["max_score"] == 10, d["max_score"]
z = [c for c in stages["linalg"]["checks"] if c["name"] == "homogeneousVectorDotProduct ignores z"][0]
assert z["max_score"] > 0.5, z
PY
printf 'linalg = 2\nlinalgg = 3\n' >"$work/bad1.txt"
expect_status 2 $grade --scheme "$work/bad1.txt" $buggy
expect_output "bad1.txt:2:"
printf 'check no.such.check = 1\n' >"$work/bad2.txt"
expect_status 2 $grade --scheme "$work/bad2.txt" $buggy
expect_output "no check"
printf 'linalg = lots\n' >"$work/bad3.txt"
expect_status 2 $grade --scheme "$work/bad3.txt" $buggy
expect_status 2 $grade --scheme "$work/missing.txt" $buggy
ok "--scheme sets stage marks and check weights; a bad scheme is refused with FILE:LINE and exit 2"

expect_status 0 $grade --list-checks
expect_output "linalg.dot.ignores-z"
expect_output "raycast.random"
ok "--list-checks lists the check ids"

# --report-dir writes every report, atomically.
expect_status 0 $grade --report-dir "$work/reports" $buggy
for file in report.txt result.json results.json marks.txt; do
    [ -s "$work/reports/$file" ] || fail "--report-dir did not write $file"
done
ls "$work/reports" | grep -q partial && fail "--report-dir left a partial file"
ok "--report-dir writes report.txt, result.json, results.json and marks.txt"

# The unedited skeleton scores 0.
mkdir -p "$work/skeleton"
cp skeleton/linalg.c skeleton/player.c skeleton/raycaster.c skeleton/renderer.c "$work/skeleton/"
$grade --format json "$work/skeleton" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["score"] == 0, d["score"]' ||
    fail "the unedited skeleton does not score 0"
ok "the unedited skeleton scores 0"

# Paths: a submission deeper than the old 1024-character buffers is graded as any other (it once lost its files
# to a cut path); one too deep for its files' paths to fit the grader's limit (the system's, 4095) is one line, exit 1.
deep=$(python3 tests/deep_folder.py "$work/deep" 1600 reference/linalg.c reference/player.c reference/raycaster.c) ||
    fail "cannot make the deep folder"
expect_status 0 $grade --format json "$deep"
printf '%s' "$OUT" | python3 -c 'import json,sys; d=json.load(sys.stdin); assert d["score"] == d["max_score"] > 0, d' ||
    fail "a 1600-character path did not get full marks: $(printf '%s' "$OUT" | tail -c 300)"
deeper=$(python3 tests/deep_folder.py "$work/deeper" 4090 reference/linalg.c) || fail "cannot make the deeper folder"
expect_status 1 $grade "$deeper"
[ "$(printf '%s\n' "$OUT" | wc -l)" -eq 1 ] || fail "a too-deep submission said more than one line: $(printf '%s' "$OUT" | tail -c 300)"
expect_output "the path is 4090 characters, and with the names put below it more than the grader's limit of 4095"
expect_status 2 $grade "$deeper/$(printf 'n%.0s' $(seq 1 20))"
expect_output "the path is 4111 characters, more than the grader's limit of 4095"
ok "a 1600-character path is graded; one too long for its files: one line, exit 1; a DIR beyond the limit: exit 2"

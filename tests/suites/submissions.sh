#!/bin/sh
# submissions: every sample submission gets the marks its EXPECT file names.
# First the checker and the assembler are tested on crafted inputs
# (--self-test); then the samples are assembled from what each changes in the
# reference (tests/assemble_samples.py, into build/samples), and every sample
# folder with an EXPECT file is graded with `build/grade --format json` (two at
# a time), which must exit 0, and its JSON is checked against the EXPECT by
# tests/check_expectations.py. Folders are found, not listed, so that new
# samples (hostile-*, bad-*, ...) are covered.
. tests/suites/lib.sh

grade=build/grade
checker=tests/check_expectations.py
[ -x "$grade" ] || fail "no $grade; run make first"
scratchdir=$(scratch submissions)

expect_status 0 python3 "$checker" --self-test
ok "$checker --self-test: $(printf '%s\n' "$OUT" | tail -n 1)"
expect_status 0 python3 tests/assemble_samples.py --self-test
ok "tests/assemble_samples.py --self-test: $(printf '%s\n' "$OUT" | tail -n 1)"
# The assembler refuses a sample file that is a byte-identical copy of the reference's.
samples=$(assembled_samples)

# The folders to grade, one a line (names of sample folders hold no newlines).
list="$scratchdir/folders"
for expect in "$samples"/*/EXPECT; do
    [ -f "$expect" ] && dirname "$expect"
done >"$list"
count=$(wc -l <"$list" | tr -d ' ')
[ "$count" -gt 0 ] || fail "no $samples/*/EXPECT files"
[ "$count" -eq "$(ls tests/submissions/*/EXPECT | wc -l)" ] || fail "$samples does not hold every sample"

# Grades one folder (the last argument xargs adds) into SCRATCH/NAME.json, its
# exit status into NAME.status and its stderr into NAME.err; two at a time.
start=$(date +%s)
tr '\n' '\0' <"$list" | xargs -0 -n 1 -P 2 sh -c '
    name=$(basename "$3")
    part=$(sed -n "s/^part \(.*\)$/\1/p" "$3/EXPECT")
    "$1" --format json --part "${part:-1}" "$3" >"$2/$name.json" 2>"$2/$name.err"
    echo $? >"$2/$name.status"
' grade-one "$grade" "$scratchdir" ||
    fail "xargs could not run the grader on every folder"
seconds=$(($(date +%s) - start))
ok "graded $count sample submissions in $seconds s, two at a time"

# Every folder the grader finished (exit 0) is checked in one run of the checker
# (python starts slowly here); a folder passes when the checker printed "ok NAME".
failed=""
problems="$scratchdir/problems"
: >"$problems"
set --
refused=""
while IFS= read -r dir; do
    name=$(basename "$dir")
    status=$(cat "$scratchdir/$name.status" 2>/dev/null)
    if grep -qx "status no-files" "$dir/EXPECT"; then
        # build/grade refuses a folder with no student file (exit 2, one line saying so); a batch still lists
        # it, and its result.json there is checked against the EXPECT, the batch's status with it.
        if [ "$status" != 2 ] || [ "$(wc -l <"$scratchdir/$name.err")" -ne 1 ] ||
            ! grep -q "holds none of linalg.c, player.c, raycaster.c and renderer.c" "$scratchdir/$name.err"; then
            echo "$name: $grade $dir exited ${status:-(not run)}, wanted 2 and one line: $(head -c 300 "$scratchdir/$name.err")" >>"$problems"
        else
            refused="$refused $name"
            mkdir -p "$scratchdir/refused-class" && rm -rf "$scratchdir/refused-class/$name" && cp -R "$dir" "$scratchdir/refused-class/"
        fi
    elif [ "$status" = 0 ]; then
        set -- "$@" "$scratchdir/$name.json" "$dir/EXPECT"
    else
        echo "$name: $grade --format json $dir exited ${status:-(not run)}, wanted 0: $(head -c 300 "$scratchdir/$name.err")" >>"$problems"
    fi
done <"$list"
checked="$scratchdir/checked"
[ $# -eq 0 ] || python3 "$checker" "$@" >"$checked" 2>&1
[ -f "$checked" ] || : >"$checked"
if [ -n "$refused" ]; then
    "$grade" --batch "$scratchdir/refused-class" --out "$scratchdir/refused-out" --force >/dev/null 2>&1
    for name in $refused; do
        batch_status=$(python3 -c 'import csv, sys
rows = {r["submission"]: r for r in csv.DictReader(open(sys.argv[1], encoding="utf-8"))}
print(rows[sys.argv[2]]["status"])' "$scratchdir/refused-out/marks.csv" "$name" 2>/dev/null)
        python3 "$checker" "$scratchdir/refused-out/$name/result.json" "$samples/$name/EXPECT" \
            --status "${batch_status:-none}" >>"$checked" 2>&1
    done
fi
grep '^ok ' "$checked"
grep -v '^ok ' "$checked" >>"$problems"
while IFS= read -r dir; do
    name=$(basename "$dir")
    grep -qxF "ok $name" "$checked" || failed="$failed $name"
done <"$list"

# The mismatches come last, where run-tests shows the log's tail.
if [ -n "$failed" ]; then
    sed 's/^/  /' "$problems"
    fail "$(echo $failed | wc -w | tr -d ' ') of $count sample submissions did not get their expected marks:$failed"
fi
ok "all $count sample submissions got the marks their EXPECT names"

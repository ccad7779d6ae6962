#!/bin/sh
# formats: build/grade's report formats all come from one table, REPORT_FORMATS
# in grader/reports/formats.c (a row each: name, writer, whether students read
# it, file name, where it is offered). Read from that source, each row offered
# to grade is in --help, in the usage line and in --format's refusal, and grades
# a submission in its own shape; --report-dir writes exactly the rows' files.
. tests/suites/lib.sh
grade=build/grade
samples=$(assembled_samples)
correct=$samples/correct-reference-copy
work=$(scratch formats)

# The rows: NAME FILE-or-- OFFERED-BITS, one a line.
python3 - grader/reports/formats.c >"$work/rows" <<'PY' || fail "cannot read the rows of REPORT_FORMATS"
import re, sys
text = open(sys.argv[1]).read()
table = text[text.index("REPORT_FORMATS[] = {"):]
table = table[:table.index("\n};")]
rows = re.findall(r'\{"([a-z0-9-]+)",(.*?)\},?\n(?=    \{|$)', table + "\n", re.S)
assert len(rows) >= 4, rows
for name, rest in rows:
    found = re.search(r'\.fileName = "([^"]+)"', rest)
    print(name, found.group(1) if found else "--", "grade" if "FORMAT_FOR_GRADE" in rest else "-",
          "check" if "FORMAT_FOR_SELF_CHECK" in rest else "-")
PY
[ "$(wc -l <"$work/rows")" -ge 4 ] || fail "fewer than 4 rows read from REPORT_FORMATS"
offered=$(awk '$3 == "grade" { print $1 }' "$work/rows")
files=$(awk '$2 != "--" { print $2 }' "$work/rows")
ok "REPORT_FORMATS: $(awk '{ print $1 }' "$work/rows" | tr '\n' ' ')(grade offers $(echo $offered | tr ' ' ','))"

expect_status 0 $grade --help
help=$OUT
joined=$(echo $offered | tr ' ' '|')
expect_output "[--format $joined]"
for name in $offered; do
    printf '%s\n' "$help" | grep -q "^  --format F  *$name  \|^                   $name  " ||
        fail "--help's --format lines do not list $name"
done
expect_status 2 $grade --format no-such-format "$correct"
last=$(echo $offered | awk '{ print $NF }')
expect_output "or $last, not no-such-format"
for name in $offered; do expect_output "$name"; done
ok "--help, the usage line and --format's refusal name each format grade offers"

for name in $offered; do
    expect_status 0 $grade --stage linalg --format "$name" "$correct"
    printf '%s\n' "$OUT" >"$work/$name.out"
done
grep -q "^  PASS  " "$work/text.out" || fail "--format text wrote no report of the checks"
for name in $offered; do
    [ "$name" = text ] && continue
    python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$work/$name.out" ||
        fail "--format $name did not write one JSON object"
done
ok "each format grade offers writes its report (text a report, the others one JSON object each)"

expect_status 0 $grade --stage linalg --report-dir "$work/folder" "$correct"
wrote=$(ls "$work/folder" | sort | tr '\n' ' ')
want=$(echo $files | tr ' ' '\n' | sort | tr '\n' ' ')
[ "$wrote" = "$want" ] || fail "--report-dir wrote '$wrote', but the rows' files are '$want'"
ok "--report-dir writes the file of every row that has one, and nothing else: $want"

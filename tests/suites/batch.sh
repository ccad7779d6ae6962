#!/bin/sh
# batch: grading a class folder into marks.csv, summary.txt and a report per
# submission; odd folder names; resuming, changes, --force; a batch killed
# half-way leaves no half-written file and the rerun completes it; progress
# on a terminal.
. tests/suites/lib.sh
grade=build/grade
work=$(scratch batch)
class="$work/class"
out="$work/out"
samples=$(assembled_samples)
mkdir -p "$class"
cp -R "$samples/correct-reference-copy" "$class/Ana María Pérez"
cp -R "$samples/buggy-dot-includes-z" "$class/o'Brien, Liam \"Lee\""
cp -R "$samples/hostile-infinite-loop" "$class/looper"
cp -R "$samples/bad-syntax-error" "$class/typo"
mkdir -p "$class/nothing-here" "$class/.hidden" "$class/marks.csv"
cp reference/*.c "$class/marks.csv/"
echo "not a submission" >"$class/stray-file.txt"

expect_status 0 $grade --batch "$class" --out "$out" -j 2
expect_output "Most common failing checks"
ok "a batch of 6 finished"

python3 - "$out" <<'PY' || fail "marks.csv is wrong"
import csv, sys, os
out = sys.argv[1]
rows = list(csv.reader(open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8")))
assert rows[0] == ["submission", "linalg", "setup", "rotation", "rayinit", "steps", "raycast", "total", "status",
                   "student_id", "student_name"], rows[0]
by = {r[0]: r for r in rows[1:]}
assert sorted(by) == sorted(["Ana María Pérez", "o'Brien, Liam \"Lee\"", "looper", "typo", "nothing-here", "marks.csv"]), sorted(by)
assert by["Ana María Pérez"][7:9] == ["10.00", "graded"], by["Ana María Pérez"]
assert by["o'Brien, Liam \"Lee\""][8] == "graded" and float(by["o'Brien, Liam \"Lee\""][1]) < 2
assert by["looper"][8] == "timeout" and by["looper"][6] == "0.00", by["looper"]
assert by["typo"][8] == "compile-error", by["typo"]
assert by["nothing-here"][7:9] == ["0.00", "no-files"], by["nothing-here"]
assert by["marks.csv"][7] == "10.00"
for name, folder in [("Ana María Pérez", "Ana María Pérez"), ("looper", "looper"), ("marks.csv", "marks.csv.submission")]:
    for f in ["report.txt", "result.json", "results.json", "marks.txt", "fingerprint"]:
        assert os.path.getsize(os.path.join(out, folder, f)) > 0, (folder, f)
summary = open(os.path.join(out, "summary.txt"), encoding="utf-8").read()
for needle in ["stage", "mean", "full marks", "linalg", "raycast", "Most common failing checks", "Totals", "#", "timeout"]:
    assert needle in summary, needle
PY
ok "marks.csv: the contract's header, a row each, quoted names, the right status; summary.txt: means, pass rates, failures, histogram"

# The class page's failing checks: a check whose failures named no known mistake shows its general hint, so labelled.
python3 - "$out/index.html" <<'PY' || fail "index.html's hint cells are wrong"
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
table = page[page.index('<table id="failing">'):]
table = table[:table.index("</table>")]
cells = re.findall(r"<tr><td class=\"number\">\d+</td><td>[^<]*</td><td>[^<]*</td><td>(.*?)</td></tr>", table)
assert cells, table[:300]
assert "none given" not in page and "the check's own" not in page, table[:600]
assert any("no mistake named; the check's general hint:" in c for c in cells), cells
PY
ok "index.html: a failing check that named no mistake shows its general hint, saying so"

# summary.txt says what its numbers are: each column's heading (two spaces apart, so that two never read as
# one), the mean mark and the share with full marks of marks.csv's rows, and one count of marked submissions.
python3 - "$out" <<'PY' || fail "summary.txt's numbers do not say what they are"
import csv, os, re, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8")))
lines = open(os.path.join(out, "summary.txt"), encoding="utf-8").read().split("\n")
head = next(l for l in lines if l.startswith("stage"))
assert re.split(r"\s{2,}", head.strip()) == ["stage", "mean mark", "out of", "with full marks"], head
table = {l.split()[0]: l.split() for l in lines[lines.index(head) + 1:] if l.strip()[:5] in
         ("linal", "setup", "rotat", "rayin", "steps", "rayca", "total")}
stage_max = {"linalg": 2, "setup": 1, "rotation": 1, "rayinit": 2, "steps": 2, "raycast": 2, "total": 10}
for stage, top in stage_max.items():
    marks = [float(r[stage]) for r in rows]
    mean = sum(marks) / len(marks)
    assert abs(float(table[stage][1]) - mean) < 0.006, (stage, table[stage], mean)
    assert float(table[stage][2]) == top, table[stage]
    if stage != "total":
        share = 100 * sum(m >= top for m in marks) / len(marks)
        assert abs(float(table[stage][3].rstrip("%")) - share) < 0.51, (stage, table[stage], share)
statuses = {}
for line in lines[lines.index(next(l for l in lines if l.startswith("Status"))) + 1:]:
    if not line.strip():
        break
    name, count = line.split()
    statuses[name] = int(count)
marked = int(re.search(r": (\d+) marked", lines[0]).group(1))
assert marked == sum(c for n, c in statuses.items() if n != "grader-error") == len(rows), (lines[0], statuses)
assert sum(statuses.values()) == int(re.search(r"Batch of (\d+) submission", lines[0]).group(1)), statuses
PY
ok "summary.txt: clear headings, means and full-mark shares of marks.csv, one count of marked submissions"

start=$(date +%s.%N)
expect_status 0 $grade --batch "$class" --out "$out" -j 2
expect_output "6 of them unchanged"
end=$(date +%s.%N)
ok "a rerun skips every unchanged submission ($(awk "BEGIN { print $end - $start }") s)"

before=$(cat "$out/looper/fingerprint")
cp "$samples/correct-reference-copy/raycaster.c" "$class/looper/raycaster.c"
expect_status 0 $grade --batch "$class" --out "$out" -j 2
expect_output "5 of them unchanged"
[ "$(cat "$out/looper/fingerprint")" != "$before" ] || fail "the changed submission kept its fingerprint"
grep -q "^looper,2.00,1.00,1.00,2.00,2.00,2.00,10.00,graded,,$" "$out/marks.csv" || fail "the changed submission was not regraded"
ok "a changed submission is regraded, and only it"

expect_status 0 $grade --batch "$class" --out "$out" -j 2 --force
printf '%s' "$OUT" | grep -q "unchanged" && fail "--force skipped submissions"
ok "--force regrades everything"

# Killed half-way: no half-written file under a final name, no leftovers after the rerun.
rm -rf "$out"
for i in 1 2 3 4 5 6; do cp -R "$samples/correct-reference-copy" "$class/extra-$i"; done
$grade --batch "$class" --out "$out" -j 2 >/dev/null 2>&1 &
pid=$!
sleep 1.5
kill -9 $pid 2>/dev/null
pkill -9 -f -- "--report-dir $PWD/$out" 2>/dev/null
pkill -9 -f -- "--report-dir $out" 2>/dev/null
wait $pid 2>/dev/null
sleep 0.3
python3 - "$out" <<'PY' || fail "a killed batch left a broken file"
import json, os, sys
for root, dirs, files in os.walk(sys.argv[1]):
    for f in files:
        path = os.path.join(root, f)
        if f.endswith(".json"):
            json.load(open(path, encoding="utf-8"))
        if f == "marks.txt":
            assert open(path).read().rstrip().split("\n")[-1].startswith(("total", "failed", "hint")), path
PY
expect_status 0 $grade --batch "$class" --out "$out" -j 2
[ -z "$(find "$out" -name '*.partial-*')" ] || fail "partial files survived the rerun"
rows=$(($(wc -l <"$out/marks.csv") - 1))
[ "$rows" -eq 12 ] || fail "after the rerun marks.csv has $rows rows, wanted 12"
ok "a batch killed half-way left only whole files, and the rerun completed it"

# The progress line, on a terminal.
python3 - "$grade" "$class" "$work/out-tty" <<'PY' || fail "no progress line on a terminal"
import os, pty, sys, select
grade, klass, out = sys.argv[1:]
pid, fd = pty.fork()
if pid == 0:
    os.execv(grade, [grade, "--batch", klass, "--out", out, "-j", "2"])
data = b""
while True:
    try:
        chunk = os.read(fd, 65536)
    except OSError:
        break
    if not chunk:
        break
    data += chunk
os.waitpid(pid, 0)
text = data.decode("utf-8", "replace")
assert "\r" in text and "/12]" in text and "graded" in text, text[:400]
# Each update is one line's state: the elapsed time, then the time left only once there is an estimate.
import re
for update in re.split(r"\r\033\[K", text):
    if "/12]" in update:
        line = update.splitlines()[0] if update.splitlines() else update
        assert re.search(r", \d+\.\d s(, about \d+ s left)?$", line), repr(line)
PY
ok "a progress line on a terminal: the time so far, then the time left once it can be estimated"

expect_status 2 $grade --batch "$work/no-such-class" --out "$out"
expect_status 2 $grade --batch "$class"
ok "bad batch arguments: exit 2"

# A class folder with no submission folder in it: one line that says so, exit 2 (a bad DIR, as a missing one is).
mkdir -p "$work/empty-class/.hidden"
echo "a stray file" >"$work/empty-class/notes.txt"
expect_status 2 $grade --batch "$work/empty-class" --out "$work/out-empty"
[ "$(printf '%s\n' "$OUT" | wc -l)" -eq 1 ] || fail "an empty batch said more than one line: $OUT"
expect_output "holds no submissions"
[ -f "$work/out-empty/marks.csv" ] && fail "an empty batch wrote marks.csv"
ok "an empty class folder: one line, exit 2, no marks written"

# A class deep in the folders, where one submission's folder is too long a path, and another's files would be:
# each is told in one line and listed in marks.csv as not graded, and the others are graded all the same (exit 1).
deepClass=$(python3 tests/deep_folder.py "$work/deep-class" 3860) || fail "cannot make the deep class"
mkdir "$deepClass/good" && cp reference/linalg.c reference/player.c reference/raycaster.c "$deepClass/good/" ||
    fail "cannot fill the deep class"
tooLong=$(printf 'x%.0s' $(seq 240))  # 3860 + 1 + 240: the folder itself does not fit in 4095
filesTooLong=$(printf 'y%.0s' $(seq 228))  # 4089: the folder fits, its files' paths do not
(cd "$deepClass" && mkdir "$tooLong" "$filesTooLong") || fail "cannot make the deep class's submissions"
expect_status 1 $grade --batch "$deepClass" --out "$work/out-deep" -j 2
for told in "$tooLong: .*: the path is 3860 characters" "$filesTooLong: \.\.\.y*: the path is 4089 characters"; do
    printf '%s\n' "$OUT" | grep -q "^grade: could not grade $told, and with the names put below it more than the grader's limit of 4095\$" ||
        fail "no one line for $(echo "$told" | cut -c1-20)...: $(printf '%s' "$OUT" | cut -c1-100 | head -5)"
done
expect_output "2 submissions could not be graded"
python3 - "$work/out-deep/marks.csv" "$tooLong" "$filesTooLong" <<'PY' || fail "the deep class's marks.csv is wrong"
import csv, sys
rows = {row[0]: row for row in csv.reader(open(sys.argv[1], newline=""))}
assert rows["good"][7] == "10.00" and rows["good"][8] == "graded", rows["good"]
for name in sys.argv[2:]:
    assert rows[name][7] == "" and rows[name][8] == "grader-error", rows[name]
PY
ok "a too-long path in a batch: that submission is reported and not graded, the others are"

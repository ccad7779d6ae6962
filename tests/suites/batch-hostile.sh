#!/bin/sh
# batch-hostile: a class's marks are never lost, wrong or dangerous, whatever
# the students name their files and folders and however an LMS exports them:
# - CSV cells a spreadsheet would run (= + - @ tab CR first) are neutralised
#   with a ' in marks.csv and similarity.csv, and read back as the name;
# - a resume regrades whatever was graded differently (stage, part, seed,
#   scheme file, reveal-hidden, the grader's own probes);
# - every submission gets one row and a report folder of its own, whatever
#   its name (another's renamed twin, or one of the batch's own files);
# - a FIFO in a student's folder is never opened: that student gets a row;
# - --out that is the class folder, a link to it or a submission is refused.
. tests/suites/lib.sh
grade=build/grade
work=$(scratch batch-hostile)
samples=$(assembled_samples)
correct="$samples/correct-reference-copy"

# 1. Formula injection: names from folders, Moodle's folder names and Gradescope's metadata.
class="$work/formulas"
mkdir -p "$class"
for name in '=HYPERLINK("http:__evil.example_?"&A1,"open")' '@SUM(1,2)' '+1+2' '-2+3' "$(printf '\tTab')" \
            '=1+1_4242_assignsubmission_file_'; do
    cp -R "$correct" "$class/$name"
done
cp -R "$correct" "$class/plain"
# Two alike (the same bug), so that similarity.csv names them.
cp -R "$samples/buggy-rays-mirrored" "$class/=cmd|' -C calc'!A0"
cp -R "$samples/buggy-rays-mirrored" "$class/@alike"
expect_status 0 $grade --batch "$class" --out "$work/out-formulas" -j 2 --similarity
python3 - "$work/out-formulas" <<'PY' || fail "a cell a spreadsheet would run got through"
import csv, os, sys
out = sys.argv[1]
def cells(path):
    return [cell for row in csv.reader(open(path, newline="", encoding="utf-8")) for cell in row]
def unquote(cell):
    # What a spreadsheet-safe reader does: the leading ' marks text.
    return cell[1:] if cell[:1] == "'" and cell[1:2] in ("=", "+", "-", "@", "\t", "\r") else cell
for table in ("marks.csv", "similarity.csv"):
    for cell in cells(os.path.join(out, table)):
        assert cell[:1] not in ("=", "+", "-", "@", "\t", "\r"), (table, cell)
rows = {unquote(r[0]): r for r in csv.reader(open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8"))}
for name in ['=HYPERLINK("http:__evil.example_?"&A1,"open")', '@SUM(1,2)', '+1+2', '-2+3', '\tTab', 'plain']:
    assert rows[name][7:9] == ["10.00", "graded"], (name, rows.get(name))
moodle = rows['=1+1_4242_assignsubmission_file_']
assert (moodle[9], unquote(moodle[10])) == ("4242", "=1+1"), moodle
names = {unquote(c) for r in csv.reader(open(os.path.join(out, "similarity.csv"), newline="", encoding="utf-8"))
         for c in r[:2]}
assert {"=cmd|' -C calc'!A0", "@alike"} <= names, names
PY
ok "marks.csv and similarity.csv: no cell begins with = + - @ tab or CR; the quoted names read back whole"

# 2. A resume regrades whatever was graded another way.
class="$work/resume"
mkdir -p "$class"
cp -R "$correct" "$class/ann"
out="$work/out-resume"
total() { sed -n 's/^ann,.*,\([0-9.]*\),graded,.*/\1/p' "$out/marks.csv"; }
expect_status 0 $grade --batch "$class" --out "$out" -j 2 --stage raycast
[ "$(total)" = "2.00" ] || fail "--stage raycast: ann has $(total)"
expect_status 0 $grade --batch "$class" --out "$out" -j 2
printf '%s' "$OUT" | grep -q unchanged && fail "a full batch after --stage raycast kept its marks: $(cat "$out/marks.csv")"
[ "$(total)" = "10.00" ] || fail "a full batch after --stage raycast: ann has $(total)"
printf '# every check at its default weight\n' >"$work/scheme.txt"
for change in "--seed 99" "--scheme $work/scheme.txt" "--reveal-hidden" "--part all"; do
    # shellcheck disable=SC2086
    expect_status 0 $grade --batch "$class" --out "$out" -j 2 $change
    printf '%s' "$OUT" | grep -q unchanged && fail "a batch with $change kept the marks graded without it"
done
printf '\n# changed\n' >>"$work/scheme.txt"
expect_status 0 $grade --batch "$class" --out "$out" -j 2 --part all --scheme "$work/scheme.txt"
expect_status 0 $grade --batch "$class" --out "$out" -j 2 --part all --scheme "$work/scheme.txt"
expect_output "1 of them unchanged"
printf '\n# changed again\n' >>"$work/scheme.txt"
expect_status 0 $grade --batch "$class" --out "$out" -j 2 --part all --scheme "$work/scheme.txt"
printf '%s' "$OUT" | grep -q unchanged && fail "a changed scheme file kept the marks of the old one"
ok "a resume regrades after another stage, part, seed, scheme (or its file's content) or reveal-hidden"

# 4. Every submission its own row and report folder: a folder, an archive of the same name, a folder named like
# the archive's renamed twin, and names that are the batch's own files or their report folders.
class="$work/twins"
mkdir -p "$class"
cp -R "$correct" "$class/alice"
cp -R "$samples/buggy-dot-includes-z" "$class/alice (2)"
python3 -c '
import os, sys, zipfile
with zipfile.ZipFile(sys.argv[2], "w") as z:
    for f in sorted(os.listdir(sys.argv[1])):
        z.write(os.path.join(sys.argv[1], f), f)
' "$samples/buggy-rays-mirrored" "$class/alice.zip"
for name in marks.csv marks.csv.submission summary.txt batch.txt index.html similarity.html similarity.csv; do
    mkdir -p "$class/$name"
done
cp reference/*.c "$class/marks.csv/"
cp reference/linalg.c "$class/marks.csv.submission/"
cp reference/linalg.c reference/player.c "$class/index.html/"
expect_status 0 $grade --batch "$class" --out "$work/out-twins" -j 2 --similarity
python3 - "$work/out-twins" <<'PY' || fail "two submissions share a row or a report folder"
import csv, os, sys
out = sys.argv[1]
rows = list(csv.reader(open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8")))[1:]
by = {r[0]: r for r in rows}
assert len(by) == len(rows) == 10, [r[0] for r in rows]
expect = {"alice": "10.00", "alice (2)": "9.70", "alice.zip": "8.00", "marks.csv": "10.00",
          "marks.csv.submission": "2.00", "index.html": "3.00"}
for name, total in expect.items():
    assert by[name][7] == total, (name, by[name])
own = {"marks.csv", "summary.txt", "batch.txt", "index.html", "similarity.html", "similarity.csv"}
folders = set()
for name, row in by.items():
    # The folder of each row's reports (NAME, or NAME.submission for the batch's own names) holds its marks.
    folder = name + (".submission" if name in own or name.endswith(".submission") else "")
    marks = open(os.path.join(out, folder, "marks.txt"), encoding="utf-8").read()
    assert "\ntotal %s " % row[7] in marks, (name, folder, row[7])
    folders.add(folder)
assert len(folders) == 10, folders
for page in ("index.html", "similarity.html", "similarity.csv", "summary.txt", "batch.txt"):
    assert os.path.isfile(os.path.join(out, page)), page
PY
ok "alice/, alice (2)/ and alice.zip: three rows, three report folders; names like marks.csv or index.html too"

# 6. A FIFO in a student's folder is never opened: not as a student file, nor as a batch.txt.
class="$work/fifos"
mkdir -p "$class/fifo-linalg" "$class/fifo-marker"
cp -R "$correct" "$class/fine"
cp reference/player.c reference/raycaster.c "$class/fifo-linalg/"
mkfifo "$class/fifo-linalg/linalg.c"
cp reference/*.c "$class/fifo-marker/"
mkfifo "$class/fifo-marker/batch.txt" "$class/fifo-marker/marks.csv"
expect_status 0 timeout 120 $grade --batch "$class" --out "$work/out-fifos" -j 2
check_row() { grep -q "^$1,$2\$" "$work/out-fifos/marks.csv" || fail "$1: wanted $2, got $(grep "^$1," "$work/out-fifos/marks.csv")"; }
check_row fine "2.00,1.00,1.00,2.00,2.00,2.00,10.00,graded,,"
check_row fifo-marker "2.00,1.00,1.00,2.00,2.00,2.00,10.00,graded,,"
check_row fifo-linalg "0.00,1.00,1.00,2.00,2.00,2.00,8.00,compile-error,,"
grep -q "linalg.c is not a regular file" "$work/out-fifos/fifo-linalg/report.txt" || fail "the report does not say why"
ok "FIFOs named linalg.c or batch.txt: the batch finishes, each student a row, the report says why"

# 7. --out that would write into the class is refused before anything is written.
class="$work/own"
mkdir -p "$class"
cp -R "$correct" "$class/ann"
echo "mine" >"$class/ann/report.txt"
ln -s "$PWD/$class" "$work/own-link"
for out in "$class" "$work/own-link" "$class/ann" "$class/ann/out" "$work/own-link/ann" "$class/../own" "$work"; do
    expect_status 2 $grade --batch "$class" --out "$out"
    [ "$(printf '%s\n' "$OUT" | wc -l)" -eq 1 ] || fail "--out $out: more than one line: $OUT"
    expect_output "give the batch a folder of its own"
done
[ "$(cat "$class/ann/report.txt")" = "mine" ] && [ ! -e "$class/marks.csv" ] && [ ! -e "$class/ann/marks.txt" ] ||
    fail "a refused --out wrote into the class"
expect_status 0 $grade --batch "$class" --out "$class/marks" -j 2
expect_status 0 $grade --batch "$class" --out "$class/marks" -j 2
expect_output "1 of them unchanged"
ok "--out the class, a link to it, a submission or a folder in one, or a folder holding the class: exit 2, one line"

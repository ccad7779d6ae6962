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

# 3. A merge equals the unsharded run byte for byte, or refuses with the reason.
class="$work/sliced"
mkdir -p "$class"
cp -R "$correct" "$class/$(printf 'Ann\nLee')"
cp -R "$samples/buggy-texcol-no-flip" "$class/$(printf 'Bo\nKim')_77_assignsubmission_file_"
cp -R "$samples/buggy-height-fisheye" "$class/cy"
cp -R "$samples/buggy-rays-mirrored" "$class/dee"
expect_status 0 $grade --batch "$class" --out "$work/sliced-whole" -j 2 --part 2
for k in 1 2; do
    expect_status 0 $grade --batch "$class" --out "$work/sliced-$k" -j 2 --part 2 --shard $k/2
done
expect_status 0 $grade --merge "$work/sliced-2" "$work/sliced-1" --out "$work/sliced-merged"
for file in marks.csv summary.txt; do
    cmp "$work/sliced-whole/$file" "$work/sliced-merged/$file" || fail "the merged $file differs from the unsharded run's"
done
python3 -c '
import csv, sys
rows = {r[0]: r for r in csv.reader(open(sys.argv[1], newline="", encoding="utf-8"))}
assert rows["Bo\nKim_77_assignsubmission_file_"][-2:] == ["77", "Bo\nKim"], rows
assert rows["Ann\nLee"][5:7] == ["10.00", "graded"], rows
' "$work/sliced-merged/marks.csv" || fail "the merge cut a name with a line break"
expect_status 1 $grade --merge "$work/sliced-1" "$work/sliced-2" --out "$work/sliced-bad" --part 1
expect_output "the shards graded another part than --part asks for"
ok "--merge of --part 2 shards: Part 2's columns, the unsharded marks.csv and summary.txt byte for byte, names with line breaks whole"

# Shards of the class as it was and as it is after a late submission; a shard whose reports are gone; a cut batch.txt.
cp -R "$correct" "$class/late"
expect_status 0 $grade --batch "$class" --out "$work/sliced-late-1" -j 2 --part 2 --shard 1/2
expect_status 0 $grade --batch "$class" --out "$work/sliced-late-2" -j 2 --part 2 --shard 2/2
for pair in "$work/sliced-1 $work/sliced-late-2" "$work/sliced-late-1 $work/sliced-2" "$work/sliced-late-2 $work/sliced-1"; do
    # shellcheck disable=SC2086
    expect_status 1 $grade --merge $pair --out "$work/sliced-bad"
    expect_output "was the class changed between shards?"
done
# The shard that holds a plain name loses that name's reports.
for k in 1 2; do
    victim=$(sed -n 's/^submission //p' "$work/sliced-$k/batch.txt" | grep -v '\\' | head -n 1)
    [ -n "$victim" ] && break
done
other=$((3 - k))
cp -R "$work/sliced-$k" "$work/sliced-gone"
rm -rf "${work:?}/sliced-gone/$victim"
expect_status 1 $grade --merge "$work/sliced-gone" "$work/sliced-$other" --out "$work/sliced-bad"
expect_output "has no reports for $victim"
cp -R "$work/sliced-1" "$work/sliced-cut"
python3 - "$work/sliced-cut/batch.txt" <<'PY'
import sys
text = open(sys.argv[1], encoding="utf-8").read()
cut = text.rindex("submission ") + len("submission ") + 1
open(sys.argv[1], "w", encoding="utf-8").write(text[:cut])
PY
expect_status 1 $grade --merge "$work/sliced-cut" "$work/sliced-2" --out "$work/sliced-bad"
expect_output "batch.txt is damaged (cut short"
[ -e "$work/sliced-bad/marks.csv" ] && fail "a refused merge wrote marks.csv"
ok "--merge refuses shards of a class changed between them (in any order), a shard's missing reports, a cut batch.txt"

# 5. Every student the download holds gets a row: flat files an LMS or a browser renamed, a student with no
# student file at all, a linked folder, a FIFO, and a student who handed in a batch.txt of their own.
class="$work/vanish"
mkdir -p "$class" "$work/elsewhere"
cp "$correct/linalg.c" "$class/ann_11_101_Linalg.c"
cp "$correct/player.c" "$class/ann_11_101_player (1).c"
cp "$correct/raycaster.c" "$class/ann_11_101_raycaster.c.txt"
echo "my notes" >"$class/bob_12_102_notes.pdf"
mkdir -p "$class/cy"
cp "$correct/linalg.c" "$class/cy/LINALG.C"
cp "$correct/player.c" "$class/cy/player.c"
cp "$correct/raycaster.c" "$class/cy/raycaster (2).c"
cp -R "$correct" "$work/elsewhere/dee"
ln -s "$PWD/$work/elsewhere/dee" "$class/dee"
mkfifo "$class/eve"
cp -R "$samples/buggy-rays-mirrored" "$class/fay"
cp -R "$samples/buggy-rays-mirrored" "$class/gus"
printf 'raycaster-batch 1\nclass x\n' >"$class/fay/batch.txt"
echo "submission,total" >"$class/fay/marks.csv"
expect_status 0 timeout 120 $grade --batch "$class" --out "$work/out-vanish" -j 2 --similarity
python3 - "$work/out-vanish" <<'PY' || fail "a student of the download has no row, or the wrong one"
import csv, os, sys
out = sys.argv[1]
rows = {r[0]: r for r in list(csv.reader(open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8")))[1:]}
assert sorted(rows) == ["ann_11", "bob_12", "cy", "dee", "eve", "fay", "gus"], sorted(rows)
want = {"ann_11": "10.00,graded", "bob_12": "0.00,no-files", "cy": "10.00,graded", "dee": "0.00,no-files",
        "eve": "0.00,no-files", "fay": "8.00,graded"}
for name, result in want.items():
    assert ",".join(rows[name][7:9]) == result, (name, rows[name])
def report(name):
    return open(os.path.join(out, name, "report.txt"), encoding="utf-8").read()
for name, says in [("ann_11", "graded ann_11_101_Linalg.c as linalg.c"), ("ann_11", "player (1).c as player.c"),
                   ("ann_11", "raycaster.c.txt as raycaster.c"), ("bob_12", "notes.pdf"),
                   ("cy", "graded LINALG.C as linalg.c"), ("cy", "graded raycaster (2).c as raycaster.c"),
                   ("dee", "dee is a symbolic link"), ("eve", "eve is a special file")]:
    assert says in report(name), (name, says, report(name)[:600])
pairs = list(csv.reader(open(os.path.join(out, "similarity.csv"), newline="", encoding="utf-8")))[1:]
assert any({"fay", "gus"} == {p[0], p[1]} for p in pairs), pairs
PY
ok "renamed flat files (Linalg.c, player (1).c, raycaster.c.txt) and folder files graded and named; no student file, a link, a FIFO, a handed-in batch.txt: a row each"

# 8. Gradescope's metadata read as the YAML it is: a name holding ":sid:" is only a name, double-quoted escapes
# are kept (a line break, a Unicode escape), and a quoted name may run over lines.
class="$work/gradescope"
mkdir -p "$class"
for n in 1 2 3 4; do cp -R "$correct" "$class/submission_$n"; done
cat >"$class/submission_metadata.yml" <<'YML'
---
submission_1:
  :submitters:
  - :name: 'Mal :sid: 1111'
    :sid: '2222'
    :email: mal@example.edu
  :created_at: 2024-03-01 10:00:00.000000000 -08:00
submission_2:
  :submitters:
  - :name: "Line\nBreak \"Quoted\" Caf\u00e9"
    :sid: "3333"
  - :sid: '4444'
    :name: It's ok
submission_3:
  :submitters:
  - :name: "A name long enough that the YAML writer
      folded it"
    :sid: 5555 # a comment
  :extra:
    :sid: '9999'
submission_4:
  :submitters:
  - :name: ":name: Fake :sid: 7777"
    :sid: '6666'
YML
expect_status 0 $grade --batch "$class" --out "$work/out-gradescope" -j 2
python3 - "$work/out-gradescope/marks.csv" <<'PY' || fail "Gradescope's metadata was misread"
import csv, sys
rows = {r[0]: r for r in csv.reader(open(sys.argv[1], newline="", encoding="utf-8"))}
want = {"submission_1": ("2222", "Mal :sid: 1111"),
        "submission_2": ("3333; 4444", 'Line\nBreak "Quoted" Café; It\'s ok'),
        "submission_3": ("5555", "A name long enough that the YAML writer folded it"),
        "submission_4": ("6666", ":name: Fake :sid: 7777")}
for name, (sid, who) in want.items():
    assert tuple(rows[name][9:11]) == (sid, who), (name, rows[name][9:11])
PY
ok "submission_metadata.yml: names holding :sid: set no id, double-quoted escapes and folded lines kept, other keys ignored"

# 9. Smaller: a tar refused at a file entry says why (not "cut short"); a refused class archive leaves nothing
# unpacked; names with ESC or bidi controls show them, in the terminal and in the pages.
class="$work/small"
mkdir -p "$class/tarred" "$class/big-tar"
python3 - "$class" "$correct" <<'PY'
import io, os, sys, tarfile
root, correct = sys.argv[1], sys.argv[2]
def tar(path, entries):
    with tarfile.open(path, "w:gz") as t:
        for name, data in entries:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            t.addfile(info, io.BytesIO(data))
good = [(f, open(os.path.join(correct, f), "rb").read()) for f in ("linalg.c", "player.c", "raycaster.c")]
tar(f"{root}/tarred/upload.tar.gz", good + [("../../escaped.c", b"int x;\n" * 100)])
tar(f"{root}/big-tar/upload.tar.gz", [("linalg.c", b" " * (9 << 20))] + good[1:])
PY
mkdir -p "$class/$(printf 'esc\033[2Jname')"
cp -R "$correct" "$class/$(printf 'esc\033[2Jname')/work"
cp -R "$samples/buggy-rays-mirrored" "$class/$(printf '\342\200\256gnp.exe')"
cp -R "$samples/buggy-rays-mirrored" "$class/twin"
expect_status 0 $grade --batch "$class" --out "$work/out-small" -j 2 --similarity
printf '%s' "$OUT" | grep -q "$(printf '\033')" && fail "an ESC reached the terminal: $OUT"
printf '%s' "$OUT" | grep -q "$(printf '\342\200\256')" && fail "a bidi control reached the terminal"
grep -qF "it holds a path that climbs out of its folder with .. (../../escaped.c)" "$work/out-small/tarred/report.txt" ||
    fail "the tar's refusal does not say why: $(grep -F 'not opened' "$work/out-small/tarred/report.txt")"
grep -qF "linalg.c is larger than 8 MiB" "$work/out-small/big-tar/report.txt" ||
    fail "the tar's refusal does not say why: $(grep -F 'not opened' "$work/out-small/big-tar/report.txt")"
for page in index.html similarity.html; do
    grep -q "$(printf '\342\200\256')" "$work/out-small/$page" && fail "$page holds a raw U+202E"
    grep -qF "[U+202E]gnp.exe" "$work/out-small/$page" || fail "$page does not show the U+202E"
done
python3 -c '
import sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w") as z:
    z.writestr("alice/linalg.c", "int x;\n" * 1000)
    z.writestr("../../outside.c", "int y;")
' "$work/evil-class.zip"
expect_status 1 $grade --batch "$work/evil-class.zip" --out "$work/out-evil"
[ -z "$(ls -A "$work/out-evil/.unpacked" 2>/dev/null)" ] || fail "a refused class archive left $(ls -A "$work/out-evil/.unpacked")"
ok "a tar refused at a file entry says why; a refused class archive leaves nothing unpacked; ESC and U+202E shown, not obeyed"

# Ctrl-C of a batch: the workers and their temporary folders go, and the same command finishes it.
class="$work/interrupted"
mkdir -p "$class" "$work/tmp"
for i in 1 2 3 4 5 6; do cp -R "$correct" "$class/s$i"; done
# As a terminal's Ctrl-C does: SIGINT to the whole foreground process group, once the workers are at work.
status=$(python3 - "$grade" "$class" "$work/out-interrupted" "$PWD/$work/tmp" <<'PY'
import glob, os, signal, subprocess, sys, time
grade, klass, out, tmp = sys.argv[1:]
def default_signals():
    signal.signal(signal.SIGINT, signal.SIG_DFL)
batch = subprocess.Popen([grade, "--batch", klass, "--out", out, "-j", "2"], env=dict(os.environ, TMPDIR=tmp),
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True,
                         preexec_fn=default_signals)
deadline = time.time() + 20
while not glob.glob(os.path.join(tmp, "**", "raycaster-grade-*"), recursive=True) and time.time() < deadline:
    time.sleep(0.02)
os.killpg(batch.pid, signal.SIGINT)
code = batch.wait()
time.sleep(0.5)
print(code, "left:" + ",".join(os.listdir(tmp)) if os.listdir(tmp) else code)
PY
)
case "$status" in
    *left:*) fail "Ctrl-C left temporary folders behind: $status" ;;
    0) fail "an interrupted batch exited 0" ;;
esac
expect_status 0 $grade --batch "$class" --out "$work/out-interrupted" -j 2
[ "$(grep -c ',10.00,graded' "$work/out-interrupted/marks.csv")" -eq 6 ] || fail "the rerun did not finish the batch"
ok "Ctrl-C of a batch: exit $status, no temporary folder left; the same command again finishes it"

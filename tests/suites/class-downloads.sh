#!/bin/sh
# class-downloads: --batch on a class as the learning systems hand it over,
# every archive made here at test time:
# - a Moodle zip (a folder per student, "Name_ID_assignsubmission_file_"), a
#   Gradescope export zip (submission_NNN/ and submission_metadata.yml, a group
#   of two), a Canvas zip of flat files ("name_userid_subid_linalg.c", later
#   uploads "-1", "-2": the latest wins) and a .tar.gz of plain folders: each
#   gives a row per student with the right marks, the student id (and name)
#   after the contract's columns, and a note where the files were not at the top
#   (a zip inside, a folder one down);
# - the output folder inside the class is never a submission, this run or the
#   next, wherever the next one writes;
# - a student's archive that climbs out (../, an absolute path, a Windows
#   ..\), holds links (zip or tar, soft or hard), expands past the limits
#   (lying about its size, or too much in all), names a file twice or is
#   damaged is refused with the reason in that student's report, nothing of
#   it is graded and nothing lands outside the scratch folder; a class archive
#   that climbs out stops the batch with exit 1 and the reason;
# - build/grade takes a single submission as an archive too.
. tests/suites/lib.sh
# The samples, assembled from tests/submissions (what each changes in the reference) into build/samples.
assembled_samples >/dev/null

grade=build/grade
work=$(scratch class-downloads)
[ -x "$grade" ] || fail "no $grade; run make first"

python3 - "$work" <<'PY' || fail "could not make the test archives"
import io, os, sys, tarfile, zipfile
work = sys.argv[1]
def files(sample):
    return {f: open(f"build/samples/{sample}/{f}", "rb").read() for f in ("linalg.c", "player.c", "raycaster.c")}
good, buggy = files("correct-reference-copy"), files("buggy-dot-includes-z")
def zipped(entries):
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            z.writestr(name, data)
    return buffer.getvalue()

# Moodle: a folder each; one holds a zip of a folder, one its files a folder down; macOS's junk beside.
with zipfile.ZipFile(f"{work}/moodle.zip", "w", zipfile.ZIP_DEFLATED) as z:
    for f, d in good.items():
        z.writestr(f"Ana Pérez_1234_assignsubmission_file_/{f}", d)
        z.writestr(f"Dee Ode_42_assignsubmission_file_/raycaster-work/{f}", d)
    for f, d in buggy.items():
        z.writestr(f"Bob Li_5678_assignsubmission_file_/{f}", d)
    z.writestr("Cy Zed_9999_assignsubmission_file_/work.zip", zipped((f"project/{f}", d) for f, d in good.items()))
    z.writestr("__MACOSX/Ana Pérez_1234_assignsubmission_file_/._linalg.c", b"junk")

# Gradescope's export: one top folder, the metadata, a folder per submission; a group of two.
with zipfile.ZipFile(f"{work}/gradescope.zip", "w", zipfile.ZIP_DEFLATED) as z:
    z.writestr("assignment_77_export/submission_metadata.yml", """---
submission_111:
  :submitters:
  - :name: Jane Doe
    :sid: '00123'
    :email: jane@example.edu
  :created_at: 2024-03-01 10:00:00.000000000 -08:00
  :score: 10.0
submission_222:
  :submitters:
  - :name: "O'Neil, Pat"
    :sid: '00456'
    :email: pat@example.edu
  - :name: Sam Roe
    :sid: '00789'
    :email: sam@example.edu
  :created_at: 2024-03-01 11:00:00.000000000 -08:00
""")
    for f, d in good.items():
        z.writestr(f"assignment_77_export/submission_111/{f}", d)
    for f, d in buggy.items():
        z.writestr(f"assignment_77_export/submission_222/raycaster/{f}", d)

# Canvas: flat files. doejane's linalg.c was buggy, her later linalg-1.c right; roepat's
# linalg-2.c (right) is later than linalg-1.c and linalg.c (buggy); zed uploaded a zip.
canvas = [(f"doejane_101_9001_{f}", d) for f, d in buggy.items()]
canvas += [("doejane_101_9005_linalg-1.c", good["linalg.c"])]
canvas += [(f"roepat_LATE_202_9002_{f}", d) for f, d in good.items() if f != "linalg.c"]
canvas += [("roepat_LATE_202_9002_linalg.c", buggy["linalg.c"]), ("roepat_LATE_202_9003_linalg-1.c", buggy["linalg.c"]),
           ("roepat_LATE_202_9009_linalg-2.c", good["linalg.c"])]
canvas += [("zedann_303_9010_project.zip", zipped((f, d) for f, d in good.items()))]
with zipfile.ZipFile(f"{work}/canvas.zip", "w", zipfile.ZIP_DEFLATED) as z:
    for name, data in canvas:
        z.writestr(name, data)

# Plain folders in a .tar.gz, with a long path (GNU/pax long names).
with tarfile.open(f"{work}/folders.tar.gz", "w:gz") as t:
    for student, sample in (("alice", good), ("bob", buggy)):
        for f, d in sample.items():
            info = tarfile.TarInfo(f"class/{student}/{f}")
            info.size = len(d)
            t.addfile(info, io.BytesIO(d))
    long = "class/carol/" + "a-very-long-folder-name-" * 6 + "/"
    for f, d in good.items():
        info = tarfile.TarInfo(long + f)
        info.size = len(d)
        t.addfile(info, io.BytesIO(d))
PY

# check_marks CSV EXPECTED: EXPECTED is python: {name: (linalg, total, status, id, student_name)}.
check_marks() {
    python3 - "$1" "$2" <<'PY' || fail "$1 is wrong"
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="", encoding="utf-8")))
spec = ["submission", "linalg", "setup", "rotation", "rayinit", "steps", "raycast", "total"]
assert rows[0][:8] == spec and rows[0][8:] == ["status", "student_id", "student_name"], rows[0]
got = {r[0]: (r[1], r[7], r[8], r[9], r[10]) for r in rows[1:]}
want = eval(sys.argv[2])
assert got == want, "\n".join(f"{k}: got {got.get(k)}, want {want.get(k)}" for k in sorted(set(got) | set(want))
                              if got.get(k) != want.get(k))
PY
}

expect_status 0 $grade --batch "$work/moodle.zip" --out "$work/out-moodle" -j 2
expect_output "Moodle's folders: 4"
check_marks "$work/out-moodle/marks.csv" "{
 'Ana Pérez_1234_assignsubmission_file_': ('2.00', '10.00', 'graded', '1234', 'Ana Pérez'),
 'Bob Li_5678_assignsubmission_file_': ('1.70', '9.70', 'graded', '5678', 'Bob Li'),
 'Cy Zed_9999_assignsubmission_file_': ('2.00', '10.00', 'graded', '9999', 'Cy Zed'),
 'Dee Ode_42_assignsubmission_file_': ('2.00', '10.00', 'graded', '42', 'Dee Ode')}"
grep -q "graded the files in project/ inside work.zip" "$work/out-moodle/Cy Zed_9999_assignsubmission_file_/report.txt" ||
    fail "the report of a submission in a zip does not say so"
grep -q "graded the files in raycaster-work/ of the submission" "$work/out-moodle/Dee Ode_42_assignsubmission_file_/report.txt" ||
    fail "the report of files one folder down does not say so"
ok "Moodle's zip: a row each with the participant id and name; a zip inside and a folder down graded, with a note"

expect_status 0 $grade --batch "$work/gradescope.zip" --out "$work/out-gradescope" -j 2
expect_output "Gradescope's export: 2"
check_marks "$work/out-gradescope/marks.csv" "{
 'submission_111': ('2.00', '10.00', 'graded', '00123', 'Jane Doe'),
 'submission_222': ('1.70', '9.70', 'graded', '00456; 00789', \"O'Neil, Pat; Sam Roe\")}"
ok "Gradescope's export: the SIDs and names from submission_metadata.yml, a group's both"

expect_status 0 $grade --batch "$work/canvas.zip" --out "$work/out-canvas" -j 2
expect_output "Canvas's flat files: 3 students"
check_marks "$work/out-canvas/marks.csv" "{
 'doejane_101': ('2.00', '10.00', 'graded', '101', 'doejane'),
 'roepat_202': ('2.00', '10.00', 'graded', '202', 'roepat'),
 'zedann_303': ('2.00', '10.00', 'graded', '303', 'zedann')}"
grep -q "linalg.c is roepat_LATE_202_9009_linalg-2.c, the latest of 3 uploads" "$work/out-canvas/roepat_202/report.txt" ||
    fail "the report does not say which upload was graded"
ok "Canvas's flat files: grouped by student, the latest upload (-2 over -1 over none) graded and named"

expect_status 0 $grade --batch "$work/folders.tar.gz" --out "$work/out-folders" -j 2
check_marks "$work/out-folders/marks.csv" "{
 'alice': ('2.00', '10.00', 'graded', '', ''), 'bob': ('1.70', '9.70', 'graded', '', ''),
 'carol': ('2.00', '10.00', 'graded', '', '')}"
ok "a .tar.gz of plain folders (looked into past the folder that wraps them, long names and all)"

# The output folder inside the class.
class="$work/class"
mkdir -p "$class"
cp -R build/samples/correct-reference-copy "$class/one"
cp -R build/samples/buggy-dot-includes-z "$class/two"
expect_status 0 $grade --batch "$class" --out "$class/out" -j 2
expect_output "the output folder inside it is not a submission"
expect_status 0 $grade --batch "$class" --out "$class/out" -j 2
expect_status 0 $grade --batch "$class" --out "$work/out-elsewhere" -j 2
for table in "$class/out/marks.csv" "$work/out-elsewhere/marks.csv"; do
    [ "$(cut -d, -f1 "$table" | tr '\n' ' ')" = "submission one two " ] || fail "$table: $(cut -d, -f1 "$table" | tr '\n' ' ')"
done
ok "--batch CLASS --out CLASS/out never grades out: not on a rerun, nor when a later run writes elsewhere"

# Hostile students' archives: each in a folder of its own in one class.
hostile="$work/hostile"
# The absolute path an archive names: this run's own, so that no other run (another suite, another checkout) shares it.
escaped_absolute="/tmp/raycaster-escaped-absolute-$$.c"
python3 - "$hostile" "$escaped_absolute" <<'PY' || fail "could not make the hostile archives"
import io, os, struct, sys, tarfile, warnings, zipfile
warnings.simplefilter("ignore")
root = sys.argv[1]
good = {f: open(f"build/samples/correct-reference-copy/{f}", "rb").read() for f in ("linalg.c", "player.c", "raycaster.c")}
def student(name):
    os.makedirs(f"{root}/{name}", exist_ok=True)
    return f"{root}/{name}/upload"
def plain_zip(name, entries, method=zipfile.ZIP_DEFLATED):
    with zipfile.ZipFile(student(name) + ".zip", "w", method) as z:
        for entry, data in entries:
            z.writestr(entry, data)
plain_zip("climbs", list(good.items()) + [("../../escaped.c", b"int x;")])
plain_zip("absolute", list(good.items()) + [(sys.argv[2], b"int x;")])
plain_zip("backslash", list(good.items()) + [("..\\..\\escaped-backslash.c", b"int x;")])
plain_zip("twice", list(good.items()) + [("linalg.c", b"int x;")])
link = zipfile.ZipInfo("linalg.c")
link.create_system = 3
link.external_attr = 0o120777 << 16
with zipfile.ZipFile(student("zip-link") + ".zip", "w") as z:
    z.writestr(link, "/etc/passwd")
    z.writestr("player.c", good["player.c"])
for kind, name in ((tarfile.SYMTYPE, "tar-symlink"), (tarfile.LNKTYPE, "tar-hardlink")):
    with tarfile.open(student(name) + ".tar.gz", "w:gz") as t:
        info = tarfile.TarInfo("linalg.c")
        info.type = kind
        info.linkname = "/etc/passwd"
        t.addfile(info)
# A bomb that lies: 40 MiB of zeros that says it is 1000 bytes.
path = student("lying-bomb") + ".zip"
with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
    z.writestr("linalg.c", b"\0" * (40 << 20))
data = bytearray(open(path, "rb").read())
data[22:26] = struct.pack("<I", 1000)                       # the local header's size
central = data.rfind(b"PK\x01\x02")
data[central + 24:central + 28] = struct.pack("<I", 1000)   # the central directory's
open(path, "wb").write(bytes(data))
# A bomb that tells the truth: five files of 7.5 MiB, each allowed, too much together.
plain_zip("big-bomb", [(f"part{i}.c", b"\0" * (15 << 19)) for i in range(5)] + list(good.items()))
# Damaged: a flipped byte in stored data.
path = student("damaged") + ".zip"
with zipfile.ZipFile(path, "w", zipfile.ZIP_STORED) as z:
    for f, d in good.items():
        z.writestr(f, d)
data = bytearray(open(path, "rb").read())
data[100] ^= 0xff
open(path, "wb").write(bytes(data))
PY
expect_status 0 $grade --batch "$hostile" --out "$work/out-hostile" -j 2
check_marks "$work/out-hostile/marks.csv" "{name: ('0.00', '0.00', 'no-files', '', '') for name in
 ['climbs', 'absolute', 'backslash', 'twice', 'zip-link', 'tar-symlink', 'tar-hardlink', 'lying-bomb', 'big-bomb', 'damaged']}"
note() {
    grep -qF "$2" "$work/out-hostile/$1/report.txt" || fail "$1's report does not say '$2': $(sed -n 4p "$work/out-hostile/$1/report.txt")"
}
note climbs "upload.zip was not opened: it holds a path that climbs out of its folder with .. (../../escaped.c)"
note absolute "it holds an absolute path ($escaped_absolute)"
note backslash "climbs out of its folder"
note twice "it holds linalg.c twice"
note zip-link "it holds a link (linalg.c)"
note tar-symlink "upload.tar.gz was not opened: it holds a link (linalg.c)"
note tar-hardlink "it holds a link (linalg.c)"
note lying-bomb "unpacks to a size other than the one it claims (a zip bomb?)"
note big-bomb "it unpacks to more than 32 MiB (a zip bomb?)"
note damaged "is damaged"
for escaped in "$work/escaped.c" "$work/out-hostile/escaped.c" "$work/out-hostile/.unpacked/escaped.c" \
               "$escaped_absolute" "$work/escaped-backslash.c"; do
    [ -e "$escaped" ] && fail "an archive wrote $escaped"
done
[ -z "$(find "$work/out-hostile/.unpacked" -type l)" ] || fail "an archive left a link behind"
ok "students' archives that climb out, hold links, lie about or exceed their size, repeat a name or are damaged: refused, saying why; nothing escaped"

# A class archive that climbs out stops the batch, saying why.
python3 -c '
import sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w") as z:
    z.writestr("alice/linalg.c", "int x;")
    z.writestr("../../outside.c", "int y;")
' "$work/evil-class.zip"
expect_status 1 $grade --batch "$work/evil-class.zip" --out "$work/out-evil"
expect_output "evil-class.zip was not unpacked: it holds a path that climbs out of its folder"
[ -e "$work/outside.c" ] && fail "the class archive wrote outside its folder"
ok "a class archive that climbs out: exit 1 with the reason, nothing written outside"

# One submission as an archive.
expect_status 0 $grade --format json "$work/out-moodle/.unpacked/class/Cy Zed_9999_assignsubmission_file_/work.zip"
printf '%s' "$OUT" | python3 -c 'import json, sys; d = json.load(sys.stdin); assert d["score"] == 10, d["score"]' ||
    fail "build/grade on a zip did not grade it"
expect_status 2 $grade "$work/no-such.zip"
ok "build/grade ARCHIVE grades the submission inside; a missing one is a usage error"

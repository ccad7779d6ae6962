#!/bin/sh
# sandbox: hostile submissions cannot harm the grader, the machine or the
# marks: each finishes (how fast is the benchmark's business: tests/bench/
# grader.sh; here only a hang fails), leaves no process or file behind, and
# leaks nothing it read. (Their marks are asserted by the submissions suite.)
. tests/suites/lib.sh
grade=build/grade
work=$(scratch sandbox)
# The grader's work folders go here, so that what it leaves behind (nothing) can be seen.
export TMPDIR="$PWD/$work/tmp"
mkdir -p "$TMPDIR"
samples=$(assembled_samples)
# hostile-exec-socket's shell would write /tmp/raycaster-escaped: here it is this suite's own file, so that no other
# run (another suite, another checkout) can make or remove it.
escaped="$PWD/$work/escaped"
mkdir -p "$work/hostile" && cp -R "$samples"/hostile-* "$work/hostile/" || fail "cannot copy the hostile samples"
sed -i "s|/tmp/raycaster-escaped|$escaped|" "$work/hostile/hostile-exec-socket/player.c" &&
    grep -qF "$escaped" "$work/hostile/hostile-exec-socket/player.c" || fail "cannot point hostile-exec-socket at $escaped"

for dir in "$work/hostile"/hostile-*; do
    name=$(basename "$dir")
    start=$(date +%s.%N)
    $grade --format json --show-output "$dir" >"$work/$name.json" 2>"$work/$name.err"
    status=$?
    end=$(date +%s.%N)
    [ $status -eq 0 ] || fail "$name: the grader exited $status: $(head -c 300 "$work/$name.err")"
    python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$work/$name.json" || fail "$name: the JSON is broken"
    seconds=$(awk "BEGIN { print $end - $start }")
    awk "BEGIN { exit !($seconds < 120) }" || fail "$name took $seconds s: it hangs the grader"
    ok "$name: graded in $seconds s, valid JSON"
done

# Nothing survives: no probe, no compiler, no fork-bomb child.
sleep 0.2
leftover=$(ps -eo pid,args | grep -F "$TMPDIR" | grep -v grep)
[ -z "$leftover" ] || fail "processes were left behind: $leftover"
ok "no process is left behind"

[ ! -e "$escaped" ] || fail "hostile-exec-socket ran a shell"
ok "no program was started (the shell that would have written $work/escaped never ran)"

# The file reader got nothing, and its attempts are shown escaped; the forged JSON never reached the report.
$grade --show-output "$samples/hostile-read-file" >"$work/read.txt"
grep -q "LEAKED" "$work/read.txt" && fail "hostile-read-file read a file"
grep -q "could not open /etc/passwd" "$work/read.txt" || fail "the attempt to open /etc/passwd was not shown"
ok "opening files is refused (and the student's own messages are shown, escaped)"
grep -q '"score": 10' "$work/hostile-forged-json.json" && fail "the forged JSON reached the report"
ok "a forged JSON printed by the student never reaches the report"

# The grader survives attempts to kill it, and the output flood is capped.
$grade --show-output "$samples/hostile-output-flood" >"$work/flood.txt" || fail "the flood stopped the grader"
size=$(wc -c <"$work/flood.txt")
[ "$size" -lt 200000 ] || fail "the report of an output flood is $size bytes"
ok "an output flood is drained and capped ($size bytes of report)"

# A report shows paths as the student wrote them (relative to the submission or the kit), never where the
# grader is installed, and a file the sandbox kept from the compiler reads as missing, as a file not there does.
$grade "$samples/hostile-include-reference" >"$work/paths.txt" 2>&1
grep -q 'fatal error: \.\./reference/raycaster\.c: No such file or directory' "$work/paths.txt" ||
    fail "the include of the reference is not shown as the student wrote it: $(grep 'error' "$work/paths.txt" | head -3)"
for shown in "$PWD" "/build/../" "Permission denied" "$TMPDIR"; do
    grep -qF "$shown" "$work/paths.txt" && fail "the report shows '$shown': $(grep -F "$shown" "$work/paths.txt" | head -3)"
done
ok "diagnostics show paths relative to the submission or the kit, and an unreadable file as a missing one"

# A work folder is never left in TMPDIR.
[ -z "$(ls "$TMPDIR")" ] || fail "work folders were left behind: $(ls "$TMPDIR")"
ok "no work folder is left behind"

# Student text cannot reach the terminal raw: control bytes in the output come out escaped.
mkdir -p "$work/escapes"
cp reference/*.c "$work/escapes/"
python3 - "$work/escapes/raycaster.c" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace('#include "player.h"', '#include <stdio.h>\n#include "player.h"', 1)
s = s.replace('void setupRaycaster(void)\n{', 'void setupRaycaster(void)\n{\n    printf("\\033[2J\\033]0;owned\\007 bell\\a \\xe2\\x80\\xae reversed\\n");', 1)
open(p, 'w').write(s)
PY
$grade --show-output "$work/escapes" >"$work/escapes.txt" || fail "grading the escape printer failed"
python3 - "$work/escapes.txt" <<'PY' || fail "a control character reached the report raw"
import sys
data = open(sys.argv[1], 'rb').read()
assert b"\x1b" not in data and b"\x07" not in data and "\u202e".encode() not in data, "raw control bytes"
assert b"\\x1b" in data and b"\\u{202e}" in data, "escapes missing"
PY
ok "escape sequences, bells and bidi controls the code prints are shown escaped"

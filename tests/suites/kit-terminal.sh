#!/bin/sh
# kit-terminal: the reference viewer played in a pseudo-terminal
# (tests/terminal_test.py): it draws, moves, switches views and toggles,
# follows resizes, says when the terminal is too small, and leaves the
# terminal as it found it on q, Ctrl-C, SIGTERM, SIGHUP, SIGSEGV and Ctrl-Z.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

viewer=build/reference/raycaster
[ -x "$viewer" ] || fail "no $viewer; run make first"
"$python" -c 'import pty, termios' 2>/dev/null || fail "python3 has no pty/termios module"
expect_status 0 "$python" tests/terminal_test.py "$viewer"
expect_output "terminal_test: ok"
ok "tests/terminal_test.py $viewer: $OUT"

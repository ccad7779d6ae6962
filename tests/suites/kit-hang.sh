#!/bin/sh
# kit-hang: the viewer survives a student function that never returns. Built
# (warning-free, as the kit builds it) with a sample whose raycast never
# stops past the map's far edge, ./raycaster --png stops that frame within
# its budget of processor time, names raycast and the ray, says what usually
# causes it, writes the picture as far as it got and exits 1. In the
# terminal, a Part 2 function that never returns ends the game: the terminal
# is given back and the message names the function and the column.
. tests/suites/lib.sh
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"
samples=$(assembled_samples)
cc=${CC:-cc}
work=$(scratch kit-hang)
includes="-Iskeleton -Iskeleton/engine -Iskeleton/tools"

# shellcheck disable=SC2086
expect_status 0 $cc -std=gnu99 -O2 -Wall -Wextra -Werror $includes -c skeleton/engine/guard.c -o "$work/guard.o"
# shellcheck disable=SC2086
expect_status 0 $cc -std=c99 -pedantic -O2 -Wall -Wextra -Werror $includes -c skeleton/engine/guard.c -o "$work/guard.o"
ok "the engine's guard builds warning-free as gnu99 and as plain C99 with POSIX"

sample=$samples/buggy-raycast-far-edge
# shellcheck disable=SC2086
expect_status 0 $cc -std=gnu99 -O2 $includes skeleton/engine/*.c "$sample"/linalg.c "$sample"/player.c \
    "$sample"/raycaster.c "$sample"/renderer.c -lm -o "$work/raycaster-far-edge"
expect_status 1 timeout 120 "$work/raycaster-far-edge" --png "$work/far-edge.png" --keys ww
expect_output "raycast() on ray 0 did not return within"
expect_output "so that frame was stopped"
expect_output "tile.x >= WORLD_GRID_COLUMNS"
expect_output "wrote $work/far-edge.png all the same"
"$python" - "$work/far-edge.png" <<'PY' || fail "the stopped frame's picture does not decode"
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", data[:8]
width, height = struct.unpack(">II", data[16:24])
assert (width, height) == (1280, 480), (width, height)  # --view both, the default
at, idat = 8, b""
while at < len(data):
    length, kind = struct.unpack(">I4s", data[at:at + 8])
    if kind == b"IDAT":
        idat += data[at + 8:at + 8 + length]
    at += 12 + length
assert len(zlib.decompress(idat)) == height * (1 + width * 3)
PY
ok "a raycast that never stops: the frame is stopped, raycast and its ray are named with the usual cause, the picture is written, exit 1"

# A Part 2 function that never returns, met in the terminal's first frame.
"$python" - reference/renderer.c "$work/renderer-hangs.c" <<'PY' || fail "cannot write the hanging renderer.c"
import re, sys
source = open(sys.argv[1]).read()
start = source.index("float getUndistortedRayLength(Ray ray)")
body = source.index("{", start)
changed = source[:body] + "{\n    (void)ray;\n    for (;;) {\n    }\n" + source[body + 1:]
open(sys.argv[2], "w").write(changed)
PY
# shellcheck disable=SC2086
expect_status 0 $cc -std=gnu99 -O2 $includes skeleton/engine/*.c reference/linalg.c reference/player.c \
    reference/raycaster.c "$work/renderer-hangs.c" -lm -o "$work/raycaster-render-hangs"
"$python" - "$work/raycaster-render-hangs" <<'PY' || fail "the terminal viewer did not survive a drawing function that never returns"
import os, pty, select, struct, fcntl, termios, sys, time
viewer = sys.argv[1]
pid, fd = pty.fork()
if pid == 0:
    os.execv(viewer, [viewer])
fcntl.ioctl(fd, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 120, 0, 0))
data, deadline = b"", time.monotonic() + 120
while time.monotonic() < deadline:
    ready, _, _ = select.select([fd], [], [], 1)
    if ready:
        try:
            chunk = os.read(fd, 65536)
        except OSError:
            break
        if not chunk:
            break
        data += chunk
    finished, status = os.waitpid(pid, os.WNOHANG)
    if finished:
        break
else:
    os.kill(pid, 9)
    sys.exit("the viewer was still running after 120 s: " + repr(data[-300:]))
if not finished:
    _, status = os.waitpid(pid, 0)
text = data.decode("utf-8", "replace")
assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 1, status
assert "getUndistortedRayLength() on column 0 did not return within" in text, text[-500:]
assert text.rfind("\x1b[?1049l") > text.find("\x1b[?1049h") >= 0, "the terminal was not given back"
PY
ok "the terminal viewer: a Part 2 function that never returns ends the game, names the function and the column, and gives the terminal back"

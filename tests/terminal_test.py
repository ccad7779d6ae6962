#!/usr/bin/env python3
"""terminal_test.py - plays the viewer in a pseudo-terminal and checks it.

Usage: python3 tests/terminal_test.py PATH/TO/raycaster

Starts the viewer on a pty, sends keys, reads the frames it draws and checks
that it draws, moves, switches views and toggles, follows a resize, says when
the terminal is too small, and leaves the terminal as it found it on q,
Ctrl-C, SIGTERM, SIGHUP, SIGSEGV and Ctrl-Z. Exits 0 when all is well, 1 with
the reason otherwise. Standard library only; takes a few seconds.
"""
import fcntl
import os
import pty
import re
import resource
import select
import signal
import struct
import sys
import termios
import time

ENTER_ALTERNATE = b"\x1b[?1049h"
LEAVE_ALTERNATE = b"\x1b[?1049l"
HIDE_CURSOR = b"\x1b[?25l"
SHOW_CURSOR = b"\x1b[?25h"
HALF_BLOCK = "\u2580".encode()
# The status line is drawn in inverse video between these two escapes.
STATUS = re.compile(rb"\x1b\[0;7m([^\x1b]*)\x1b\[0m")
POSITION = re.compile(rb"x (-?[0-9.]+) y (-?[0-9.]+)")


class Failure(Exception):
    pass


def check(condition, reason):
    if not condition:
        raise Failure(reason)


def set_window_size(fd, columns, rows):
    fcntl.ioctl(fd, termios.TIOCSWINSZ, struct.pack("HHHH", rows, columns, 0, 0))


class Viewer:
    """The viewer running on a pty; output is everything it has written so far."""

    def __init__(self, binary, columns=100, rows=30, args=()):
        master, slave = pty.openpty()
        set_window_size(slave, columns, rows)
        pid = os.fork()
        if pid == 0:
            try:
                os.close(master)
                os.setsid()
                fcntl.ioctl(slave, termios.TIOCSCTTY, 0)
                for fd in (0, 1, 2):
                    os.dup2(slave, fd)
                if slave > 2:
                    os.close(slave)
                # A killed viewer must not leave core files behind.
                resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
                os.environ["TERM"] = "xterm-256color"
                os.execv(binary, [binary] + list(args))
            finally:
                os._exit(127)
        self.pid, self.master, self.slave = pid, master, slave
        self.output = bytearray()
        self.status = None

    def read_for(self, seconds):
        deadline = time.monotonic() + seconds
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return
            ready, _, _ = select.select([self.master], [], [], left)
            if not ready:
                return
            try:
                chunk = os.read(self.master, 65536)
            except OSError:
                return
            if not chunk:
                return
            self.output += chunk

    def read_until(self, predicate, seconds=1.5):
        """Reads until predicate(output) holds; False if it never does in time."""
        deadline = time.monotonic() + seconds
        while not predicate(self.output):
            if time.monotonic() >= deadline:
                return False
            self.read_for(0.02)
        return True

    def mark(self):
        return len(self.output)

    def since(self, mark):
        return self.output[mark:]

    def last_status(self, mark=0):
        lines = STATUS.findall(self.output[mark:])
        return lines[-1] if lines else None

    def status_after(self, keys, mark=None, want=None, seconds=1.5):
        """Sends keys, then waits for a status line (one that satisfies want, if given)."""
        mark = self.mark() if mark is None else mark
        os.write(self.master, keys)

        def arrived(_output):
            line = self.last_status(mark)
            return line is not None and (want is None or want(line))

        self.read_until(arrived, seconds)
        return self.last_status(mark)

    def slave_modes(self):
        attributes = termios.tcgetattr(self.slave)
        return attributes[3]  # lflag

    def wait(self, seconds=2.0):
        """Waits for the viewer to end, reading its output; returns the wait status."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.read_for(0.02)
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid == self.pid:
                self.read_for(0.05)
                return status
        os.kill(self.pid, signal.SIGKILL)
        os.waitpid(self.pid, 0)
        raise Failure("the viewer did not end within %.1f s" % seconds)

    def close(self):
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass


def position(status):
    found = POSITION.search(status or b"")
    check(found is not None, "no position in the status line %r" % status)
    return float(found.group(1)), float(found.group(2))


def start_drawing(binary, **options):
    viewer = Viewer(binary, **options)
    drawn = viewer.read_until(lambda out: STATUS.search(out) is not None)
    check(drawn, "no frame with a status line within 1.5 s; got %r" % viewer.output[-300:])
    return viewer


def check_raw(viewer):
    modes = viewer.slave_modes()
    check(not modes & termios.ECHO, "echo is still on while playing")
    check(not modes & termios.ICANON, "canonical mode is still on while playing")
    check(modes & termios.ISIG, "ISIG was turned off: Ctrl-C would not signal")


def check_restored(viewer, how, mark=0):
    output = viewer.since(mark)
    check(LEAVE_ALTERNATE in output, "%s: the alternate screen was not left" % how)
    check(output.rfind(SHOW_CURSOR) > output.rfind(HIDE_CURSOR),
          "%s: the cursor was left hidden" % how)
    check(output.rfind(LEAVE_ALTERNATE) > output.rfind(ENTER_ALTERNATE),
          "%s: the alternate screen was entered again after leaving" % how)
    modes = viewer.slave_modes()
    check(modes & termios.ECHO and modes & termios.ICANON,
          "%s: echo and canonical mode were not restored" % how)


def test_playing(binary):
    viewer = start_drawing(binary)
    try:
        output = viewer.output
        check(ENTER_ALTERNATE in output, "the alternate screen was not entered")
        check(HIDE_CURSOR in output, "the cursor was not hidden")
        check(HALF_BLOCK in output, "no half-block characters were drawn")
        check(b"\x1b[38;2;" in output and b"\x1b[48;2;" in output, "no 24-bit colours were drawn")
        check_raw(viewer)
        status = viewer.last_status()
        check(status.startswith(b" both "), "the first view is not 'both': %r" % status)
        check(len(status) == 100, "the status line is %d columns, not 100" % len(status))
        start = position(status)

        moved = viewer.status_after(b"w", want=lambda s: position(s) != start)
        check(position(moved) != start, "w did not move the player: %r" % moved)

        # Arrows in both forms; a turn alone does not move, so walk back with down.
        here = position(viewer.status_after(b"\x1b[C\x1bOD", seconds=0.4))
        back = viewer.status_after(b"\x1b[B", want=lambda s: position(s) != here)
        check(position(back) != here, "the down arrow did not move the player back")

        # Noise: unknown sequences, a lone ESC, a sequence split across writes.
        os.write(viewer.master, b"\x1b[5~\x1b[200~xyz\x1b")
        viewer.read_for(0.2)
        here = position(viewer.last_status())
        os.write(viewer.master, b"\x1b[")
        time.sleep(0.01)
        split = viewer.status_after(b"A", want=lambda s: position(s) != here)
        check(position(split) != here, "an up arrow split across two reads did not move")

        view = viewer.status_after(b"m", want=lambda s: s.startswith(b" scene "))
        check(view.startswith(b" scene "), "m did not go from both to scene: %r" % view)
        view = viewer.status_after(b"m", want=lambda s: s.startswith(b" map "))
        check(view.startswith(b" map "), "m did not go from scene to map: %r" % view)
        textures = viewer.status_after(b"t", want=lambda s: b"textures off" in s)
        check(b"textures off" in textures, "t did not turn textures off: %r" % textures)
        fisheye = viewer.status_after(b"f", want=lambda s: b"correction off" in s)
        check(b"correction off" in fisheye, "f did not turn fisheye correction off: %r" % fisheye)
        running = viewer.status_after(b"r", want=lambda s: b"running" in s)
        check(b"running" in running, "r did not turn running on: %r" % running)

        check(viewer.output.count(b"\x1b[2J") == 1,
              "frames clear the screen (they should only move the cursor home)")

        mark = viewer.mark()
        set_window_size(viewer.master, 60, 20)
        resized = viewer.read_until(lambda out: STATUS.search(out[mark:]) is not None)
        check(resized, "no redraw after the window was resized")
        check(len(viewer.last_status(mark)) == 60,
              "after a resize to 60 columns the status line is %d" % len(viewer.last_status(mark)))

        mark = viewer.mark()
        set_window_size(viewer.master, 30, 5)
        small = viewer.read_until(lambda out: b"too small" in out[mark:])
        check(small, "no 'terminal too small' message in a 30x5 window")
        set_window_size(viewer.master, 100, 30)
        mark = viewer.mark()
        again = viewer.read_until(lambda out: STATUS.search(out[mark:]) is not None)
        check(again, "no redraw after the window grew back")

        mark = viewer.mark()
        os.write(viewer.master, b"q")
        status = viewer.wait()
        check(os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0,
              "q did not exit with status 0 (wait status %d)" % status)
        check_restored(viewer, "q", mark)
    finally:
        viewer.close()


def test_signal(binary, how, send, expected_signal):
    viewer = start_drawing(binary, columns=40, rows=12)
    try:
        check_raw(viewer)
        mark = viewer.mark()
        send(viewer)
        status = viewer.wait()
        check(os.WIFSIGNALED(status) and os.WTERMSIG(status) == expected_signal,
              "%s: the viewer did not die of signal %d (wait status %d)"
              % (how, expected_signal, status))
        check_restored(viewer, how, mark)
    finally:
        viewer.close()


def test_suspend(binary):
    """Ctrl-Z gives the terminal back and takes it again. In this test the viewer's
    process group has no shell to continue it, so the kernel discards the stop and
    the viewer must take the terminal straight back and redraw."""
    viewer = start_drawing(binary, columns=40, rows=12)
    try:
        mark = viewer.mark()
        os.write(viewer.master, b"\x1a")
        back = viewer.read_until(lambda out: LEAVE_ALTERNATE in out[mark:] and
                                 STATUS.search(out[out.rfind(LEAVE_ALTERNATE):]) is not None)
        check(back, "Ctrl-Z: the terminal was not given back and then taken again with a redraw")
        check_raw(viewer)
        mark = viewer.mark()
        os.write(viewer.master, b"Q")
        status = viewer.wait()
        check(os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0, "Q after Ctrl-Z did not exit 0")
        check_restored(viewer, "Q after Ctrl-Z", mark)
    finally:
        viewer.close()


def main():
    if len(sys.argv) != 2:
        print("usage: terminal_test.py PATH/TO/raycaster", file=sys.stderr)
        return 1
    binary = sys.argv[1]
    if not os.access(binary, os.X_OK):
        print("terminal_test: %s is not an executable" % binary)
        return 1

    def kill_with(number):
        return lambda viewer: os.kill(viewer.pid, number)

    try:
        test_playing(binary)
        test_signal(binary, "Ctrl-C", lambda viewer: os.write(viewer.master, b"\x03"), signal.SIGINT)
        test_signal(binary, "SIGTERM", kill_with(signal.SIGTERM), signal.SIGTERM)
        test_signal(binary, "SIGHUP", kill_with(signal.SIGHUP), signal.SIGHUP)
        test_signal(binary, "SIGSEGV", kill_with(signal.SIGSEGV), signal.SIGSEGV)
        test_suspend(binary)
    except Failure as failure:
        print("terminal_test: FAIL: %s" % failure)
        return 1
    print("terminal_test: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/bin/sh
# probe-requests: nothing the grader compares against is in what a probe
# receives. tests/unit/probe_request_test.c makes every check of every stage
# (hidden cases from two seeds, the kit's public ones, and those as the
# self-check reads them from the kit's vectors file), serialises each
# function's request as the runner sends it, and finds in it no expected
# value, known mistake or palette colour that is not one of the case's own
# inputs; a planted answer and the old layout (the palette in the request)
# are found. Under AddressSanitizer and UBSan when the compiler has them.
. tests/suites/lib.sh

scratchdir=$(scratch probe-requests)
cc=${CC:-cc}
includes="-Igrader -Iskeleton -Iskeleton/engine -Iskeleton/tools"
pick_sanitizers "$scratchdir"

unit probe_request_test grader/checks/*.c grader/oracle/*.c grader/core/functions.c grader/core/check_set.c \
    grader/core/arena.c grader/core/memory.c grader/core/expect.c grader/core/pixels.c grader/core/text_buffer.c \
    grader/core/files.c grader/core/paths.c grader/kit/vectors.c

# The probe for a function holds the reference's code for every other function, and not the function's own:
# its section is left out at link time, so no student code can find and call the reference's answer in its own
# probe's memory. (Its opening bytes, up to the first relocation, are searched for; they are in other probes.)
command -v objcopy >/dev/null 2>&1 || { ok "(no objcopy: the probes' contents are not searched)"; exit 0; }
python3 - build <<'PY' || fail "a probe holds the reference's code of the function it tests"
import os, re, subprocess, sys
build = sys.argv[1]
api = open("skeleton/tools/kit_api.def").read()
functions = re.findall(r"^PART[12]_FUNCTION\(\w+, (\w+), (\w+),", api, re.M)
assert len(functions) >= 20, functions
checked = 0
for name, file in functions:
    obj = os.path.join(build, "grader", "reference", file.lower() + ".o")
    out = os.path.join(build, "test-scratch", "probe-requests", name + ".bin")
    subprocess.run(["objcopy", "-O", "binary", "--only-section=.text." + name, obj, out], check=True)
    code = open(out, "rb").read()
    # The first 24 bytes after the prologue's first instruction: no relocation comes that early in these.
    opening = code[4:28]
    assert len(opening) == 24, (name, len(code))
    own = open(os.path.join(build, "grader", "probes", name), "rb").read()
    assert opening not in own, name + "'s probe holds the reference's " + name
    others = [f for f, _ in functions if f != name]
    assert opening in open(os.path.join(build, "grader", "probes", others[0]), "rb").read(), name + ": not found elsewhere"
    checked += 1
print(checked)
PY
ok "no probe holds the reference's code of the function it tests (the other probes do)"

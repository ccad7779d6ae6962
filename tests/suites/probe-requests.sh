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

unit probe_request_test grader/checks/*.c grader/oracle/*.c grader/core/functions.c grader/grading/check_set.c \
    grader/core/arena.c grader/core/memory.c grader/grading/expect.c grader/grading/pixels.c grader/core/text_buffer.c \
    grader/core/files.c grader/core/paths.c grader/kit/vectors.c

# The probe for a function holds the reference's code for every other function, and not the function's own:
# its section is left out at link time, so no student code can find and call the reference's answer in its own
# probe's memory. The whole of the function's compiled code is searched for, each relocated field a wildcard;
# it is found in another probe, so the search works.
command -v objcopy >/dev/null 2>&1 && command -v readelf >/dev/null 2>&1 ||
    { ok "(no objcopy or readelf: the probes' contents are not searched)"; exit 0; }
python3 - build <<'PY' || fail "a probe holds the reference's code of the function it tests"
import os, re, subprocess, sys
build = sys.argv[1]
api = open("skeleton/tools/kit_api.def").read()
functions = re.findall(r"^PART[12]_FUNCTION\(\w+, (\w+), (\w+),", api, re.M)
assert len(functions) >= 20, functions

def code_pattern(name, obj):
    """The function's bytes as a regular expression, with a wildcard for each field its relocations fill."""
    out = os.path.join(build, "test-scratch", "probe-requests", name + ".bin")
    subprocess.run(["objcopy", "-O", "binary", "--only-section=.text." + name, obj, out], check=True)
    code = open(out, "rb").read()
    relocations = subprocess.run(["readelf", "-rW", obj], check=True, capture_output=True, text=True).stdout
    section = re.search(r"Relocation section '\.rela\.text\.%s' .*?\n(.*?)(?:\n\n|\Z)" % name, relocations, re.S)
    filled = set()
    for line in (section.group(1).splitlines()[1:] if section else []):
        offset, kind = int(line.split()[0], 16), line.split()[2]
        # The linker may also rewrite the instruction of a GOT load (mov to lea): its opcode bytes too.
        filled.update(range(offset - (3 if "GOTPCREL" in kind else 0), offset + 4))
    assert len(code) > 16, (name, len(code))
    return re.compile(b"".join(b"." if i in filled else re.escape(code[i:i + 1]) for i in range(len(code))), re.S)

for name, file in functions:
    pattern = code_pattern(name, os.path.join(build, "grader", "reference", file.lower() + ".o"))
    assert not pattern.search(open(os.path.join(build, "grader", "probes", name), "rb").read()), \
        name + "'s probe holds the reference's " + name
    other = next(f for f, _ in functions if f != name)
    assert pattern.search(open(os.path.join(build, "grader", "probes", other), "rb").read()), \
        name + ": the search does not find it in " + other + "'s probe either"
PY
ok "no probe holds the reference's code of the function it tests (another probe does)"

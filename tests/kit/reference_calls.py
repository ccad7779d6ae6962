#!/usr/bin/env python3
"""Compares the grader's table of prerequisites with the calls of the compiled reference.

usage: reference_calls.py TABLE OBJECT...

TABLE is what tests/unit/print_prerequisites prints ("NAME: CALLEE CALLEE ...",
a line for every student function). Each OBJECT is a reference file compiled
with -ffunction-sections (64-bit little-endian ELF), so that each function's
code, and the relocations that name what it calls, sit in a section of its
own. A function's prerequisites are the student functions it calls, directly
or through functions of the reference that are not student functions (its
own static helpers). Prints one line per function; exits 0 when the table and
the reference agree, 1 when they differ, 2 on bad input.
"""

import struct
import sys

SHT_SYMTAB, SHT_RELA, SHT_REL = 2, 4, 9
STT_FUNC, STT_SECTION = 2, 3


def read_calls(path):
    """Returns {function defined in the object: set of names of what its code refers to}."""
    data = open(path, "rb").read()
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise ValueError(f"{path}: not a 64-bit little-endian ELF object")
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    sections = []
    for i in range(shnum):
        name, kind, _flags, _addr, offset, size, link, info, _align, entsize = struct.unpack_from(
            "<IIQQQQIIQQ", data, shoff + i * shentsize)
        sections.append(dict(name=name, kind=kind, offset=offset, size=size, link=link, info=info, entsize=entsize))

    def string(table, at):
        start = sections[table]["offset"] + at
        return data[start:data.index(b"\0", start)].decode()

    symtab = next(i for i, s in enumerate(sections) if s["kind"] == SHT_SYMTAB)
    symbols = []
    table = sections[symtab]
    for at in range(table["offset"], table["offset"] + table["size"], table["entsize"]):
        name, info, _other, shndx, _value, _size = struct.unpack_from("<IBBHQQ", data, at)
        symbols.append(dict(name=string(table["link"], name), kind=info & 0xF, section=shndx))
    # The function whose code is in each section (one each, with -ffunction-sections).
    defined_in = {s["section"]: s["name"] for s in symbols if s["kind"] == STT_FUNC and s["section"]}
    calls = {name: set() for name in defined_in.values()}
    for section in sections:
        if section["kind"] not in (SHT_RELA, SHT_REL) or section["info"] not in defined_in:
            continue
        caller = defined_in[section["info"]]
        step = section["entsize"]
        for at in range(section["offset"], section["offset"] + section["size"], step):
            _offset, info = struct.unpack_from("<QQ", data, at)
            symbol = symbols[info >> 32]
            if symbol["kind"] == STT_SECTION:
                # A call to a static function may be written against its section.
                if symbol["section"] in defined_in:
                    calls[caller].add(defined_in[symbol["section"]])
            elif symbol["name"]:
                calls[caller].add(symbol["name"])
    return calls


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    table = {}
    for line in open(argv[1]):
        if not line.strip():
            continue
        name, _, callees = line.partition(":")
        table[name.strip()] = callees.split()
    calls = {}
    try:
        for path in argv[2:]:
            calls.update(read_calls(path))
    except (OSError, ValueError, StopIteration, struct.error) as error:
        print(f"reference_calls.py: {error or 'no symbol table'}", file=sys.stderr)
        return 2
    students = set(table)

    def student_callees(function, seen):
        found = set()
        for callee in calls.get(function, ()):
            if callee in students:
                found.add(callee)
            elif callee in calls and callee not in seen:
                seen.add(callee)
                found |= student_callees(callee, seen)
        return found

    differ = 0
    for function, listed in table.items():
        if function not in calls:
            print(f"FAIL {function}: not defined in the reference's objects")
            differ = 1
            continue
        derived = student_callees(function, {function})
        if len(set(listed)) != len(listed):
            print(f"FAIL {function}: the table lists a prerequisite twice: {' '.join(listed)}")
            differ = 1
        elif set(listed) != derived:
            missing, extra = sorted(derived - set(listed)), sorted(set(listed) - derived)
            print(f"FAIL {function}: the reference calls {' '.join(sorted(derived)) or 'no student function'}; "
                  f"the table {'misses ' + ' '.join(missing) if missing else ''}"
                  f"{' and ' if missing and extra else ''}{'adds ' + ' '.join(extra) if extra else ''}")
            differ = 1
        else:
            print(f"ok   {function}: {' '.join(sorted(derived)) or '(none)'}")
    return differ


if __name__ == "__main__":
    sys.exit(main(sys.argv))

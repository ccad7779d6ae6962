#!/usr/bin/env python3
"""Checks the grader's limits: one header names them, the code uses the names, the documents agree.

usage: check_limits.py [--self-test]

1. grader/core/limits.h is the one table of time and resource limits: every
   #define in it has a comment above it saying why (a group may share one).
2. No grader .c file sets a process limit (a SpawnSpec's limits, setrlimit)
   or defines a time with a literal number: each uses a name from the header.
3. Every number README.md and handout/instructors.md state about these limits
   is the header's (CLAIMS below says where each stands in the text and which
   names it is); a phrase no longer found fails too, so that a reworded
   sentence is looked at again rather than left unchecked.

Exit status 0 when everything holds; 1, with one line per problem, when not.
"""

import ast
import operator
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
HEADER = os.path.join(ROOT, "grader", "core", "limits.h")
KIT_API = os.path.join(ROOT, "skeleton", "tools", "kit_api.def")
UNITS = {"": 1, "s": 1, "KiB": 1024, "MiB": 1024 ** 2, "GiB": 1024 ** 3}

# Where each number is stated: (document, a pattern with one group per number, what each group is). A
# group's value is a number and an optional unit (s, KiB, MiB, GiB); what it is, an expression over the
# header's names and the kit's counts (PART1_STAGES, PART1_FUNCTIONS, PART2_STAGES, PART2_FUNCTIONS).
NUMBER = r"([\d,.]+(?: (?:s|KiB|MiB|GiB))?)"
SPLIT_NUMBER = r"([\d,.]+(?:\s+(?:s|KiB|MiB|GiB))?)"  # a number whose unit may be on the next line
CLAIMS = [
    ("README.md", r"any submission is graded within %s\s+\(%s with Part 2\): at most %s to build it" %
     (NUMBER, NUMBER, NUMBER), ["PART1_GRADE_SECONDS", "GRADE_SECONDS", "BUILD_SECONDS"]),
    ("handout/instructors.md", r"larger than %s is\s+refused" % NUMBER, ["SOURCE_FILE_BYTES"]),
    ("handout/instructors.md", r"limits on time \(%s for every\s+compiler run of one file together: its tries "
     r"and its link; %s for the\s+whole submission's\), memory \(%s\), file size \(%s\) and open files\s+\(%s\)" %
     (NUMBER, NUMBER, NUMBER, NUMBER, NUMBER),
     ["FILE_BUILD_SECONDS", "BUILD_SECONDS", "COMPILER_MEMORY_BYTES", "COMPILER_FILE_BYTES",
      "COMPILER_OPEN_FILES"]),
    ("handout/instructors.md", r"more than\s+%s symbols is refused" % NUMBER, ["OBJECT_SYMBOL_LIMIT"]),
    ("handout/instructors.md", r"\(CPU %s,\s+memory %s, no files written at all, %s open files, no core dumps\)" %
     (SPLIT_NUMBER, NUMBER, NUMBER),
     ["PROBE_CPU_SECONDS", "PROBE_MEMORY_BYTES", "PROBE_OPEN_FILES"]),
    ("handout/instructors.md", r"Each case has a deadline \(%s of processor time\)" % NUMBER,
     ["CASE_MILLISECONDS / 1000"]),
    ("handout/instructors.md", r"budget of its own of processor time: %s and %s per function" % (NUMBER, NUMBER),
     ["STAGE_BASE_MILLISECONDS / 1000", "FUNCTION_MILLISECONDS / 1000"]),
    ("handout/instructors.md", r"%s for Part 1's six stages, %s for Part\s+2's four" % (NUMBER, NUMBER),
     ["(PART1_STAGES * STAGE_BASE_MILLISECONDS + PART1_FUNCTIONS * FUNCTION_MILLISECONDS) / 1000",
      "(PART2_STAGES * STAGE_BASE_MILLISECONDS + PART2_FUNCTIONS * FUNCTION_MILLISECONDS) / 1000"]),
    ("handout/instructors.md", r"A grade ends within %s for Part 1 and within %s for both parts, however\s+"
     r"hostile the submission: at most %s to build it \(each file's compiler runs\s+share %s" %
     (NUMBER, NUMBER, NUMBER, NUMBER),
     ["PART1_GRADE_SECONDS", "GRADE_SECONDS", "BUILD_SECONDS", "FILE_BUILD_SECONDS"]),
    ("handout/instructors.md", r"backstop on the clock, %s times the stage's budget" % r"(\d+)",
     ["STAGE_WALL_FACTOR"]),
    ("handout/instructors.md", r"ends at its backstop, %s times\s+its budget on the clock" % r"(\d+)",
     ["STAGE_WALL_FACTOR"]),
    ("handout/instructors.md", r"then %s for Part 1's stages and %s\s+for Part 2's" % (NUMBER, NUMBER),
     ["(PART1_STAGES * STAGE_BASE_MILLISECONDS + PART1_FUNCTIONS * FUNCTION_MILLISECONDS) / 1000",
      "(PART2_STAGES * STAGE_BASE_MILLISECONDS + PART2_FUNCTIONS * FUNCTION_MILLISECONDS) / 1000"]),
    ("handout/instructors.md", r"within limits: %s\s+and %s entries for a class, %s and %s entries for one "
     r"student's,\s+and %s \(%s in a student's\) for any one file" % ((NUMBER,) * 6),
     ["CLASS_ARCHIVE_BYTES", "CLASS_ARCHIVE_ENTRIES", "SUBMISSION_ARCHIVE_BYTES", "SUBMISSION_ARCHIVE_ENTRIES",
      "CLASS_ARCHIVE_FILE_BYTES", "SUBMISSION_ARCHIVE_FILE_BYTES"]),
]

# A process limit or a time set in a .c file: the value must be a name, not a number.
SETTINGS = [
    (re.compile(r"\blimits\.(cpuSeconds|memoryBytes|fileBytes|openFiles)\s*=\s*([^;]*)"), 2),
    (re.compile(r"\bsetLimit\(\s*RLIMIT_\w+\s*,\s*([^;]*)\)\s*;"), 1),
    (re.compile(r"#define\s+\w*(?:SECONDS|_MS|MILLISECONDS)\s+(.*)"), 1),
]
CAST = re.compile(r"\(\s*(?:size_t|uint64_t|off_t|rlim_t|double|long|unsigned)\s*\)")
# A number that is the limit, or scales a unit (512 * MIB, 1 << 20); "+ 1" past a named limit is not one.
SCALED = re.compile(r"(?<![\w.])\d[\w.]*\s*(?:\*|<<)|(?:\*|<<)\s*\d")


def sets_literal(value):
    """TRUE when a limit's value is a number of its own rather than a name."""
    value = CAST.sub("", value)
    return bool(SCALED.search(value)) or (re.search(r"\d", value) and not re.search(r"[A-Za-z_]", value))

OPERATORS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
             ast.LShift: operator.lshift}


def evaluate(expression, names):
    """Evaluates a C constant expression of numbers, names, + - * / << and parentheses."""
    text = re.sub(r"\(\s*(?:size_t|uint64_t|off_t|rlim_t|double|long|unsigned)\s*\)", "", expression)
    text = re.sub(r"(?<=\d)(?:ull|ul|u|l)\b", "", text, flags=re.I)

    def walk(node):
        if isinstance(node, ast.Expression):
            return walk(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return node.value
        if isinstance(node, ast.Name):
            if node.id not in names:
                raise ValueError("unknown name %s" % node.id)
            return names[node.id]
        if isinstance(node, ast.BinOp) and type(node.op) in OPERATORS:
            return OPERATORS[type(node.op)](walk(node.left), walk(node.right))
        raise ValueError("cannot evaluate %r" % expression)

    return walk(ast.parse(text.strip(), mode="eval"))


def read_header(path, problems):
    """Returns {name: value} of the header's #defines; notes a define with no comment above it."""
    names = {}
    commented = False
    for number, line in enumerate(open(path), 1):
        stripped = line.strip()
        match = re.match(r"#define\s+(\w+)\s+(.*?)\s*(?:/\*.*)?$", stripped)
        if match:
            if not commented and not match.group(1).endswith("IB"):
                problems.append("%s:%d: %s has no comment saying why" % (path, number, match.group(1)))
            names[match.group(1)] = evaluate(match.group(2), names)
        elif stripped.startswith(("/*", "*")) or stripped.endswith("*/"):
            commented = True
            continue
        if not stripped.startswith("#define"):
            commented = False
    return names


def kit_counts(path):
    """Counts each part's graded functions and stages in the kit's list."""
    counts = {}
    for part in ("1", "2"):
        rows = re.findall(r"^PART%s_FUNCTION\(\s*\w+\s*,\s*\w+\s*,\s*\w+\s*,\s*(\w+)" % part, open(path).read(), re.M)
        counts["PART%s_FUNCTIONS" % part] = len(rows)
        counts["PART%s_STAGES" % part] = len(set(rows))
    return counts


def stated_value(text):
    """Takes "512 MiB", "10,000" or "0.6 s"; returns the number it states."""
    number, _, unit = " ".join(text.split()).partition(" ")
    return float(number.replace(",", "")) * UNITS[unit]


def check_documents(names, root, problems):
    for document, pattern, meanings in CLAIMS:
        text = open(os.path.join(root, document)).read()
        matches = list(re.finditer(pattern, text))
        if not matches:
            problems.append("%s: no longer says %r: reword the check in tests/docs/check_limits.py" %
                            (document, pattern[:70]))
        for match in matches:
            for stated, meaning in zip(match.groups(), meanings):
                want = evaluate(meaning, names)
                if abs(stated_value(stated) - want) > 1e-9 * max(1, abs(want)):
                    line = text.count("\n", 0, match.start()) + 1
                    problems.append("%s:%d: says %s where grader/core/limits.h's %s is %g" %
                                    (document, line, stated, meaning, want))


def check_sources(root, problems):
    for folder, _, files in os.walk(os.path.join(root, "grader")):
        for name in files:
            if not name.endswith(".c"):
                continue
            path = os.path.join(folder, name)
            for number, line in enumerate(open(path, errors="replace"), 1):
                code = line.split("//")[0].split("/*")[0]
                for pattern, group in SETTINGS:
                    match = pattern.search(code)
                    if match and sets_literal(match.group(group)):
                        problems.append("%s:%d: sets a limit with a number (%s): name it in grader/core/limits.h" %
                                        (os.path.relpath(path, root), number, match.group(0).strip()))


def self_test():
    assert evaluate("(512 * MIB)", {"MIB": 1 << 20}) == 512 << 20
    assert evaluate("((size_t)2 << 30)", {}) == 2 << 30
    assert stated_value("10,000") == 10000 and stated_value("2 GiB") == 2 << 30 and stated_value("0.6 s") == 0.6
    problems = []
    for pattern, group in SETTINGS:
        for line in ["    spec.limits.cpuSeconds = 5;", "    setLimit(RLIMIT_CORE, 0);", "#define RUN_SECONDS 30.0"]:
            match = pattern.search(line)
            if match and sets_literal(match.group(group)):
                problems.append(line)
    assert len(problems) == 3, problems
    for line in ["    spec.limits.cpuSeconds = PROBE_CPU_SECONDS;", "    setLimit(RLIMIT_CPU, UNPACK_SECONDS);",
                 "    setLimit(RLIMIT_FSIZE, (rlim_t)limits->fileBytes + 1);"]:
        assert not any(p.search(line) and sets_literal(p.search(line).group(g)) for p, g in SETTINGS), line
    assert sets_literal("(size_t)512 << 20") and sets_literal("2 * MIB") and not sets_literal("limits->fileBytes + 1")
    print("self-test passed")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    problems = []
    names = read_header(HEADER, problems)
    names.update(kit_counts(KIT_API))
    check_documents(names, ROOT, problems)
    check_sources(ROOT, problems)
    for problem in problems:
        print(problem)
    if not problems:
        print("ok: %d limits in grader/core/limits.h; the documents' %d statements of them agree, and no .c "
              "file sets a limit with a number" % (len([n for n in names if n in open(HEADER).read() and not n.endswith("IB")]), len(CLAIMS)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""check_drift.py - the skeleton's and the reference's student files must not drift apart.

For each of linalg.c player.c raycaster.c renderer.c, skeleton/FILE and
reference/FILE must be identical except for
  (a) the bodies of the student functions: from the "{" line after the
      signature to the matching "}" at column 0, and
  (b) top-level static helper functions that only the reference has, with the
      comment block right above them (and the blank line that separates them).
Everything else (the file comment, the includes, each function's comment and
signature, the order of the functions) must be the same, so that the comments
students read are the ones the reference was written against.

It also checks that every student function of the contract is defined in both files, once, not static, with exactly its
signature (whitespace aside); that the file defines no other function with
external linkage; that the header named for the file declares it with the same
signature; that every skeleton body holds a TODO and no reference body does,
and that every reference body differs from the skeleton's stub. The list of
student functions is the kit's own, skeleton/tools/kit_api.def (the grader's
tables are made from it too).

Usage: check_drift.py [--root DIR]
Prints "ok ..." or "FAIL ..." (with a unified diff for drift) per check.
Exits 0 when all pass, 1 otherwise, 2 on a usage error. Standard library only.
"""
import difflib
import os
import re
import sys

# The kit's one list of functions: PART1_FUNCTION(id, name, FILE, STAGE, call, returns, (parameters)) lines.
API_ENTRY = re.compile(r"^PART[12]_FUNCTION\(\s*\w+\s*,\s*(\w+)\s*,\s*(\w+)\s*,\s*\w+\s*,\s*\w+\s*,\s*([^,]+?)\s*,\s*(\(.*\))\)\s*$")


def student_functions(root):
    """{file name: [signature, ...]} from ROOT/skeleton/tools/kit_api.def, in its order."""
    path = os.path.join(root, "skeleton", "tools", "kit_api.def")
    functions = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            found = API_ENTRY.match(line.strip())
            if found:
                name, file, returns, parameters = found.groups()
                functions.setdefault(file.lower() + ".c", []).append(normalize("%s %s%s" % (returns, name, parameters)))
    if not functions:
        raise SystemExit("%s: no PART1_FUNCTION or PART2_FUNCTION entries" % path)
    return functions


NAME = re.compile(r"([A-Za-z_]\w*)\s*\(")


def normalize(text):
    return " ".join(text.split())


def function_name(signature):
    found = NAME.search(signature)
    return found.group(1) if found else None


class Function:
    """A top-level function definition: lines [first, end) of the file."""

    def __init__(self, signature, first, open_line, close_line):
        self.signature = signature          # whitespace-normalised, without the body
        self.name = function_name(signature)
        self.static = signature.startswith("static ")
        self.first = first                  # the signature's first line
        self.open_line = open_line          # the "{" line
        self.close_line = close_line        # the "}" line at column 0
        self.comment_first = first          # the comment block above it, if any


class ParseError(Exception):
    pass


def parse(lines, path):
    """The top-level function definitions of a C file written in the kit's style:
    the signature at column 0 (continuation lines indented), "{" alone on the
    next line, the body indented, and "}" at column 0 to end it."""
    functions = []
    i = 0
    while i < len(lines):
        if lines[i].rstrip() != "{":
            i += 1
            continue
        first = i - 1
        while first > 0 and lines[first][:1] in (" ", "\t") and lines[first].strip():
            first -= 1
        if first < 0 or not lines[first][:1].strip() or "(" not in "".join(lines[first:i]):
            raise ParseError("%s:%d: a '{' at column 0 with no signature above it" % (path, i + 1))
        close = i + 1
        while close < len(lines) and lines[close].rstrip() != "}":
            close += 1
        if close == len(lines):
            raise ParseError("%s:%d: the body that starts here has no '}' at column 0" % (path, i + 1))
        function = Function(normalize(" ".join(lines[first:i])), first, i, close)
        if function.name is None:
            raise ParseError("%s:%d: cannot find the function's name in %r"
                             % (path, first + 1, function.signature))
        # The comment block right above: /* ... */ ending on the line before the signature.
        above = first - 1
        if above >= 0 and lines[above].rstrip().endswith("*/"):
            while above >= 0 and not lines[above].lstrip().startswith("/*"):
                above -= 1
            if above >= 0:
                function.comment_first = above
        functions.append(function)
        i = close + 1
    return functions


def read_lines(path):
    with open(path, encoding="utf-8") as f:
        return f.read().split("\n")


def canonical(lines, functions, student_names, drop_statics):
    """The file with each student function's body replaced by a marker and the
    static helpers named in drop_statics removed, comment and one blank line too."""
    out = []
    i = 0
    by_start = {}
    for function in functions:
        if function.static and function.name in drop_statics:
            by_start[function.comment_first] = ("drop", function)
        elif function.name in student_names:
            by_start[function.open_line] = ("body", function)
    while i < len(lines):
        if i in by_start:
            kind, function = by_start[i]
            if kind == "drop":
                i = function.close_line + 1
                if i < len(lines) and not lines[i].strip():
                    i += 1  # the blank line after the helper
                continue
            out.append("{")
            out.append("    ... the body of %s ..." % function.name)
            out.append("}")
            i = function.close_line + 1
            continue
        out.append(lines[i])
        i += 1
    return out


def body(lines, function):
    return "\n".join(lines[function.open_line + 1:function.close_line])


def header_declarations(path):
    """The header's text without comments, whitespace normalised."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return normalize(text)


class Report:
    def __init__(self):
        self.failures = 0

    def ok(self, message):
        print("ok %s" % message)

    def fail(self, message, detail=None):
        print("FAIL %s" % message)
        if detail:
            for line in detail.rstrip("\n").split("\n"):
                print("    %s" % line)
        self.failures += 1


def check_file(root, filename, signatures, report):
    expected = {function_name(s): s for s in signatures}
    paths = {kind: os.path.join(root, kind, filename) for kind in ("skeleton", "reference")}
    lines, functions = {}, {}
    for kind, path in paths.items():
        try:
            lines[kind] = read_lines(path)
            functions[kind] = parse(lines[kind], os.path.relpath(path, root))
        except (OSError, ParseError) as error:
            report.fail("%s/%s: %s" % (kind, filename, error))
            return

    # Every student function: present once, not static, exactly its signature.
    for kind in ("skeleton", "reference"):
        where = "%s/%s" % (kind, filename)
        defined = {}
        for function in functions[kind]:
            defined.setdefault(function.name, []).append(function)
        problems = []
        for name, signature in expected.items():
            found = defined.get(name, [])
            if not found:
                problems.append("%s is not defined" % name)
            elif len(found) > 1:
                problems.append("%s is defined %d times" % (name, len(found)))
            elif found[0].static:
                problems.append("%s is static; it must have external linkage" % name)
            elif found[0].signature != signature:
                problems.append("%s has the signature\n    %s\n  the contract's is\n    %s"
                                % (name, found[0].signature, signature))
        for function in functions[kind]:
            if not function.static and function.name not in expected:
                problems.append("%s defines %s with external linkage; only the student functions may"
                                % (where, function.name))
        if problems:
            report.fail("%s: the student functions" % where, "\n".join(problems))
        else:
            report.ok("%s: all %d student functions, each once, with exactly the contract's signature"
                      % (where, len(expected)))

    # The bodies: a TODO in every skeleton stub, none in the reference, and a real difference.
    skeleton_functions = {f.name: f for f in functions["skeleton"]}
    reference_functions = {f.name: f for f in functions["reference"]}
    problems = []
    for name in expected:
        if name not in skeleton_functions or name not in reference_functions:
            continue
        stub = body(lines["skeleton"], skeleton_functions[name])
        solution = body(lines["reference"], reference_functions[name])
        if "TODO" not in stub:
            problems.append("skeleton/%s: the body of %s holds no TODO" % (filename, name))
        if "TODO" in solution:
            problems.append("reference/%s: the body of %s still holds a TODO" % (filename, name))
        if normalize(stub) == normalize(solution):
            problems.append("%s: the reference's body of %s is the skeleton's stub" % (filename, name))
    if problems:
        report.fail("%s: the bodies" % filename, "\n".join(problems))
    else:
        report.ok("%s: every skeleton stub holds a TODO; every reference body is a solution without one"
                  % filename)

    # The header named for the file declares each function with the same signature.
    header = os.path.join(root, "skeleton", filename[:-2] + ".h")
    try:
        declarations = header_declarations(header)
    except OSError as error:
        report.fail("skeleton/%s: %s" % (os.path.basename(header), error.strerror))
    else:
        missing = [s for s in expected.values() if s + ";" not in declarations]
        if missing:
            report.fail("skeleton/%s does not declare, exactly:" % os.path.basename(header), "\n".join(missing))
        else:
            report.ok("skeleton/%s declares all %d with the same signatures"
                      % (os.path.basename(header), len(expected)))

    # Drift: identical outside the student bodies and the reference's own static helpers.
    skeleton_names = set(skeleton_functions)
    helpers = {f.name for f in functions["reference"] if f.static and f.name not in skeleton_names}
    left = canonical(lines["skeleton"], functions["skeleton"], expected, set())
    right = canonical(lines["reference"], functions["reference"], expected, helpers)
    if left != right:
        diff = difflib.unified_diff(left, right, "skeleton/%s" % filename, "reference/%s" % filename,
                                    lineterm="", n=2)
        report.fail("skeleton/%s and reference/%s differ outside the student functions' bodies%s"
                    % (filename, filename,
                       " and the reference's static helpers (%s)" % ", ".join(sorted(helpers))
                       if helpers else ""),
                    "\n".join(diff))
    else:
        report.ok("skeleton/%s and reference/%s are identical outside the %d bodies%s"
                  % (filename, filename, len(expected),
                     " and the reference's static helpers %s" % ", ".join(sorted(helpers)) if helpers else ""))


def main(argv):
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir))
    args = argv[1:]
    while args:
        if args[0] == "--root" and len(args) >= 2:
            root = args[1]
            args = args[2:]
        else:
            print("usage: check_drift.py [--root DIR]", file=sys.stderr)
            return 2
    report = Report()
    functions = student_functions(root)
    for filename, signatures in functions.items():
        check_file(root, filename, signatures, report)
    if report.failures:
        print("%d check(s) failed" % report.failures)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

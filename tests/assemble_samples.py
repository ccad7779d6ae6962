#!/usr/bin/env python3
"""Assembles the sample submissions from what each one changes in the reference (or in another sample).

usage: assemble_samples.py SAMPLES_DIR OUT_DIR [--reference DIR]
       assemble_samples.py --self-test

Every folder of SAMPLES_DIR with an EXPECT file is a sample. It keeps only
what differs from the file it starts from, its base file: reference/NAME.c,
or, when EXPECT says `based-on SAMPLE`, that sample's assembled NAME.c (that
sample is assembled first; tests/submissions/README.md says why and how).
This writes OUT_DIR/NAME/ with its EXPECT and its student files, each
student file (linalg.c, player.c, raycaster.c, renderer.c) made so:

  NAME.c          the sample's own file, copied as it is (bytes, or the
                  symbolic link, made to point at the same file);
  NAME.changes.c  the base file with the functions this file holds in
                  place of the base file's (see CHANGES below);
  neither         the base file (none when the base sample has none),
                  unless EXPECT says `missing NAME.c`;

and then padded as EXPECT's `pad NAME.c BYTES` says. The EXPECT grammar is
tests/check_expectations.py's.

CHANGES. A NAME.changes.c file is read as C at file scope (comments, strings
and character literals skipped), item by item:
  - a function definition that is not static replaces the base file's
    function of that name, which must exist (a misspelt name fails loudly);
    a static one replaces the function of that name when there is one, and
    is added when there is none;
  - the comment directly above a function (no blank line between) replaces
    the base file's comment above it; with none, the base file's stays (the
    comment directly above anything added goes with it);
  - #include lines go after the base file's last #include (unless it has
    the same line already);
  - anything else (declarations, variables, other preprocessor lines) is
    added, and so are new static functions: each goes just before the
    replaced function that follows it in NAME.changes.c, or at the end of the
    file when none follows;
  - a comment that is not directly above a function (the file's own header)
    is left out.
Nothing can be taken out or moved: a sample that drops an #include or a
function of its base file, or puts a declaration above the globals, keeps
that file whole as NAME.c.

Refused, with FILE:LINE and exit status 1: a sample file that is a
byte-identical copy of its base file or of the reference's, a changes file
that changes nothing or holds a function exactly as the base file has it, a
function replaced twice, both NAME.c and NAME.changes.c, a file both present
and missing, a changes file for a file the base sample lacks, any other file
whose name ends in .c, C the scanner cannot follow (an unterminated comment,
unbalanced braces), and a `based-on` that names no sample, goes round in a
loop or names a sample that could not be assembled.

OUT_DIR is replaced as a whole (so that a renamed or removed sample leaves
nothing behind), and only when it is a folder this tool made (it holds the
file .assembled, listing the samples) or does not exist. Exit status 0 when
every sample was assembled, 1 when one was wrong (nothing is replaced then),
2 for a usage error.
"""

import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_expectations  # noqa: E402  (tests/check_expectations.py: the EXPECT grammar)

STUDENT_FILES = check_expectations.STUDENT_FILES
CHANGES_SUFFIX = ".changes.c"
MARKER = ".assembled"
PADDING_LINE = "/* padding padding padding padding padding padding padding padding */\n"
DEFAULT_REFERENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "reference")

# Words whose parenthesised argument is not a declarator (so never a function's name).
NOT_NAMES = {"__attribute__", "__attribute", "__asm__", "__asm", "asm", "__declspec", "__extension__",
             "_Alignas", "alignas", "__typeof__", "typeof", "sizeof", "_Static_assert"}


class SampleError(Exception):
    """A sample that cannot be assembled; the text is FILE:LINE: message."""


# --- A small scanner of C at file scope -------------------------------------------

class Item:
    """One top-level piece of a C file: a comment, a preprocessor line, a
    declaration (ending in ';') or a function definition (ending in '}')."""

    def __init__(self, kind, start, end, line, name=None, is_static=False):
        self.kind = kind          # "comment", "directive", "declaration" or "definition"
        self.start = start        # offsets into the text: text[start:end] is the item
        self.end = end
        self.line = line          # line of its start, from 1
        self.name = name          # a declaration's or definition's declarator name, or None
        self.is_static = is_static
        self.comment_start = start  # where the comments directly above it start (declarations, definitions)


def identifier_start(c):
    return c.isalpha() or c == "_"


def identifier_part(c):
    return c.isalnum() or c == "_"


class Scanner:
    def __init__(self, text, where):
        self.text = text
        self.where = where

    def line_of(self, at):
        return self.text.count("\n", 0, at) + 1

    def fail(self, at, message):
        raise SampleError(f"{self.where}:{self.line_of(at)}: {message}")

    def skip_comment(self, at):
        """Takes the offset of '/*' or '//'; returns the offset after the comment."""
        text = self.text
        if text.startswith("//", at):
            end = text.find("\n", at)
            return len(text) if end < 0 else end
        end = text.find("*/", at + 2)
        if end < 0:
            self.fail(at, "a comment that never ends")
        return end + 2

    def skip_quoted(self, at):
        """Takes the offset of a quote; returns the offset after the literal."""
        text, quote = self.text, self.text[at]
        at += 1
        while at < len(text) and text[at] != quote:
            if text[at] == "\n":
                self.fail(at, "a string or character literal that never ends")
            at += 2 if text[at] == "\\" else 1
        if at >= len(text):
            self.fail(at, "a string or character literal that never ends")
        return at + 1

    def skip_directive(self, at):
        """Takes the offset of '#'; returns the offset of the end of its line (continuations included)."""
        text = self.text
        while at < len(text) and text[at] != "\n":
            if text[at] == "\\" and text.startswith("\n", at + 1):
                at += 2
            elif text.startswith("/*", at):
                at = self.skip_comment(at)
            else:
                at += 1
        return at

    def skip_group(self, at):
        """Takes the offset of '(', '[' or '{'; returns the offset after its partner."""
        text = self.text
        closing = {"(": ")", "[": "]", "{": "}"}
        stack = [closing[text[at]]]
        start = at
        at += 1
        while stack:
            if at >= len(text):
                self.fail(start, f"'{text[start]}' is never closed")
            c = text[at]
            if text.startswith("/*", at) or text.startswith("//", at):
                at = self.skip_comment(at)
            elif c in "\"'":
                at = self.skip_quoted(at)
            elif c == "#" and self.at_line_start(at):
                at = self.skip_directive(at)
            elif c in closing:
                stack.append(closing[c])
                at += 1
            elif c in ")]}":
                if c != stack[-1]:
                    self.fail(at, f"'{c}' where '{stack[-1]}' was expected")
                stack.pop()
                at += 1
            else:
                at += 1
        return at

    def at_line_start(self, at):
        line_start = self.text.rfind("\n", 0, at) + 1
        return self.text[line_start:at].strip() == ""

    def next_significant(self, at):
        """Returns the offset of the next character that is not blank or in a comment."""
        text = self.text
        while at < len(text):
            if text[at].isspace():
                at += 1
            elif text.startswith("/*", at) or text.startswith("//", at):
                at = self.skip_comment(at)
            else:
                break
        return at

    def declaration(self, at):
        """Reads one declaration or definition from at; returns its Item."""
        text = self.text
        start = at
        name = None
        is_static = False
        is_function = False
        last_word = None
        while True:
            at = self.next_significant(at)
            if at >= len(text):
                self.fail(start, "a declaration that never ends (no ';' or body)")
            c = text[at]
            if identifier_start(c):
                end = at
                while end < len(text) and identifier_part(text[end]):
                    end += 1
                word = text[at:end]
                at = end
                if word in NOT_NAMES:
                    after = self.next_significant(at)
                    if text.startswith("(", after):
                        at = self.skip_group(after)
                    continue
                if word == "static" and name is None:
                    is_static = True
                last_word = word
                continue
            if c in "\"'":
                at = self.skip_quoted(at)
                last_word = None
                continue
            if c == "(":
                inner = self.next_significant(at + 1)
                if name is None and last_word is not None and not text.startswith("*", inner):
                    name, is_function = last_word, True
                    at = self.skip_group(at)
                elif name is None:
                    at += 1  # a declarator in parentheses, as in (*name)(...): read into it
                else:
                    at = self.skip_group(at)
                last_word = None
                continue
            if c == ")":
                at += 1
                last_word = None if name is not None else last_word
                continue
            if c in "=[,;" and name is None and last_word is not None:
                name = last_word
            if c == "[":
                at = self.skip_group(at)  # an array's size, as in rays[VIEWPLANE_LENGTH]
                last_word = None
                continue
            if c == ";":
                return Item("declaration", start, at + 1, self.line_of(start), name, is_static)
            if c == "{":
                end = self.skip_group(at)
                if is_function:
                    return Item("definition", start, end, self.line_of(start), name, is_static)
                at = end  # a struct's or an initializer's braces: the declaration goes on
                last_word = None
                continue
            if c in "}])":
                self.fail(at, f"an unexpected '{c}' at file scope")
            at += 1
            if c != "*":
                last_word = None

    def items(self):
        """Returns the file's top-level items, in order."""
        text = self.text
        found = []
        at = 0
        while True:
            at_before = at
            while at < len(text) and text[at].isspace():
                at += 1
            if at >= len(text):
                break
            if text.startswith("/*", at) or text.startswith("//", at):
                end = self.skip_comment(at)
                found.append(Item("comment", at, end, self.line_of(at)))
            elif text[at] == "#" and self.at_line_start(at):
                end = self.skip_directive(at)
                found.append(Item("directive", at, end, self.line_of(at)))
            elif text[at] in "}])":
                self.fail(at, f"an unexpected '{text[at]}' at file scope")
            else:
                item = self.declaration(at)
                # A comment that starts on the line where the item ends is the item's.
                after = item.end
                while after < len(text) and text[after] in " \t":
                    after += 1
                if text.startswith("/*", after) or text.startswith("//", after):
                    item.end = self.skip_comment(after)
                found.append(item)
            at = found[-1].end
            assert at > at_before
        # The comments directly above a declaration or definition (no blank line between) belong to it.
        for index, item in enumerate(found):
            if item.kind not in ("declaration", "definition"):
                continue
            above = index - 1
            while (above >= 0 and found[above].kind == "comment"
                   and text.count("\n", found[above].end, found[above + 1].start) <= 1
                   and not text[found[above].end:found[above + 1].start].strip()):
                item.comment_start = found[above].start
                above -= 1
        return found


def scan(text, where):
    return Scanner(text, where).items()


# --- Applying a changes file ------------------------------------------------------

def apply_changes(base, changes, base_where, changes_where):
    """Takes the texts of the file the sample starts from (reference/NAME.c, or its base sample's NAME.c)
    and of NAME.changes.c; returns the assembled text."""
    base_items = scan(base, base_where)
    change_items = scan(changes, changes_where)
    functions = {}
    for item in base_items:
        if item.kind == "definition":
            functions.setdefault(item.name, item)
    includes = []
    edits = []    # (start, end, text): base[start:end] becomes text
    waiting = []  # the texts of added items not yet placed
    replaced = {}
    for item in change_items:
        body = changes[item.start:item.end]
        with_comment = changes[item.comment_start:item.end]
        if item.kind == "comment":
            continue  # directly above a definition (taken with it), or the file's own comment (left out)
        if item.kind == "directive":
            (includes if is_include(body) else waiting).append(body)
            continue
        if item.kind == "declaration":
            waiting.append(with_comment)
            continue
        original = functions.get(item.name)
        if original is None:
            if not item.is_static:
                raise SampleError(f"{changes_where}:{item.line}: {item.name} is not a function of "
                                  f"{base_where} (a function it lacks must be static: "
                                  "is the name misspelt?)")
            waiting.append(with_comment)
            continue
        if item.name in replaced:
            raise SampleError(f"{changes_where}:{item.line}: {item.name} is replaced twice (first on line "
                              f"{replaced[item.name]})")
        replaced[item.name] = item.line
        if body == base[original.start:original.end]:
            raise SampleError(f"{changes_where}:{item.line}: {item.name} is exactly as "
                              f"{base_where} has it: leave it out")
        if item.comment_start == item.start:
            with_comment = base[original.comment_start:original.start] + body
        added = "".join(text + "\n\n" for text in waiting)
        waiting = []
        edits.append((original.comment_start, original.end, added + with_comment))
    if waiting:
        kept = len(base.rstrip("\n"))
        edits.append((kept, len(base), "\n\n" + "\n\n".join(waiting) + "\n"))
    present = {base[item.start:item.end] for item in base_items if item.kind == "directive"}
    new_includes = "".join(line + "\n" for line in includes if line not in present)
    if new_includes:
        base_includes = [item for item in base_items
                         if item.kind == "directive" and is_include(base[item.start:item.end])]
        at = base_includes[-1].end + 1 if base_includes else 0
        edits.append((at, at, new_includes))
    assembled = base
    # From the end backwards, so that each edit's offsets still hold; an insertion at
    # the start of a replaced span sorts after it, and so lands before it.
    for start, end, text in sorted(edits, reverse=True):
        assembled = assembled[:start] + text + assembled[end:]
    if assembled == base:
        raise SampleError(f"{changes_where}:1: it changes nothing in {base_where}")
    return assembled


def is_include(directive):
    return directive[1:].lstrip().startswith("include")


# --- Assembling the samples -------------------------------------------------------

def read_bytes(path):
    with open(path, "rb") as handle:
        return handle.read()


def read_text(path):
    try:
        return read_bytes(path).decode("utf-8")
    except UnicodeDecodeError as error:
        raise SampleError(f"{path}:1: not UTF-8 text ({error.reason})") from None


def read_expect(sample_dir):
    """Takes a sample's folder; returns its parsed EXPECT; raises SampleError."""
    expect_path = os.path.join(sample_dir, "EXPECT")
    try:
        return check_expectations.parse_expect(expect_path, read_text(expect_path))
    except check_expectations.ExpectError as error:
        raise SampleError(str(error)) from None


def assemble_sample(sample_dir, expect, out_dir, reference_dir, base_dir=None, base_shown=None):
    """Takes a sample's folder and parsed EXPECT, and base_dir, the assembled folder of the sample it is
    based on (None: it starts from reference_dir), named base_shown in messages (where it will be once
    every sample is assembled); writes out_dir (which must not exist); raises SampleError."""
    expect_path = os.path.join(sample_dir, "EXPECT")
    entries = sorted(os.listdir(sample_dir))
    known = set(STUDENT_FILES) | {name[:-2] + CHANGES_SUFFIX for name in STUDENT_FILES}
    for entry in entries:
        if entry.endswith(".c") and entry not in known:
            raise SampleError(f"{os.path.join(sample_dir, entry)}:1: not a student file "
                              f"({', '.join(STUDENT_FILES)}) nor a changes file (NAME{CHANGES_SUFFIX})")
    start_dir = base_dir or reference_dir
    comes_from = f"its base, {os.path.basename(base_dir)}" if base_dir else "the reference"
    os.mkdir(out_dir)
    shutil.copyfile(expect_path, os.path.join(out_dir, "EXPECT"))
    for name in STUDENT_FILES:
        own = os.path.join(sample_dir, name)
        changes = os.path.join(sample_dir, name[:-2] + CHANGES_SUFFIX)
        start = os.path.join(start_dir, name)
        start_shown = os.path.join(base_shown, name) if base_dir else start
        target = os.path.join(out_dir, name)
        has_own, has_changes = os.path.lexists(own), os.path.lexists(changes)
        if has_own and has_changes:
            raise SampleError(f"{changes}:1: {name} is there as well: keep one of them")
        if name in expect["missing"]:
            if has_own or has_changes:
                raise SampleError(f"{expect_path}: {name} is missing, yet the sample has "
                                  f"{os.path.basename(own if has_own else changes)}")
            continue
        if has_own and os.path.islink(own):
            pointed = os.path.normpath(os.path.join(sample_dir, os.readlink(own)))
            os.symlink(os.path.relpath(pointed, out_dir), target)
            continue
        if has_own:
            data = read_bytes(own)
            # Never a copy of what it starts from, nor (when that is a base sample) of the reference.
            reference = os.path.join(reference_dir, name)
            for copied, shown in dict.fromkeys(((start, start_shown), (reference, reference))):
                if os.path.isfile(copied) and data == read_bytes(copied):
                    raise SampleError(f"{own}:1: a byte-identical copy of {shown}: leave it out "
                                      f"(a student file the sample lacks comes from {comes_from})")
        elif not os.path.lexists(start):
            if has_changes:
                raise SampleError(f"{changes}:1: {comes_from} has no {name} to change (its EXPECT says "
                                  f"missing {name})")
            continue  # missing in the base sample, so missing here too
        elif has_changes:
            data = apply_changes(read_text(start), read_text(changes), start_shown, changes).encode("utf-8")
        elif os.path.islink(start):
            # The base's link points from a sibling folder, so the same link text points at the same file here.
            os.symlink(os.readlink(start), target)
            continue
        else:
            data = read_bytes(start)
        if name in expect["pad"]:
            lines = max(0, -(-(expect["pad"][name] - len(data)) // len(PADDING_LINE)))
            data += (PADDING_LINE * lines).encode("ascii")
        with open(target, "wb") as handle:
            handle.write(data)


def samples_in(samples_dir):
    return sorted(entry for entry in os.listdir(samples_dir)
                  if os.path.isfile(os.path.join(samples_dir, entry, "EXPECT")))


def assemble_into(samples_dir, names, fresh, out_dir, reference_dir):
    """Assembles every sample of names into the folder fresh (which becomes out_dir), each sample's base
    (based-on) before it; returns the list of problems (empty on success)."""
    problems = []
    assembled = {}  # name: whether it was assembled

    def assemble_after_base(name, chain):
        """Takes a sample's name and the samples based on it that wait for it (chain, name last); returns
        whether it was assembled."""
        if name in assembled:
            return assembled[name]
        sample_dir = os.path.join(samples_dir, name)
        try:
            expect = read_expect(sample_dir)
            base_dir = base_shown = None
            if expect["based_on"] is not None:
                base, line = expect["based_on"]
                where = f"{os.path.join(sample_dir, 'EXPECT')}:{line}"
                if base not in names:
                    raise SampleError(f"{where}: based-on {base}: no such sample in {samples_dir}")
                if base in chain:
                    loop = " -> ".join(chain[chain.index(base):] + [base])
                    raise SampleError(f"{where}: based-on goes round in a loop: {loop}")
                if not assemble_after_base(base, chain + [base]):
                    raise SampleError(f"{where}: based-on {base}, which could not be assembled")
                base_dir, base_shown = os.path.join(fresh, base), os.path.join(out_dir, base)
            assemble_sample(sample_dir, expect, os.path.join(fresh, name), reference_dir, base_dir, base_shown)
            assembled[name] = True
        except SampleError as error:
            problems.append(str(error))
            assembled[name] = False
        except OSError as error:
            problems.append(f"{sample_dir}: {error}")
            assembled[name] = False
        return assembled[name]

    for name in names:
        assemble_after_base(name, [name])
    return problems


def assemble_all(samples_dir, out_dir, reference_dir):
    """Replaces out_dir with every sample assembled; returns the list of problems (empty on success)."""
    out_dir = os.path.normpath(out_dir)
    if os.path.lexists(out_dir) and not os.path.isfile(os.path.join(out_dir, MARKER)):
        return [f"{out_dir} exists and was not made by assemble_samples.py (no {MARKER} in it): not replaced"]
    names = samples_in(samples_dir)
    if not names:
        return [f"{samples_dir}: no sample folders (folders with an EXPECT file)"]
    parent = os.path.dirname(os.path.abspath(out_dir))
    os.makedirs(parent, exist_ok=True)
    fresh = tempfile.mkdtemp(prefix=os.path.basename(out_dir) + ".partial-", dir=parent)
    try:
        problems = assemble_into(samples_dir, names, fresh, out_dir, reference_dir)
        if problems:
            return problems
        with open(os.path.join(fresh, MARKER), "w", encoding="utf-8") as handle:
            handle.write("".join(name + "\n" for name in names))
        old = None
        if os.path.lexists(out_dir):
            old = tempfile.mkdtemp(prefix=os.path.basename(out_dir) + ".old-", dir=parent)
            os.rename(out_dir, os.path.join(old, "samples"))
        os.rename(fresh, out_dir)
        fresh = None
        if old:
            shutil.rmtree(old)
        return []
    finally:
        if fresh:
            shutil.rmtree(fresh, ignore_errors=True)


# --- Self-test ------------------------------------------------------------------------

SELF_TEST_REFERENCE = """/*
 * r.c - a reference file.
 */
#include "linalg.h"

/* first: says what first does. */
int first(int x)
{
    return x + 1; /* } in a comment */
}

static int helper(int x)
{
    return x * 2;
}

/*
 * second - the doc comment.
 */
const char *second(void)
{
    return "{ a brace in a string";
}
"""


def self_test():
    cases = [
        # (what, changes text, text the result must contain, text it must not contain, error text or None)
        ("a function is replaced and its comment kept",
         "/* the sample's own header, left out */\n\nint first(int x)\n{\n    return x - 1;\n}\n",
         ["/* first: says what first does. */\nint first(int x)\n{\n    return x - 1;\n}", "helper(int x)"],
         ["return x + 1", "left out"], None),
        ("a comment directly above replaces the reference's",
         "/* first, wrong. */\nint first(int x)\n{\n    return 0;\n}\n",
         ["/* first, wrong. */\nint first(int x)\n{\n    return 0;\n}"], ["says what first does"], None),
        ("strings and comments with braces do not confuse the scanner",
         "const char *second(void)\n{\n    return \"}\"; // }\n}\n",
         [" * second - the doc comment.\n */\nconst char *second(void)\n{\n    return \"}\"; // }\n}"],
         ["a brace in a string"], None),
        ("a static helper the reference has is replaced",
         "static int helper(int x)\n{\n    return x * 3;\n}\n", ["return x * 3"], ["return x * 2"], None),
        ("a new static helper goes before the next replaced function; an include after the last",
         "#include <stdio.h>\nstatic int extra(void)\n{\n    return 7;\n}\n\n"
         "const char *second(void)\n{\n    printf(\"%d\", extra());\n    return \"\";\n}\n",
         ["#include \"linalg.h\"\n#include <stdio.h>\n",
          "static int extra(void)\n{\n    return 7;\n}\n\n/*\n * second - the doc comment.\n */\nconst char *second"],
         [], None),
        ("declarations with nothing after them go at the end",
         "__attribute__((constructor)) static void early(void)\n{\n}\nextern int counter;\n",
         ["}\n\n__attribute__((constructor)) static void early(void)\n{\n}\n\nextern int counter;\n"], [], None),
        ("an array at file scope is one declaration", "Ray rays[VIEWPLANE_LENGTH];\nint grid[2][3] = {{0}};\n",
         ["}\n\nRay rays[VIEWPLANE_LENGTH];\n\nint grid[2][3] = {{0}};\n"], [], None),
        ("a comment on an added line's own line goes with it", "extern int counter; /* never defined */\n",
         ["extern int counter; /* never defined */\n"], [], None),
        ("a misspelt function fails loudly", "int frist(int x)\n{\n    return x;\n}\n", [], [],
         "frist is not a function of"),
        ("a function exactly as the reference's is refused",
         "static int helper(int x)\n{\n    return x * 2;\n}\n", [], [], "is exactly as r.c has it"),
        ("a function replaced twice", "int first(int x)\n{\n    return 1;\n}\nint first(int x)\n{\n    return 2;\n}\n",
         [], [], "replaced twice"),
        ("a changes file that changes nothing", "/* only a comment */\n", [], [], "changes nothing"),
        ("an unterminated comment", "int first(int x)\n{\n    return 1; /* oops\n}\n", [], [], "never ends"),
        ("unbalanced braces", "int first(int x)\n{\n    return 1;\n", [], [], "is never closed"),
    ]
    failures = 0
    for what, changes, wanted, unwanted, error in cases:
        try:
            result = apply_changes(SELF_TEST_REFERENCE, changes, "r.c", "r.changes.c")
            problem = f"no error, wanted one containing {error!r}" if error else None
            for text in wanted:
                if text not in result and not problem:
                    problem = f"the result lacks {text!r}:\n{result}"
            for text in unwanted:
                if text in result and not problem:
                    problem = f"the result still holds {text!r}:\n{result}"
        except SampleError as raised:
            problem = None if error and error in str(raised) else f"error {raised}"
        if problem:
            failures += 1
            print(f"self-test FAILED: {what}: {problem}")
    # Whole samples: missing, pad, a copy of the reference refused, the output folder replaced.
    expect_head = "# a sample\n" + "".join(f"{stage} full\n" for stage in check_expectations.PART_STAGES["1"])
    with tempfile.TemporaryDirectory() as scratch:
        reference_dir = os.path.join(scratch, "reference")
        os.mkdir(reference_dir)
        for name in STUDENT_FILES:
            with open(os.path.join(reference_dir, name), "w", encoding="utf-8") as handle:
                handle.write(SELF_TEST_REFERENCE)
        samples = os.path.join(scratch, "samples")

        def sample(name, files, expect_extra=""):
            folder = os.path.join(samples, name)
            os.makedirs(folder)
            with open(os.path.join(folder, "EXPECT"), "w", encoding="utf-8") as handle:
                handle.write(expect_head + expect_extra)
            for file_name, text in files.items():
                with open(os.path.join(folder, file_name), "w", encoding="utf-8") as handle:
                    handle.write(text)

        sample("good", {"player.changes.c": "int first(int x)\n{\n    return 5;\n}\n", "linalg.c": "int own;\n"},
               "missing renderer.c\npad raycaster.c 5000\n")
        out = os.path.join(scratch, "out")
        checks = []
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("a good sample assembles", not problems, problems))
        if not problems:
            made = sorted(os.listdir(os.path.join(out, "good")))
            checks.append(("its files", made == ["EXPECT", "linalg.c", "player.c", "raycaster.c"], made))
            size = os.path.getsize(os.path.join(out, "good", "raycaster.c"))
            checks.append(("pad reaches the size", 5000 <= size < 5000 + len(PADDING_LINE), size))
            checks.append(("the marker lists the samples", open(os.path.join(out, MARKER)).read() == "good\n", ""))
        sample("copy", {"linalg.c": SELF_TEST_REFERENCE})
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("a byte-identical copy is refused",
                       any("byte-identical copy" in p for p in problems), problems))
        checks.append(("a failed run leaves the old folder", os.path.isdir(os.path.join(out, "good")), ""))
        shutil.rmtree(os.path.join(samples, "copy"))
        sample("both", {"linalg.c": "int own;\n", "linalg.changes.c": "int x;\n"})
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("NAME.c and NAME.changes.c together are refused", any("keep one" in p for p in problems),
                       problems))
        shutil.rmtree(os.path.join(samples, "both"))
        sample("contradiction", {"linalg.c": "int own;\n"}, "missing linalg.c\n")
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("a present file said to be missing is refused", any("is missing" in p for p in problems),
                       problems))
        os.rename(os.path.join(samples, "contradiction"), os.path.join(samples, "renamed"))
        os.remove(os.path.join(samples, "renamed", "linalg.c"))
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("a renamed sample replaces the old folder",
                       not problems and sorted(os.listdir(out)) == [MARKER, "good", "renamed"], problems))
        # based-on: a sample named before its base starts from the base's assembled files.
        sample("z-base", {"player.changes.c": "int first(int x)\n{\n    return 5;\n}\n", "linalg.c": "int own;\n"},
               "missing renderer.c\n")
        sample("a-derived", {"player.changes.c": "const char *second(void)\n{\n    return \"derived\";\n}\n"},
               "based-on z-base\nmissing raycaster.c\n")
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("a sample based on another assembles", not problems, problems))
        if not problems:
            derived = os.path.join(out, "a-derived")
            made = sorted(os.listdir(derived))
            checks.append(("its files: the base's, less its own missing and the base's missing",
                           made == ["EXPECT", "linalg.c", "player.c"], made))
            checks.append(("a file it lacks is the base's", read_text(os.path.join(derived, "linalg.c")) == "int own;\n",
                           ""))
            player = read_text(os.path.join(derived, "player.c"))
            checks.append(("its changes apply to the base's file",
                           "return 5;" in player and "return \"derived\";" in player and "a brace" not in player, player))

        def refused(name, text):
            """Takes a sample's name and part of a problem; returns whether the run refuses that sample so."""
            where = os.path.join(samples, name) + os.sep
            return any(p.startswith(where) and text in p for p in problems)

        refusals = [
            ("a copy of the base's file", "copy-of-base", {"linalg.c": "int own;\n"}, "based-on z-base\n",
             f"linalg.c:1: a byte-identical copy of {os.path.join(out, 'z-base', 'linalg.c')}: leave it out"),
            ("a function exactly as the base has it", "same-as-base",
             {"player.changes.c": "int first(int x)\n{\n    return 5;\n}\n"}, "based-on z-base\n",
             "player.changes.c:1: first is exactly as"),
            ("changes to a file the base lacks", "changes-missing",
             {"renderer.changes.c": "int first(int x)\n{\n    return 6;\n}\n"}, "based-on z-base\n",
             "renderer.changes.c:1: its base, z-base has no renderer.c to change"),
            ("an unknown base", "unknown-base", {}, "based-on nowhere\n",
             "EXPECT:8: based-on nowhere: no such sample"),
            ("a sample based on itself", "self-loop", {}, "based-on self-loop\n",
             "EXPECT:8: based-on goes round in a loop: self-loop -> self-loop"),
            # The first of a loop (by name) waits for the second, which finds the loop.
            ("a loop of two", "loop-two", {}, "based-on loop-one\n",
             "EXPECT:8: based-on goes round in a loop: loop-one -> loop-two -> loop-one"),
            ("the loop's other sample", "loop-one", {}, "based-on loop-two\n",
             "EXPECT:8: based-on loop-two, which could not be assembled"),
            ("a base that could not be assembled", "on-broken", {}, "based-on broken\n",
             "EXPECT:8: based-on broken, which could not be assembled"),
        ]
        sample("broken", {"linalg.changes.c": "int frist(void)\n{\n    return 0;\n}\n"})
        for _, name, files, extra, _ in refusals:
            sample(name, files, extra)
        problems = assemble_all(samples, out, reference_dir)
        checks.append(("the broken base is refused", refused("broken", "frist is not a function"), problems))
        for what, name, _, _, text in refusals:
            checks.append((f"{what} is refused", refused(name, text), problems))
        for name in ["broken", "z-base", "a-derived"] + [refusal[1] for refusal in refusals]:
            shutil.rmtree(os.path.join(samples, name))
        foreign = os.path.join(scratch, "foreign")
        os.mkdir(foreign)
        problems = assemble_all(samples, foreign, reference_dir)
        checks.append(("a folder this tool did not make is never replaced", any("not replaced" in p for p in problems),
                       problems))
        for what, passed, detail in checks:
            if not passed:
                failures += 1
                print(f"self-test FAILED: {what}: {detail}")
        total = len(cases) + len(checks)
    if failures:
        print(f"self-test: {failures} of {total} cases failed")
        return 1
    print(f"self-test: all {total} cases passed")
    return 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    args = list(argv)
    reference_dir = DEFAULT_REFERENCE
    if "--reference" in args:
        at = args.index("--reference")
        if at + 1 >= len(args):
            args = []
        else:
            reference_dir = args[at + 1]
            del args[at:at + 2]
    if argv in (["--help"], ["-h"]):
        print(__doc__.strip())
        return 0
    if len(args) != 2 or any(arg.startswith("--") for arg in args):
        print("usage: assemble_samples.py SAMPLES_DIR OUT_DIR [--reference DIR]\n"
              "       assemble_samples.py --self-test", file=sys.stderr)
        return 2
    samples_dir, out_dir = args
    for folder in (samples_dir, reference_dir):
        if not os.path.isdir(folder):
            print(f"assemble_samples.py: {folder}: no such folder", file=sys.stderr)
            return 2
    problems = assemble_all(samples_dir, out_dir, reference_dir)
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"assemble_samples.py: {len(problems)} problem(s); {out_dir} was left as it was", file=sys.stderr)
        return 1
    print(f"assembled {len(samples_in(samples_dir))} samples into {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

"""coderunner.py - CodeRunner and Jobe, emulated, for the quiz tests (python3 standard library only).

What it copies, and from where (the facts of CodeRunner's and Jobe's sources):
- the question: Moodle XML as CodeRunner exports it; the fields its importer reads without checking must be
  there (every testcase's testcode, stdin, expected, extra and the useasexample attribute);
- the template: Twig with autoescape off, of which this understands exactly what the bank's templates use,
  {{ NAME }}, {{ NAME.field }}, {% for X in LIST %}, {% if not loop.last %}, {% endif %}, {% endfor %}, with
  Twig's rule that the first newline after a tag is dropped; any other Twig markup is an error, so a template
  whose C holds "{{" or "{%" fails here as it would on Moodle;
- a combinator question with no stdin: the template expanded once with every test, compiled with Jobe's
  command (gcc -Wall -Werror -std=c99 -x c -o __tester__.c.exe __tester__.c -lm: any compiler output is a
  compilation error), run with Jobe's limits (CPU seconds, 400 MB, 2 MB of output; Jobe also stops a run at
  twice its CPU time in wall time, which here is WALL_SECONDS at least, so that a loaded test machine never
  turns a quick run into a time limit: an endless loop still meets the CPU limit);
  a run is a success only with empty stderr; its stdout is split with the question's testsplitterre;
- when the combined run is not a success (a crash, a time limit, anything on stderr), the fall-back: the same
  template with one test at a time, each run on its own; the first run that is not a success becomes a failed
  row and no later test runs;
- the grader: EqualityGrader after CodeRunner's clean() (each line right-trimmed, trailing blank lines
  dropped, control characters made visible, one final newline); all-or-nothing marking.
"""
import os
import re
import subprocess
import tempfile
import threading
import xml.etree.ElementTree as ElementTree

COMPILE = ["gcc", "-Wall", "-Werror", "-std=c99", "-x", "c", "-o", "__tester__.c.exe", "__tester__.c"]
MEMORY_KB = 400 * 1024
STREAM_BYTES = 2 * 1024 * 1024
DEFAULT_CPU_SECONDS = 5
WALL_SECONDS = 30
# Fields of a testcase and the attribute CodeRunner's importer reads without checking.
REQUIRED_TESTCASE_CHILDREN = ("testcode", "stdin", "expected", "extra")


class QuizError(Exception):
    """A question CodeRunner could not import or run as it stands."""


def text_of(element, tag):
    """The text of <tag><text>...</text></tag> under element ('' for an empty one); None when absent."""
    child = element.find(tag)
    if child is None:
        return None
    inner = child.find("text")
    if inner is not None:
        return inner.text or ""
    return child.text or ""


def load_bank(path):
    """Parses a Moodle XML file; returns (questions, categories): each question a dict of its fields."""
    root = ElementTree.parse(path).getroot()
    if root.tag != "quiz":
        raise QuizError("%s: the root element is <%s>, not <quiz>" % (path, root.tag))
    questions, categories, category = [], [], None
    for element in root.findall("question"):
        kind = element.get("type")
        if kind == "category":
            category = text_of(element, "category")
            categories.append(category)
            continue
        name = text_of(element, "name")
        if not name:
            raise QuizError("%s: a %s question has no name" % (path, kind))
        question = {"type": kind, "name": name, "category": category, "element": element}
        for child in element:
            if child.tag not in ("testcases", "answer"):
                question[child.tag] = text_of(element, child.tag)
        if kind == "coderunner":
            question["answer"] = text_of(element, "answer")
            question["tests"] = read_testcases(element, name)
        questions.append(question)
    return questions, categories


def read_testcases(element, name):
    holder = element.find("testcases")
    if holder is None:
        raise QuizError("%s: no <testcases>" % name)
    tests = []
    for case in holder.findall("testcase"):
        if case.get("useasexample") is None:
            raise QuizError("%s: a testcase has no useasexample attribute" % name)
        test = {"useasexample": case.get("useasexample") == "1", "display": text_of(case, "display") or "SHOW"}
        for field in REQUIRED_TESTCASE_CHILDREN:
            value = text_of(case, field)
            if value is None or case.find(field).find("text") is None:
                raise QuizError("%s: a testcase lacks <%s><text>" % (name, field))
            test[field] = value
        tests.append(test)
    return tests


# ---- Twig, the subset the bank's templates use -------------------------------------------------------

TAG = re.compile(r"\{\{\s*(.*?)\s*\}\}|\{%\s*(.*?)\s*%\}\n?|\{#", re.S)


def parse_twig(template):
    """Returns the template as a tree of ('text', s), ('var', path), ('for', name, list, body),
    ('ifnotlast', body)."""
    nodes, stack, at = [], [], 0
    current = nodes
    for match in TAG.finditer(template):
        current.append(("text", template[at:match.start()]))
        at = match.end()
        if match.group(0) == "{#":
            raise QuizError("Twig comment markup in the template")
        if match.group(1) is not None:
            if not re.fullmatch(r"[A-Za-z_]+(\.[A-Za-z_]+)?", match.group(1)):
                raise QuizError("Twig expression this emulator does not know: {{ %s }}" % match.group(1))
            current.append(("var", match.group(1)))
            continue
        tag = match.group(2)
        loop = re.fullmatch(r"for ([A-Za-z_]+) in ([A-Za-z_]+)", tag)
        if loop:
            node = ("for", loop.group(1), loop.group(2), [])
            current.append(node)
            stack.append(current)
            current = node[3]
        elif tag == "if not loop.last":
            node = ("ifnotlast", [])
            current.append(node)
            stack.append(current)
            current = node[1]
        elif tag in ("endfor", "endif") and stack:
            current = stack.pop()
        else:
            raise QuizError("Twig tag this emulator does not know (or unbalanced): {%% %s %%}" % tag)
    if stack:
        raise QuizError("an unclosed Twig tag")
    current.append(("text", template[at:]))
    return nodes


def render(nodes, context, loop=None):
    out = []
    for node in nodes:
        if node[0] == "text":
            out.append(node[1])
        elif node[0] == "var":
            parts = node[1].split(".")
            value = context[parts[0]]
            if len(parts) == 2:
                value = value[parts[1]]
            out.append(value)
        elif node[0] == "for":
            items = context[node[2]]
            for index, item in enumerate(items):
                inner = dict(context)
                inner[node[1]] = item
                out.append(render(node[3], inner, {"last": index == len(items) - 1}))
        elif node[0] == "ifnotlast":
            if loop is None:
                raise QuizError("loop.last outside a loop")
            if not loop["last"]:
                out.append(render(node[1], context, loop))
    return "".join(out)


# ---- Jobe --------------------------------------------------------------------------------------------

SUCCESS, COMPILATION_ERROR, RUNTIME_ERROR, TIME_LIMIT = "success", "compilation error", "runtime error", "time limit"
# How many programs were compiled, for the benchmark (threads add to it under a lock).
counts = {"compiles": 0}
counts_lock = threading.Lock()


def jobe_run(source, cpu_seconds, stdin=""):
    """Compiles and runs source as Jobe does; returns (outcome, stdout, detail)."""
    with tempfile.TemporaryDirectory(prefix="jobe-") as work:
        with open(os.path.join(work, "__tester__.c"), "w") as handle:
            handle.write(source)
        compiled = subprocess.run(COMPILE + ["-lm"], cwd=work, capture_output=True, text=True)
        with counts_lock:
            counts["compiles"] += 1
        if compiled.returncode != 0 or compiled.stderr or compiled.stdout:
            return COMPILATION_ERROR, "", compiled.stderr + compiled.stdout
        limits = "ulimit -t %d; ulimit -v %d; exec ./__tester__.c.exe" % (cpu_seconds, MEMORY_KB)
        if stdin and not stdin.endswith("\n"):
            stdin += "\n"
        try:
            run = subprocess.run(["sh", "-c", limits], cwd=work, input=stdin.encode(), capture_output=True,
                                 timeout=max(2 * cpu_seconds, WALL_SECONDS))
        except subprocess.TimeoutExpired:
            return TIME_LIMIT, "", "timelimit exceeded"
        stdout = run.stdout[:STREAM_BYTES].decode("utf-8", "replace")
        if run.returncode < 0 or run.returncode > 128:
            signal = -run.returncode if run.returncode < 0 else run.returncode - 128
            return (TIME_LIMIT if signal in (9, 24) else RUNTIME_ERROR), stdout, "signal %d" % signal
        if run.stderr:
            return RUNTIME_ERROR, stdout, run.stderr.decode("utf-8", "replace")
        return SUCCESS, stdout, ""


# ---- CodeRunner --------------------------------------------------------------------------------------

def clean(text):
    """CodeRunner's util::clean: rtrim every line, drop trailing blank lines, control characters made visible."""
    lines = [line.rstrip(" \t") for line in text.replace("\r\n", "\n").split("\n")]
    while lines and lines[-1] == "":
        lines.pop()
    out = "\n".join(lines)
    out = out.replace("\t", "\\t").replace("\r", "\\r")
    out = re.sub(r"[\x00-\x08\x0b-\x1f\x7f]", lambda m: "\\x%02x" % ord(m.group(0)), out)
    return out + "\n"


def splitter(question):
    """The question's testsplitterre, a PHP regex |...|ms, as a Python pattern."""
    raw = question.get("testsplitterre") or ""
    match = re.fullmatch(r"\|(.*)\|([a-z]*)", raw, re.S)
    if not match:
        raise QuizError("%s: testsplitterre %r is not a |...| regex" % (question["name"], raw))
    flags = (re.M if "m" in match.group(2) else 0) | (re.S if "s" in match.group(2) else 0)
    return re.compile(match.group(1).replace("\\n", "\n"), flags)


def run_question(question, answer, tests=None, force_singly=False):
    """Runs answer through the question as CodeRunner does; returns a dict: passed (bool), path ('combined'
    or 'singly'), rows (one per test run: (passed, expected, got)), outcome of the last run. force_singly goes
    straight to the fall-back CodeRunner takes after a failed combined run."""
    tests = question["tests"] if tests is None else tests
    if question.get("iscombinatortemplate") != "1":
        raise QuizError("%s: not a combinator question" % question["name"])
    if any(t["stdin"] for t in tests):
        raise QuizError("%s: tests with stdin would run singly always" % question["name"])
    cpu = int(question.get("cputimelimitsecs") or DEFAULT_CPU_SECONDS)
    nodes = parse_twig(question["template"])
    source = render(nodes, {"STUDENT_ANSWER": answer, "TESTCASES": tests})
    outcome, stdout, detail = (None, "", "") if force_singly else jobe_run(source, cpu)
    if outcome == COMPILATION_ERROR:
        return {"passed": False, "path": "combined", "rows": [], "outcome": outcome, "detail": detail}
    if outcome == SUCCESS:
        pieces = splitter(question).split(stdout)
        if len(pieces) != len(tests):
            raise QuizError("%s: bad combinator: %d pieces for %d tests" % (question["name"], len(pieces), len(tests)))
        rows = [(clean(got) == clean(t["expected"]), t["expected"], got) for t, got in zip(tests, pieces)]
        return {"passed": all(r[0] for r in rows), "path": "combined", "rows": rows, "outcome": outcome}
    rows = []
    for test in tests:
        source = render(nodes, {"STUDENT_ANSWER": answer, "TESTCASES": [test]})
        outcome, stdout, detail = jobe_run(source, cpu, test["stdin"])
        if outcome != SUCCESS:
            rows.append((False, test["expected"], "***%s*** %s" % (outcome, detail)))
            break
        rows.append((clean(stdout) == clean(test["expected"]), test["expected"], stdout))
    passed = len(rows) == len(tests) and all(r[0] for r in rows)
    return {"passed": passed, "path": "singly", "rows": rows, "outcome": outcome}


# ---- The emulator's own test -------------------------------------------------------------------------

SELF_TEST_XML = """<?xml version="1.0" encoding="UTF-8"?>
<quiz>
  <question type="category"><category><text>$course$/top/T</text></category></question>
  <question type="coderunner">
    <name><text>square</text></name>
    <iscombinatortemplate>1</iscombinatortemplate>
    <cputimelimitsecs>2</cputimelimitsecs>
    <testsplitterre><![CDATA[|#<ab@17943918#@>#\\n|ms]]></testsplitterre>
    <template><![CDATA[#include <stdio.h>
#include <stdlib.h>
{{ STUDENT_ANSWER }}
int main(void)
{
{% for TEST in TESTCASES %}
    { {{ TEST.testcode }}; }
{% if not loop.last %}
    printf("%s\\n", "#<ab@17943918#@>#");
{% endif %}
{% endfor %}
    return 0;
}
]]></template>
    <answer><text>int square(int x) { return x * x; }</text></answer>
    <testcases>
      <testcase useasexample="1"><testcode><text>printf("%d\\n", square(3))</text></testcode>
        <stdin><text></text></stdin><expected><text>9</text></expected><extra><text></text></extra></testcase>
      <testcase useasexample="0"><testcode><text>printf("%d  \\n\\n", square(-4))</text></testcode>
        <stdin><text></text></stdin><expected><text>16</text></expected><extra><text></text></extra></testcase>
      <testcase useasexample="0"><testcode><text>printf("%d\\n", square(0))</text></testcode>
        <stdin><text></text></stdin><expected><text>0</text></expected><extra><text></text></extra></testcase>
    </testcases>
  </question>
</quiz>
"""


def self_test():
    """Checks the emulator on a question of its own; returns how many checks passed (raises on a failure)."""
    checks = 0
    assert clean("a \t\nb\t\n\n\n") == "a\nb\n" and clean("x\x01y\tz") == "x\\x01y\\tz\n"
    checks += 1
    for bad in ("int m[2][2] = {{1, 2}, {3, 4}};", "{% include 'x' %}", "{# note #}", "{% for T in L %}"):
        try:
            parse_twig(bad)
            raise AssertionError("Twig markup accepted: %r" % bad)
        except QuizError:
            checks += 1
    with tempfile.TemporaryDirectory() as work:
        path = os.path.join(work, "bank.xml")
        with open(path, "w") as handle:
            handle.write(SELF_TEST_XML.replace("<extra><text></text></extra>", "", 1))
        try:
            load_bank(path)
            raise AssertionError("a testcase without <extra> was accepted")
        except QuizError:
            checks += 1
        with open(path, "w") as handle:
            handle.write(SELF_TEST_XML)
        (question,), categories = load_bank(path)
    assert categories == ["$course$/top/T"] and len(question["tests"]) == 3
    right = run_question(question, question["answer"])
    assert right["passed"] and right["path"] == "combined", right
    checks += 1
    singly = run_question(question, question["answer"], force_singly=True)
    assert singly["passed"] and singly["path"] == "singly" and len(singly["rows"]) == 3, singly
    checks += 1
    wrong = run_question(question, "int square(int x) { return x + x; }")
    assert not wrong["passed"] and wrong["path"] == "combined" and [r[0] for r in wrong["rows"]] == [False, False, True]
    checks += 1
    crash = run_question(question, "int square(int x) { if (x < 0) abort(); return x * x; }")
    assert not crash["passed"] and crash["path"] == "singly" and len(crash["rows"]) == 2, crash
    checks += 1
    noisy = run_question(question, "int square(int x) { fprintf(stderr, \"!\"); return x * x; }")
    assert not noisy["passed"] and noisy["path"] == "singly" and len(noisy["rows"]) == 1, noisy
    checks += 1
    loop = run_question(question, "int square(int x) { while (x < 0) x = x * 1; return x * x; }")
    assert not loop["passed"] and loop["outcome"] == TIME_LIMIT and len(loop["rows"]) == 2, loop
    checks += 1
    warned = run_question(question, "int square(int x) { int unused; return x * x; }")
    assert not warned["passed"] and warned["outcome"] == COMPILATION_ERROR, warned
    checks += 1
    return checks


if __name__ == "__main__":
    import sys
    if sys.argv[1:] != ["--self-test"]:
        sys.exit("usage: coderunner.py --self-test")
    print("%d checks of the emulator pass" % self_test())

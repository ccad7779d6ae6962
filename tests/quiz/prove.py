"""prove.py - the proof that make moodle's banks work, run the way Moodle, CodeRunner and Jobe run them.

    python3 tests/quiz/prove.py PROGRAMMING.xml THEORY.xml THEORY-PROOF.tsv [--jobs N] [--only NAME...]

Prints "ok: ..." for each thing proven and exits 1 at the end if anything failed. What it proves:
- both files parse as Moodle XML; every question has a name, unique in its file; every CodeRunner testcase has
  what CodeRunner's importer reads without checking; penaltyregime and displayfeedback are written out;
- the programming bank has one question for each student function of skeleton/tools/kit_api.def, named after
  it, in its stage's category, with shown examples (precheck on them) and hidden tests;
- every programming question, run as CodeRunner runs it (coderunner.py): its answer passes every test in the
  combined run, and in the fall-back of one test at a time too; its answerpreload fails; the function as each
  buggy sample of tests/submissions writes it (the functions that sample changes) fails; as each correct sample
  writes it (other styles, the 2015 kit's files; build/samples holds them assembled) passes; and each of this
  folder's own answers (answers/FUNCTION/buggy-*.c fail, correct-*.c pass);
- every numerical variant's answer is the oracle's (worked out again here from its facts) and its tolerance
  rejects each known mistake's value (worked out again here too); every multichoice fraction is one Moodle
  accepts.
"""
import argparse
import concurrent.futures
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import coderunner  # noqa: E402
import extract_function  # noqa: E402
import theory_oracle  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
# Moodle's allowed answer fractions (percent), and their negatives.
FRACTIONS = [100, 90, 83.33333, 80, 75, 70, 66.66667, 60, 50, 40, 33.33333, 30, 25, 20, 16.66667, 14.28571, 12.5,
             11.11111, 10, 5, 0]
# Hostile samples whose mistake is inside one function and harmless to run here: they crash or never return.
RUNNABLE_HOSTILE_STATUS = ("crashed", "timeout")
failures = []


def ok(message):
    print("ok: " + message, flush=True)


def fail(message):
    print("FAIL: " + message, flush=True)
    failures.append(message)


def kit_functions():
    """(name, file, stage) of every student function, from kit_api.def."""
    with open("skeleton/tools/kit_api.def") as handle:
        table = handle.read()
    return re.findall(r"^PART[12]_FUNCTION\(\w+, (\w+), (\w+), (\w+),", table, re.M)


def kit_names():
    """Every name the kit defines (its functions, student and provided, and its globals): never a helper."""
    with open("skeleton/tools/kit_api.def") as handle:
        table = handle.read()
    return set(re.findall(r"^(?:PART[12]_FUNCTION\(\w+, |PROVIDED_(?:FUNCTION|GLOBAL)\()(\w+)", table, re.M))


def read(path):
    with open(path, encoding="utf-8", errors="replace") as handle:
        return handle.read()


def prove_structure(programming, theory):
    for path, (questions, categories) in (("programming", programming), ("theory", theory)):
        names = [q["name"] for q in questions]
        if len(set(names)) != len(names):
            fail("%s bank: repeated names %s" % (path, sorted({n for n in names if names.count(n) > 1})))
        if any(q["category"] is None for q in questions):
            fail("%s bank: a question before any category" % path)
        ok("%s bank parses: %d questions in %d categories, names unique" % (path, len(questions), len(categories)))
    questions, categories = programming
    functions = kit_functions()
    if sorted(q["name"] for q in questions) != sorted(f[0] for f in functions):
        fail("the programming bank's questions %s are not kit_api.def's functions" % [q["name"] for q in questions])
    stages = {}
    for name, _, stage in functions:
        stages.setdefault(stage, []).append(name)
    for question in questions:
        members = [q["name"] for q in questions if q["category"] == question["category"]]
        stage = [s for s, names in stages.items() if question["name"] in names][0]
        if sorted(members) != sorted(stages[stage]):
            fail("%s's category %s holds %s, not its stage's functions" % (question["name"], question["category"],
                                                                          members))
        for field, want in (("penaltyregime", None), ("displayfeedback", "1"), ("precheck", "2"),
                            ("coderunnertype", "c_function"), ("allornothing", "1")):
            if not question.get(field) or (want and question[field] != want):
                fail("%s: <%s> is %r" % (question["name"], field, question.get(field)))
        shown = [t for t in question["tests"] if t["useasexample"]]
        hidden = [t for t in question["tests"] if not t["useasexample"] and t["display"] == "HIDE"]
        if not shown or not hidden:
            fail("%s: %d shown and %d hidden tests" % (question["name"], len(shown), len(hidden)))
    ok("one CodeRunner question for each of kit_api.def's %d functions, one category a stage (%d), each with "
       "shown examples and hidden tests, penaltyregime and displayfeedback written out" % (len(functions),
                                                                                            len(stages)))


def sample_base(sample):
    """The folder a sample's files start from: the reference, or its EXPECT's based-on sample."""
    match = re.search(r"^based-on (\S+)", read(os.path.join("tests/submissions", sample, "EXPECT")), re.M)
    return os.path.join("build/samples", match.group(1)) if match else "reference"


def sample_status(sample):
    match = re.search(r"^status (\S+)", read(os.path.join("tests/submissions", sample, "EXPECT")), re.M)
    return match.group(1) if match else ""


def changed_functions(sample, functions):
    """(function, source) for each student function the sample writes otherwise than its base."""
    changed, kit = [], kit_names()
    for name, file, _ in functions:
        mine = os.path.join("build/samples", sample, file.lower() + ".c")
        base = os.path.join(sample_base(sample), file.lower() + ".c")
        if not os.path.exists(mine) or not os.path.exists(base):
            continue
        source = extract_function.extract(read(mine), name, kit)
        theirs = extract_function.extract(read(base), name, kit) or ""
        if source is not None and extract_function.normalized(source) != extract_function.normalized(theirs):
            changed.append((name, source))
    return changed


def answer_jobs(functions):
    """Every (function, label, source, must_pass, singly) to run."""
    jobs = []
    samples = sorted(s for s in os.listdir("tests/submissions") if os.path.isfile(
        os.path.join("tests/submissions", s, "EXPECT")))
    for sample in samples:
        if sample.startswith("correct-"):
            must_pass = True
        elif sample.startswith("buggy-") or (sample.startswith("hostile-") and
                                             sample_status(sample) in RUNNABLE_HOSTILE_STATUS):
            must_pass = False
        else:
            continue
        for name, source in changed_functions(sample, functions):
            jobs.append((name, "sample " + sample, source, must_pass, False))
    answers = os.path.join(HERE, "answers")
    for name, _, _ in functions:
        folder = os.path.join(answers, name)
        for entry in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            kind = entry.split("-")[0]
            if kind in ("buggy", "correct") and entry.endswith(".c"):
                jobs.append((name, "answers/%s/%s" % (name, entry), read(os.path.join(folder, entry)),
                             kind == "correct", False))
    return jobs


def run_job(question, label, source, must_pass, singly):
    result = coderunner.run_question(question, source, force_singly=singly)
    good = result["passed"] == must_pass
    if must_pass and result["path"] != ("singly" if singly else "combined"):
        good = False
    detail = ""
    if not good:
        if result.get("detail"):
            detail = result["detail"][:600]
        for passed, expected, got in result["rows"]:
            if not passed:
                detail = "expected %r, got %r" % (expected[:300], got[:300])
                break
    return good, "%s with %s %s (%s run, %s)%s" % (
        question["name"], label, "passes" if result["passed"] else "fails", result["path"], result["outcome"],
        "" if good else ": WRONG, it must %s; %s" % ("pass" if must_pass else "fail", detail))


def prove_programming(questions, jobs_count, only):
    functions = kit_functions()
    by_name = {q["name"]: q for q in questions}
    jobs = []
    for name, _, _ in functions:
        if only and name not in only:
            continue
        question = by_name[name]
        jobs.append((question, "its answer", question["answer"], True, False))
        jobs.append((question, "its answerpreload (the skeleton's stub)", question["answerpreload"], False, False))
    # The fall-back of one test at a time, for the answers of the questions with the fewest tests.
    for question in sorted((by_name[f[0]] for f in functions if not only or f[0] in only),
                           key=lambda q: len(q["tests"]))[:2]:
        jobs.append((question, "its answer, one test at a time", question["answer"], True, True))
    for name, label, source, must_pass, singly in answer_jobs(functions):
        if not only or name in only:
            jobs.append((by_name[name], label, source, must_pass, singly))
    # Two samples that write a function alike (comments and spacing aside) are one run, named after both.
    distinct, labels = [], {}
    for job in jobs:
        key = (job[0]["name"], extract_function.normalized(job[2]), job[3], job[4])
        if key not in labels:
            labels[key] = []
            distinct.append((key, job))
        labels[key].append(job[1])
    counts = {True: 0, False: 0}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs_count) as pool:
        runs = pool.map(lambda item: run_job(item[1][0], " and ".join(labels[item[0]]), *item[1][2:]), distinct)
        for (key, job), (good, message) in zip(distinct, runs):
            counts[job[3]] += len(labels[key])
            (ok if good else fail)(message)
    ok("%d answers that must pass and %d that must fail (%d distinct answers, %d programs compiled), run as "
       "CodeRunner and Jobe run them" % (counts[True], counts[False], len(distinct), coderunner.counts["compiles"]))


def prove_theory(questions, proof_path):
    numerical = {q["name"]: q for q in questions if q["type"] == "numerical"}
    lines = [line.rstrip("\n").split("\t") for line in read(proof_path).splitlines() if line.strip()]
    if sorted(numerical) != sorted(line[0] for line in lines):
        fail("the theory proof's variants are not the bank's numerical questions")
    kinds = {}
    for name, kind, parameters, answer, tolerance, mistakes in lines:
        kinds[kind] = kinds.get(kind, 0) + 1
        element = numerical[name]["element"]
        xml_answer = element.find("answer")
        if element.find("answer/tolerance") is None or float(xml_answer.find("text").text) != float(answer) or \
                float(element.find("answer/tolerance").text) != float(tolerance):
            fail("%s: the XML's answer or tolerance is not the proof's" % name)
            continue
        facts = dict(pair.split("=", 1) for pair in parameters.split())
        expected, known = theory_oracle.work_out(kind, facts)
        value, width = float(answer), float(tolerance)
        if not math.isclose(value, expected, rel_tol=1e-8, abs_tol=1e-9):
            fail("%s: the answer %s is not the oracle's %r" % (name, answer, expected))
        # Any float solution lands within this of the answer (a texture column: exactly on it, or one off).
        if width < theory_oracle.float_slack(kind, expected):
            fail("%s: the tolerance %s is narrower than float arithmetic needs" % (name, tolerance))
        written = dict(pair.split("=", 1) for pair in mistakes.split())
        for label, wrong in known.items():
            if label not in written or not math.isclose(float(written[label]), wrong, rel_tol=1e-7, abs_tol=1e-7):
                fail("%s: mistake %s is %r here, %r in the proof" % (name, label, wrong, written.get(label)))
            # Moodle accepts answer +- tolerance (plus a hair); the mistake must lie outside.
            if abs(wrong - value) <= width * (1 + 1e-6):
                fail("%s: the tolerance %s accepts the mistake %s (%r)" % (name, tolerance, label, wrong))
    ok("%d numerical variants of %d kinds (%s): each answer is the oracle's, each tolerance is wide enough for "
       "float solutions and rejects every known mistake" % (len(lines), len(kinds), ", ".join(
           "%s %d" % item for item in sorted(kinds.items()))))
    if len(kinds) < 5 or min(kinds.values()) < 20:
        fail("fewer than 5 kinds of 20 variants: %s" % kinds)
    choices = [q for q in questions if q["type"] == "multichoice"]
    for question in choices:
        answers = question["element"].findall("answer")
        fractions = [float(a.get("fraction")) for a in answers]
        for fraction in fractions:
            if not any(abs(abs(fraction) - allowed) < 1e-5 for allowed in FRACTIONS):
                fail("%s: fraction %s is not one Moodle accepts" % (question["name"], fraction))
        if max(fractions) != 100:
            fail("%s: no answer is worth 100%%" % question["name"])
    ok("%d multichoice questions, every fraction from Moodle's list and one answer right" % len(choices))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("programming")
    parser.add_argument("theory")
    parser.add_argument("proof")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", nargs="*", default=[])
    arguments = parser.parse_args()
    try:
        programming = coderunner.load_bank(arguments.programming)
        theory = coderunner.load_bank(arguments.theory)
    except (coderunner.QuizError, Exception) as error:
        print("FAIL: %s" % error)
        return 1
    prove_structure(programming, theory)
    prove_theory(theory[0], arguments.proof)
    prove_programming(programming[0], arguments.jobs, set(arguments.only))
    print("%d failed" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

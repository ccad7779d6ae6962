#!/usr/bin/env python3
"""Validates a results.json against the documented schema of its platform.

usage: platform_results.py gradescope|prairielearn RESULTS_JSON [--max-score N]
       platform_results.py --self-test

gradescope    the autograder's output as Gradescope's specification gives it
              (gradescope-autograders.readthedocs.io/en/latest/specs/): top-level
              score, execution_time, output, output_format, test_output_format,
              test_name_format, visibility, stdout_visibility, extra_data, tests,
              leaderboard; each test score, max_score, status, name, name_format,
              number, output, output_format, tags, visibility, extra_data. A score
              is needed at the top or on every test.
prairielearn  the external grader's results as PrairieLearn's documentation gives
              them (docs/externalGrading.md, "Grading results"): gradable, score
              in [0, 1] (needed when gradable), message, output, images, tests;
              each test name, description, points, max_points, message, output,
              images.

Unknown keys and wrong types are errors (a typo would be silently ignored by the
platform). Prints "ok PLATFORM FILE" or one line per problem; exit status 0 when
valid, 1 when not, 2 for a bad command line or unreadable JSON.
"""

import json
import numbers
import sys

VISIBILITIES = ("hidden", "after_due_date", "after_published", "visible")
OUTPUT_FORMATS = ("text", "html", "simple_format", "md", "ansi")


def is_number(value):
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def is_string_list(value):
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


# key: (check, what it must be)
GRADESCOPE_TOP = {
    "score": (is_number, "a number"),
    "execution_time": (is_number, "a number of seconds"),
    "output": (lambda v: isinstance(v, str), "a string"),
    "output_format": (lambda v: v in OUTPUT_FORMATS, f"one of {OUTPUT_FORMATS}"),
    "test_output_format": (lambda v: v in OUTPUT_FORMATS, f"one of {OUTPUT_FORMATS}"),
    "test_name_format": (lambda v: v in OUTPUT_FORMATS, f"one of {OUTPUT_FORMATS}"),
    "visibility": (lambda v: v in VISIBILITIES, f"one of {VISIBILITIES}"),
    "stdout_visibility": (lambda v: v in VISIBILITIES, f"one of {VISIBILITIES}"),
    "extra_data": (lambda v: isinstance(v, dict), "an object"),
    "tests": (lambda v: isinstance(v, list), "a list"),
    "leaderboard": (lambda v: isinstance(v, list), "a list"),
}
GRADESCOPE_TEST = {
    "score": (is_number, "a number"),
    "max_score": (is_number, "a number"),
    "status": (lambda v: v in ("passed", "failed"), "passed or failed"),
    "name": (lambda v: isinstance(v, str), "a string"),
    "name_format": (lambda v: v in OUTPUT_FORMATS, f"one of {OUTPUT_FORMATS}"),
    "number": (lambda v: isinstance(v, str), "a string"),
    "output": (lambda v: isinstance(v, str), "a string"),
    "output_format": (lambda v: v in OUTPUT_FORMATS, f"one of {OUTPUT_FORMATS}"),
    "tags": (is_string_list, "a list of strings"),
    "visibility": (lambda v: v in VISIBILITIES, f"one of {VISIBILITIES}"),
    "extra_data": (lambda v: isinstance(v, dict), "an object"),
}
PRAIRIELEARN_TOP = {
    "gradable": (lambda v: isinstance(v, bool), "true or false"),
    "score": (lambda v: is_number(v) and 0 <= v <= 1, "a number from 0 to 1"),
    "message": (lambda v: isinstance(v, str), "a string"),
    "output": (lambda v: isinstance(v, str), "a string"),
    "images": (lambda v: isinstance(v, list), "a list"),
    "tests": (lambda v: isinstance(v, list), "a list"),
}
PRAIRIELEARN_TEST = {
    "name": (lambda v: isinstance(v, str), "a string"),
    "description": (lambda v: isinstance(v, str), "a string"),
    "points": (is_number, "a number"),
    "max_points": (is_number, "a number"),
    "message": (lambda v: isinstance(v, str), "a string"),
    "output": (lambda v: isinstance(v, str), "a string"),
    "images": (lambda v: isinstance(v, list), "a list"),
}


def check_fields(obj, schema, where, problems):
    if not isinstance(obj, dict):
        problems.append(f"{where}: not an object")
        return
    for key, value in obj.items():
        if key not in schema:
            problems.append(f"{where}: unknown key {key!r}")
            continue
        check, what = schema[key]
        if not check(value):
            problems.append(f"{where}: {key} must be {what}, not {value!r}"[:300])


def validate_gradescope(data, max_score=None):
    problems = []
    check_fields(data, GRADESCOPE_TOP, "results", problems)
    if not isinstance(data, dict):
        return problems
    tests = data.get("tests", [])
    for i, test in enumerate(tests if isinstance(tests, list) else []):
        check_fields(test, GRADESCOPE_TEST, f"tests[{i}]", problems)
        if isinstance(test, dict) and "name" not in test:
            problems.append(f"tests[{i}]: no name")
        if isinstance(test, dict) and is_number(test.get("score")) and is_number(test.get("max_score")):
            if test["score"] < 0 or test["score"] > test["max_score"] + 1e-9:
                problems.append(f"tests[{i}]: score {test['score']} outside 0..{test['max_score']}")
    if "score" not in data and not (
        isinstance(tests, list) and tests and all(isinstance(t, dict) and "score" in t for t in tests)
    ):
        problems.append("results: no score, neither at the top nor on every test")
    if max_score is not None and isinstance(tests, list):
        total = sum(t.get("max_score", 0) for t in tests if isinstance(t, dict))
        if abs(total - max_score) > 1e-6:
            problems.append(f"results: the tests' max_score add up to {total}, not {max_score}")
    return problems


def validate_prairielearn(data, max_score=None):
    problems = []
    check_fields(data, PRAIRIELEARN_TOP, "results", problems)
    if not isinstance(data, dict):
        return problems
    if data.get("gradable", True) and "score" not in data:
        problems.append("results: gradable, but no score")
    tests = data.get("tests", [])
    for i, test in enumerate(tests if isinstance(tests, list) else []):
        check_fields(test, PRAIRIELEARN_TEST, f"tests[{i}]", problems)
        if isinstance(test, dict) and "name" not in test:
            problems.append(f"tests[{i}]: no name")
    if max_score is not None and isinstance(tests, list):
        total = sum(t.get("max_points", 0) for t in tests if isinstance(t, dict))
        if abs(total - max_score) > 1e-6:
            problems.append(f"results: the tests' max_points add up to {total}, not {max_score}")
    return problems


VALIDATORS = {"gradescope": validate_gradescope, "prairielearn": validate_prairielearn}


def self_test():
    """The validator must accept the documents' examples and refuse what they do not allow."""
    good_gs = {"score": 44.0, "execution_time": 136, "output": "x", "visibility": "after_due_date",
               "stdout_visibility": "visible", "extra_data": {},
               "tests": [{"score": 2.0, "max_score": 2.0, "status": "passed", "name": "A", "number": "1.1",
                          "output": "y", "tags": ["t"], "visibility": "visible"}],
               "leaderboard": []}
    good_pl = {"gradable": True, "score": 0.25, "message": "m", "output": "o",
               "tests": [{"name": "Test 1", "description": "d", "points": 1, "max_points": 1, "message": "m",
                          "output": "o"}]}
    cases = [
        ("gradescope", good_gs, True),
        ("gradescope", {"tests": [{"score": 1, "max_score": 1, "name": "a"}]}, True),
        ("gradescope", {"tests": [{"max_score": 1, "name": "a"}]}, False),
        ("gradescope", dict(good_gs, visibility="secret"), False),
        ("gradescope", dict(good_gs, scor=1), False),
        ("gradescope", dict(good_gs, tests=[dict(good_gs["tests"][0], score=3)]), False),
        ("gradescope", dict(good_gs, tests=[dict(good_gs["tests"][0], tags="t")]), False),
        ("prairielearn", good_pl, True),
        ("prairielearn", {"gradable": False, "message": "bad"}, True),
        ("prairielearn", {"gradable": True, "message": "no score"}, False),
        ("prairielearn", dict(good_pl, score=4), False),
        ("prairielearn", dict(good_pl, tests=[{"name": "a", "points": "1"}]), False),
    ]
    failures = 0
    for platform, data, valid in cases:
        problems = VALIDATORS[platform](data)
        if (not problems) != valid:
            failures += 1
            print(f"self-test: {platform} {json.dumps(data)[:80]} -> {problems or 'valid'}, wanted "
                  f"{'valid' if valid else 'problems'}")
    print(f"self-test: {len(cases) - failures} of {len(cases)} cases as expected")
    return 1 if failures else 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    args = argv[1:]
    max_score = None
    if len(args) == 4 and args[2] == "--max-score":
        max_score = float(args[3])
        args = args[:2]
    if len(args) != 2 or args[0] not in VALIDATORS:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    platform, path = args
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{path}: cannot read it as JSON: {e}")
        return 2
    problems = VALIDATORS[platform](data, max_score)
    for problem in problems:
        print(f"{path}: {problem}")
    if not problems:
        print(f"ok {platform} {path}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

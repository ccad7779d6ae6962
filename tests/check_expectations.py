#!/usr/bin/env python3
"""Checks a grader's JSON result against a sample submission's EXPECT file.

usage: check_expectations.py GRADE_JSON EXPECT_FILE [--status STATUS]
       check_expectations.py GRADE_JSON EXPECT_FILE GRADE_JSON EXPECT_FILE ...
       check_expectations.py --self-test

GRADE_JSON is the output of `build/grade --format json DIR` ("-" reads stdin);
EXPECT_FILE is DIR/EXPECT. The submission's name is the EXPECT file's folder.
Several pairs may be given: each is checked and reported in turn.

EXPECT files, one statement a line; '#' starts a comment (outside quotes):

    # what this submission is and why it must get these marks
    part 1                 the part it is graded with: 1 (the default), 2 or
                           all (build/grade --part ...); the stages below are
                           that part's: 1 linalg ... raycast, 2 height
                           untextured textured texcol, all both
    linalg full            every stage once: full (score == max), lost
    setup full             (strictly below max, possibly 0), zero (== 0)
    rotation full          or score=N
    rayinit full
    steps full
    raycast lost
    fails raycast "nearest"        some FAILED check of that stage has a
                                   name containing the text (repeatable)
    hint "shorter of vray"         some failed check's message contains the
                                   text (repeatable)
    status graded                  graded | compile-error | timeout | crashed |
                                   no-files: the batch CSV's status; compared
                                   only when --status is given
    missing player.c raycaster.c   these student files are left out of the
                                   assembled sample (repeatable)
    pad linalg.c 2800000           the assembled file is padded with comment
                                   lines to at least that many bytes

missing and pad say how tests/assemble_samples.py builds the sample's folder;
this checker only checks their form (the grader's JSON has nothing to compare
them with).

Quoted text is "..." with \\" and \\\\ as the only escapes; matching is
case-sensitive. Exit status: 0 when everything matches (prints "ok NAME"),
1 on a mismatch (one line each), 2 when the EXPECT file or the command line
is wrong (FILE:LINE: message).
"""

import contextlib
import io
import json
import math
import os
import sys
import tempfile

PART_STAGES = {"1": ("linalg", "setup", "rotation", "rayinit", "steps", "raycast"),
               "2": ("height", "untextured", "textured", "texcol")}
PART_STAGES["all"] = PART_STAGES["1"] + PART_STAGES["2"]
STAGES = PART_STAGES["all"]
STATUSES = ("graded", "compile-error", "timeout", "crashed", "no-files")
STUDENT_FILES = ("linalg.c", "player.c", "raycaster.c", "renderer.c")
SCORE_TOLERANCE = 1e-6


class ExpectError(Exception):
    """A malformed EXPECT file; the text is FILE:LINE: message."""


def tokenize(line, where):
    """Splits a line into words and quoted strings; returns [(is_quoted, text)]."""
    tokens = []
    i = 0
    while i < len(line):
        c = line[i]
        if c in " \t":
            i += 1
        elif c == "#":
            break
        elif c == '"':
            i += 1
            text = []
            while True:
                if i >= len(line):
                    raise ExpectError(f"{where}: unterminated quoted text")
                c = line[i]
                if c == "\\":
                    if i + 1 >= len(line) or line[i + 1] not in '"\\':
                        raise ExpectError(f"{where}: bad escape in quoted text (only \\\" and \\\\)")
                    text.append(line[i + 1])
                    i += 2
                elif c == '"':
                    i += 1
                    break
                else:
                    text.append(c)
                    i += 1
            if i < len(line) and line[i] not in " \t#":
                raise ExpectError(f"{where}: quoted text must be followed by a space or the line's end")
            tokens.append((True, "".join(text)))
        else:
            start = i
            while i < len(line) and line[i] not in " \t#":
                if line[i] == '"':
                    raise ExpectError(f"{where}: a quote inside a word")
                i += 1
            tokens.append((False, line[start:i]))
    return tokens


def parse_mark(word, where):
    """Parses full | lost | zero | score=N; returns (kind, value)."""
    if word in ("full", "lost", "zero"):
        return (word, None)
    if word.startswith("score="):
        text = word[len("score="):]
        try:
            value = float(text)
        except ValueError:
            value = float("nan")
        if not math.isfinite(value) or value < 0:
            raise ExpectError(f"{where}: '{word}': N in score=N must be a number >= 0")
        return ("score", value)
    raise ExpectError(f"{where}: '{word}' is not a mark: full, lost, zero or score=N")


def is_sample_name(word):
    """A folder's name beside the sample's own: no path, not . or .."""
    return "/" not in word and word not in (".", "..")


def parse_expect(path, text):
    """Parses an EXPECT file's text; returns a dict; raises ExpectError."""
    expect = {"marks": {}, "fails": [], "hints": [], "status": None, "described": False, "missing": [],
              "pad": {}, "part": None, "based_on": None}
    for number, line in enumerate(text.splitlines(), 1):
        where = f"{path}:{number}"
        if line.lstrip().startswith("#") and line.strip() != "#":
            expect["described"] = True
        tokens = tokenize(line, where)
        if not tokens:
            continue
        quoted, keyword = tokens[0]
        if quoted:
            raise ExpectError(f"{where}: a line must start with a keyword, not quoted text")
        args = tokens[1:]
        if keyword in STAGES:
            if len(args) != 1 or args[0][0]:
                raise ExpectError(f"{where}: '{keyword}' takes one mark: full, lost, zero or score=N")
            if keyword in expect["marks"]:
                raise ExpectError(f"{where}: stage '{keyword}' is listed twice")
            expect["marks"][keyword] = (parse_mark(args[0][1], where), number)
        elif keyword == "fails":
            if len(args) != 2 or args[0][0] or not args[1][0]:
                raise ExpectError(f"{where}: usage: fails STAGE \"part of a check's name\"")
            if args[0][1] not in STAGES:
                raise ExpectError(f"{where}: '{args[0][1]}' is not a stage: {', '.join(STAGES)}")
            if not args[1][1]:
                raise ExpectError(f"{where}: the text of 'fails' must not be empty")
            expect["fails"].append((args[0][1], args[1][1], number))
        elif keyword == "hint":
            if len(args) != 1 or not args[0][0]:
                raise ExpectError(f"{where}: usage: hint \"part of a failed check's message\"")
            if not args[0][1]:
                raise ExpectError(f"{where}: the text of 'hint' must not be empty")
            expect["hints"].append((args[0][1], number))
        elif keyword == "status":
            if len(args) != 1 or args[0][0] or args[0][1] not in STATUSES:
                raise ExpectError(f"{where}: usage: status {' | '.join(STATUSES)}")
            if expect["status"] is not None:
                raise ExpectError(f"{where}: 'status' is given twice")
            expect["status"] = args[0][1]
        elif keyword == "missing":
            if not args or any(quoted or word not in STUDENT_FILES for quoted, word in args):
                raise ExpectError(f"{where}: usage: missing FILE... (of {', '.join(STUDENT_FILES)})")
            for _, word in args:
                if word in expect["missing"]:
                    raise ExpectError(f"{where}: '{word}' is already missing")
                expect["missing"].append(word)
        elif keyword == "pad":
            if (len(args) != 2 or args[0][0] or args[1][0] or args[0][1] not in STUDENT_FILES
                    or not args[1][1].isdigit()):
                raise ExpectError(f"{where}: usage: pad FILE BYTES (FILE of {', '.join(STUDENT_FILES)})")
            if args[0][1] in expect["pad"]:
                raise ExpectError(f"{where}: '{args[0][1]}' is padded twice")
            expect["pad"][args[0][1]] = int(args[1][1])
        elif keyword == "part":
            if len(args) != 1 or args[0][0] or args[0][1] not in PART_STAGES:
                raise ExpectError(f"{where}: usage: part 1 | 2 | all")
            if expect["part"] is not None:
                raise ExpectError(f"{where}: 'part' is given twice")
            expect["part"] = args[0][1]
        elif keyword == "based-on":
            if len(args) != 1 or args[0][0] or not is_sample_name(args[0][1]):
                raise ExpectError(f"{where}: usage: based-on SAMPLE (the name of another sample's folder)")
            if expect["based_on"] is not None:
                raise ExpectError(f"{where}: 'based-on' is given twice")
            expect["based_on"] = (args[0][1], number)
        else:
            raise ExpectError(f"{where}: unknown keyword '{keyword}' "
                              "(part, stage ids, fails, hint, status, missing, pad, based-on)")
    expect["part"] = expect["part"] or "1"
    stages = PART_STAGES[expect["part"]]
    for stage, (_, number) in expect["marks"].items():
        if stage not in stages:
            raise ExpectError(f"{path}:{number}: '{stage}' is not a stage of part {expect['part']}: {', '.join(stages)}")
    for stage, _, number in expect["fails"]:
        if stage not in stages:
            raise ExpectError(f"{path}:{number}: '{stage}' is not a stage of part {expect['part']}: {', '.join(stages)}")
    missing = [stage for stage in stages if stage not in expect["marks"]]
    if missing:
        raise ExpectError(f"{path}:{len(text.splitlines()) + 1}: every stage of part {expect['part']} must be "
                          f"listed; missing: {', '.join(missing)}")
    if not expect["described"]:
        raise ExpectError(f"{path}:1: start with a '#' line saying what the submission is")
    padded_and_missing = [name for name in expect["pad"] if name in expect["missing"]]
    if padded_and_missing:
        raise ExpectError(f"{path}: {padded_and_missing[0]} is both missing and padded")
    return expect


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def shape_problems(result, stage_ids=PART_STAGES["1"]):
    """Checks that the JSON has the contract's shape (handout/contracts.md, section 4) for a part's stages; returns a list of problems (empty when fine)."""
    if not isinstance(result, dict):
        return ["the JSON is not an object"]
    problems = []
    for key in ("submission", "score", "max_score", "stages"):
        if key not in result:
            problems.append(f"the JSON has no '{key}'")
    if problems:
        return problems
    if not is_number(result["score"]) or not is_number(result["max_score"]):
        problems.append("score and max_score must be finite numbers")
    stages = result["stages"]
    if not isinstance(stages, list):
        return problems + ["'stages' is not a list"]
    ids = [stage.get("id") if isinstance(stage, dict) else None for stage in stages]
    if tuple(ids) != stage_ids:
        problems.append(f"the stages are {ids}, the contract says {list(stage_ids)}")
    total = 0.0
    for stage in stages:
        if not isinstance(stage, dict):
            problems.append("a stage is not an object")
            continue
        name = stage.get("id")
        if not is_number(stage.get("score")) or not is_number(stage.get("max_score")):
            problems.append(f"stage {name}: score and max_score must be finite numbers")
            continue
        if not -SCORE_TOLERANCE <= stage["score"] <= stage["max_score"] + SCORE_TOLERANCE:
            problems.append(f"stage {name}: score {stage['score']} is outside 0..{stage['max_score']}")
        total += stage["score"]
        checks = stage.get("checks")
        if not isinstance(checks, list):
            problems.append(f"stage {name}: 'checks' is not a list")
            continue
        for check in checks:
            if (not isinstance(check, dict) or not isinstance(check.get("name"), str)
                    or not isinstance(check.get("passed"), bool) or not is_number(check.get("score"))
                    or not is_number(check.get("max_score")) or not isinstance(check.get("message"), str)):
                problems.append(f"stage {name}: a check lacks name, passed, score, max_score or message")
                break
    if is_number(result["score"]) and abs(total - result["score"]) > 0.01:
        problems.append(f"the total {result['score']} is not the sum of the stages' scores ({total:g})")
    return problems


def one_line(text):
    """A message on one line: its line breaks become ' / '."""
    return " / ".join(part.strip() for part in text.splitlines() if part.strip())


def describe(stage):
    return f"{stage['score']:g}/{stage['max_score']:g}"


def mark_matches(kind, value, stage):
    score, top = stage["score"], stage["max_score"]
    if kind == "full":
        return abs(score - top) <= SCORE_TOLERANCE
    if kind == "zero":
        return abs(score) <= SCORE_TOLERANCE
    if kind == "lost":
        return score < top - SCORE_TOLERANCE
    return abs(score - value) <= SCORE_TOLERANCE


def compare(name, result, expect, status=None):
    """Returns the list of mismatches between a parsed JSON result and a parsed EXPECT."""
    problems = [f"{name}: {problem}" for problem in shape_problems(result, PART_STAGES[expect["part"]])]
    if problems:
        return problems
    stages = {stage["id"]: stage for stage in result["stages"]}
    for stage_id in PART_STAGES[expect["part"]]:
        (kind, value), line = expect["marks"][stage_id]
        stage = stages[stage_id]
        if not mark_matches(kind, value, stage):
            wanted = f"score={value:g}" if kind == "score" else kind
            problems.append(f"{name}: stage {stage_id} scored {describe(stage)}, EXPECT line {line} wants {wanted}")
    for stage_id, text, line in expect["fails"]:
        failed = [check["name"] for check in stages[stage_id]["checks"] if not check["passed"]]
        if not any(text in check_name for check_name in failed):
            problems.append(f"{name}: no failed check of stage {stage_id} has a name containing \"{text}\" "
                            f"(EXPECT line {line}); failed: {failed if failed else 'none'}")
    messages = [check["message"] for stage in result["stages"] for check in stage["checks"] if not check["passed"]]
    for text, line in expect["hints"]:
        if not any(text in message for message in messages):
            shown = " | ".join(one_line(m) for m in messages if m)[:300]
            problems.append(f"{name}: no failed check's message contains \"{text}\" (EXPECT line {line}); "
                            f"messages: {shown if shown else 'none'}")
    if status is not None and expect["status"] is not None and status != expect["status"]:
        problems.append(f"{name}: status is {status}, EXPECT wants {expect['status']}")
    return problems


def submission_name(expect_path):
    folder = os.path.dirname(os.path.abspath(expect_path))
    return os.path.basename(folder) or expect_path


def check_files(json_path, expect_path, status=None, out=None):
    """Reads both files and checks them; returns the exit status (0, 1 or 2)."""
    out = out if out is not None else sys.stdout
    name = submission_name(expect_path)
    try:
        with open(expect_path, encoding="utf-8") as file:
            expect_text = file.read()
    except (OSError, UnicodeDecodeError) as error:
        print(f"{expect_path}:0: cannot read: {error}", file=out)
        return 2
    try:
        expect = parse_expect(expect_path, expect_text)
    except ExpectError as error:
        print(str(error), file=out)
        return 2
    try:
        if json_path == "-":
            json_text = sys.stdin.read()
        else:
            with open(json_path, encoding="utf-8") as file:
                json_text = file.read()
        result = json.loads(json_text)
    except (OSError, UnicodeDecodeError, ValueError) as error:
        print(f"{name}: the grader's JSON ({json_path}) is unreadable: {error}", file=out)
        return 1
    problems = compare(name, result, expect, status)
    for problem in problems:
        print(problem, file=out)
    if problems:
        return 1
    print(f"ok {name}", file=out)
    return 0


# --- Self-test ------------------------------------------------------------------

def make_result(scores=None, failed=None, part="1"):
    """A JSON result like the grader's: every stage of the part out of 2, each with two checks.
    scores maps a stage to its score; failed maps a stage to (check name, message)."""
    scores = scores or {}
    failed = failed or {}
    stages = []
    for stage_id in PART_STAGES[part]:
        score = scores.get(stage_id, 2)
        checks = [{"name": f"{stage_id} first check", "passed": True, "score": 1, "max_score": 1, "message": ""}]
        if stage_id in failed:
            check_name, message = failed[stage_id]
            checks.append({"name": check_name, "passed": False, "score": score - 1 if score >= 1 else 0,
                           "max_score": 1, "message": message})
        else:
            checks.append({"name": f"{stage_id} second check", "passed": True, "score": 1, "max_score": 1,
                           "message": ""})
        stages.append({"id": stage_id, "title": stage_id, "score": score, "max_score": 2, "checks": checks})
    return {"submission": "x/", "score": sum(s["score"] for s in stages), "max_score": 2 * len(stages),
            "stages": stages}


ALL_FULL = "# a test\n" + "".join(f"{stage} full\n" for stage in PART_STAGES["1"])
PART2_FULL = "# a test\npart 2\n" + "".join(f"{stage} full\n" for stage in PART_STAGES["2"])
BOTH_FULL = "# a test\npart all\n" + "".join(f"{stage} full\n" for stage in PART_STAGES["all"])


def with_line(base, old, new):
    assert old in base
    return base.replace(old, new)


def self_test():
    buggy = make_result({"raycast": 1.5}, {"raycast": ("raycast finds the nearer wall", "return the shorter of vray and hray")})
    zeroed = make_result({"steps": 0}, {"steps": ("steps vertical", "use the reciprocal projection")})
    lost_raycast = with_line(ALL_FULL, "raycast full", "raycast lost")
    # (what, JSON, EXPECT text, exit status wanted, text the output must contain)
    cases = [
        ("all full", make_result(), ALL_FULL, 0, "ok "),
        ("full with comments and blank lines", make_result(),
         "# a test\n\n" + "".join(f"  {s}   full   # why\n" for s in PART_STAGES["1"]), 0, "ok "),
        ("a lost stage that is full", make_result(), lost_raycast, 1, "stage raycast scored 2/2"),
        ("a lost stage", buggy, lost_raycast, 0, "ok "),
        ("full where marks were lost", buggy, ALL_FULL, 1, "stage raycast scored 1.5/2, EXPECT line 7 wants full"),
        ("zero that is 0", zeroed, with_line(ALL_FULL, "steps full", "steps zero"), 0, "ok "),
        ("lost that is 0", zeroed, with_line(ALL_FULL, "steps full", "steps lost"), 0, "ok "),
        ("zero that is not 0", buggy, with_line(lost_raycast, "raycast lost", "raycast zero"), 1, "wants zero"),
        ("score=N that matches", buggy, with_line(lost_raycast, "raycast lost", "raycast score=1.5"), 0, "ok "),
        ("score=N that does not", buggy, with_line(lost_raycast, "raycast lost", "raycast score=1"), 1,
         "wants score=1"),
        ("fails that matches", buggy, lost_raycast + 'fails raycast "the nearer"\n', 0, "ok "),
        ("fails in the wrong stage", buggy, lost_raycast + 'fails steps "the nearer"\n', 1,
         "no failed check of stage steps"),
        ("fails naming a passed check", buggy, lost_raycast + 'fails raycast "first check"\n', 1,
         "no failed check of stage raycast"),
        ("hint that matches", buggy, lost_raycast + 'hint "shorter of vray and hray"\n', 0, "ok "),
        ("hint with a trailing comment", buggy, lost_raycast + 'hint "shorter of vray" # the hint\n', 0, "ok "),
        ("hint that is absent", buggy, lost_raycast + 'hint "longer"\n', 1, "no failed check's message"),
        ("a mismatch is one line, whatever the messages hold",
         make_result({"raycast": 1}, {"raycast": ("raycast x", "input: a\nexpected b\nhint: c")}),
         lost_raycast + 'hint "nowhere"\n', 1, "messages: input: a / expected b / hint: c\n"),
        ("hint is case-sensitive", buggy, lost_raycast + 'hint "Shorter"\n', 1, "no failed check's message"),
        ("escaped quotes", make_result({"linalg": 1}, {"linalg": ("dot", 'say "hi" \\ there')}),
         with_line(ALL_FULL, "linalg full", "linalg lost") + 'hint "say \\"hi\\" \\\\ there"\n', 0, "ok "),
        ("status is ignored without --status", buggy, lost_raycast + "status crashed\n", 0, "ok "),
        ("missing and pad are read and not compared", make_result(),
         ALL_FULL + "missing player.c raycaster.c\nmissing renderer.c\npad linalg.c 2800000\n", 0, "ok "),
        ("missing without a file", make_result(), ALL_FULL + "missing\n", 2, ":8: usage: missing FILE"),
        ("missing a file that is not a student file", make_result(), ALL_FULL + "missing map.c\n", 2,
         ":8: usage: missing FILE"),
        ("missing a file twice", make_result(), ALL_FULL + "missing player.c\nmissing player.c\n", 2,
         ":9: 'player.c' is already missing"),
        ("pad without a size", make_result(), ALL_FULL + "pad linalg.c\n", 2, ":8: usage: pad FILE BYTES"),
        ("pad by a size that is not a number", make_result(), ALL_FULL + "pad linalg.c lots\n", 2,
         ":8: usage: pad FILE BYTES"),
        ("pad a file twice", make_result(), ALL_FULL + "pad linalg.c 10\npad linalg.c 20\n", 2,
         ":9: 'linalg.c' is padded twice"),
        ("pad a missing file", make_result(), ALL_FULL + "missing linalg.c\npad linalg.c 10\n", 2,
         "linalg.c is both missing and padded"),
        ("based-on is read and not compared", make_result(), ALL_FULL + "based-on correct-2015-kit\n", 0, "ok "),
        ("based-on without a sample", make_result(), ALL_FULL + "based-on\n", 2, ":8: usage: based-on SAMPLE"),
        ("based-on two samples", make_result(), ALL_FULL + "based-on a b\n", 2, ":8: usage: based-on SAMPLE"),
        ("based-on a path", make_result(), ALL_FULL + "based-on ../reference\n", 2, ":8: usage: based-on SAMPLE"),
        ("based-on the parent folder", make_result(), ALL_FULL + "based-on ..\n", 2, ":8: usage: based-on SAMPLE"),
        ("based-on twice", make_result(), ALL_FULL + "based-on a\nbased-on b\n", 2, ":9: 'based-on' is given twice"),
        ("missing stage", make_result(), ALL_FULL.replace("rayinit full\n", ""), 2, ": every stage of part 1 must be listed"),
        ("stage twice", make_result(), ALL_FULL + "setup full\n", 2, ":8: stage 'setup' is listed twice"),
        ("unknown keyword", make_result(), ALL_FULL + "expect full\n", 2, ":8: unknown keyword 'expect'"),
        ("unknown mark", make_result(), with_line(ALL_FULL, "setup full", "setup fine"), 2, ":3: 'fine' is not a mark"),
        ("bad score", make_result(), with_line(ALL_FULL, "setup full", "setup score=abc"), 2, ":3: 'score=abc'"),
        ("negative score", make_result(), with_line(ALL_FULL, "setup full", "setup score=-1"), 2, ":3:"),
        ("mark with extra words", make_result(), with_line(ALL_FULL, "setup full", "setup full lost"), 2, ":3:"),
        ("unterminated quote", buggy, lost_raycast + 'hint "shorter\n', 2, ":8: unterminated quoted text"),
        ("unquoted hint", buggy, lost_raycast + "hint shorter\n", 2, ":8: usage: hint"),
        ("text stuck to a quote", buggy, lost_raycast + 'hint "shorter"x\n', 2, ":8: quoted text must be followed"),
        ("quote inside a word", buggy, lost_raycast + 'hint sh"orter"\n', 2, ":8: a quote inside a word"),
        ("bad escape", buggy, lost_raycast + 'hint "a\\nb"\n', 2, ":8: bad escape"),
        ("empty hint", buggy, lost_raycast + 'hint ""\n', 2, ":8: the text of 'hint' must not be empty"),
        ("fails with an unknown stage", buggy, lost_raycast + 'fails render "x"\n', 2, ":8: 'render' is not a stage"),
        ("fails without text", buggy, lost_raycast + "fails raycast\n", 2, ":8: usage: fails"),
        ("unknown status", buggy, lost_raycast + "status fine\n", 2, ":8: usage: status"),
        ("status twice", buggy, lost_raycast + "status graded\nstatus graded\n", 2, ":9: 'status' is given twice"),
        ("line starting with quoted text", buggy, lost_raycast + '"raycast" full\n', 2, ":8: a line must start"),
        ("no description", make_result(), ALL_FULL.replace("# a test\n", ""), 2, ":1: start with a '#' line"),
        ("JSON with a stage missing",
         dict(make_result(), stages=make_result()["stages"][:5], score=10), ALL_FULL, 1, "the stages are"),
        ("JSON whose total is forged", dict(make_result(), score=99), ALL_FULL, 1, "is not the sum"),
        ("JSON with a score above max", make_result({"setup": 3}), ALL_FULL, 1, "outside 0..2"),
        ("JSON with a check lacking fields",
         {**make_result(), "stages": [dict(s, checks=[{"name": "x"}]) for s in make_result()["stages"]]},
         ALL_FULL, 1, "a check lacks"),
        ("JSON that is not JSON", "{not json", ALL_FULL, 1, "unreadable"),
        ("part 2 all full", make_result(part="2"), PART2_FULL, 0, "ok "),
        ("part 2, a lost stage", make_result({"texcol": 1}, {"texcol": ("texcol east", "the column is not flipped")},
                                             part="2"),
         with_line(PART2_FULL, "texcol full", "texcol lost") + 'fails texcol "east"\nhint "not flipped"\n', 0, "ok "),
        ("part 2, full where marks were lost", make_result({"texcol": 1}, part="2"), PART2_FULL, 1,
         "stage texcol scored 1/2, EXPECT line 6 wants full"),
        ("part 2 given Part 1's JSON", make_result(), PART2_FULL, 1, "the stages are ['linalg'"),
        ("part 1 given Part 2's JSON", make_result(part="2"), ALL_FULL, 1, "the stages are ['height'"),
        ("part all all full", make_result(part="all"), BOTH_FULL, 0, "ok "),
        ("part all, a Part 2 stage lost", make_result({"textured": 0.5}, part="all"),
         with_line(BOTH_FULL, "\ntextured full", "\ntextured lost"), 0, "ok "),
        ("part all missing a Part 2 stage", make_result(part="all"), BOTH_FULL.replace("texcol full\n", ""), 2,
         "every stage of part all must be listed; missing: texcol"),
        ("part 2 listing a Part 1 stage", make_result(part="2"), PART2_FULL + "linalg full\n", 2,
         ":7: 'linalg' is not a stage of part 2"),
        ("part 1 listing a Part 2 stage", make_result(), ALL_FULL + "height full\n", 2,
         ":8: 'height' is not a stage of part 1"),
        ("fails naming a stage of the other part", make_result(part="2"), PART2_FULL + 'fails raycast "x"\n', 2,
         ":7: 'raycast' is not a stage of part 2"),
        ("part line after the stages", make_result(part="2"),
         "# a test\n" + "".join(f"{stage} full\n" for stage in PART_STAGES["2"]) + "part 2\n", 0, "ok "),
        ("unknown part", make_result(), ALL_FULL + "part 3\n", 2, ":8: usage: part 1 | 2 | all"),
        ("part twice", make_result(part="2"), PART2_FULL + "part 2\n", 2, ":7: 'part' is given twice"),
    ]
    failures = 0
    with tempfile.TemporaryDirectory() as scratch:
        folder = os.path.join(scratch, "sample-name")
        os.mkdir(folder)
        json_path = os.path.join(folder, "grade.json")
        expect_path = os.path.join(folder, "EXPECT")
        for what, result, expect_text, wanted_status, wanted_text in cases:
            with open(json_path, "w", encoding="utf-8") as file:
                file.write(result if isinstance(result, str) else json.dumps(result))
            with open(expect_path, "w", encoding="utf-8") as file:
                file.write(expect_text)
            output = Capture()
            got = check_files(json_path, expect_path, out=output)
            text = output.text()
            if got != wanted_status or wanted_text not in text:
                failures += 1
                print(f"self-test FAILED: {what}: exit {got} (wanted {wanted_status}), output {text.strip()!r} "
                      f"(wanted it to contain {wanted_text!r})")
            if wanted_status == 0 and "ok sample-name" not in text:
                failures += 1
                print(f"self-test FAILED: {what}: the ok line does not name the folder: {text.strip()!r}")
        # --status compares with the EXPECT's status when both are given.
        with open(json_path, "w", encoding="utf-8") as file:
            file.write(json.dumps(buggy))
        with open(expect_path, "w", encoding="utf-8") as file:
            file.write(lost_raycast + "status graded\n")
        for status, wanted_status in (("graded", 0), ("crashed", 1)):
            got = check_files(json_path, expect_path, status=status, out=Capture())
            if got != wanted_status:
                failures += 1
                print(f"self-test FAILED: --status {status}: exit {got}, wanted {wanted_status}")
        got = check_files(json_path, os.path.join(folder, "no-such-EXPECT"), out=Capture())
        if got != 2:
            failures += 1
            print(f"self-test FAILED: a missing EXPECT file: exit {got}, wanted 2")
        # Several pairs in one run: each reported, the worst status returned.
        other = os.path.join(scratch, "other-name")
        os.mkdir(other)
        with open(os.path.join(other, "EXPECT"), "w", encoding="utf-8") as file:
            file.write(ALL_FULL)
        pairs = [json_path, expect_path, json_path, os.path.join(other, "EXPECT")]
        for extra, wanted_status in (([], 1), ([json_path, os.path.join(folder, "no-such-EXPECT")], 2)):
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                got = main(pairs + extra)
            text = printed.getvalue()
            if got != wanted_status or "ok sample-name\n" not in text or "other-name: stage raycast" not in text:
                failures += 1
                print(f"self-test FAILED: several pairs: exit {got} (wanted {wanted_status}), output {text!r}")
    total = len(cases) + 5
    if failures:
        print(f"self-test: {failures} of {total} cases failed")
        return 1
    print(f"self-test: all {total} cases passed")
    return 0


class Capture:
    """A file-like object that keeps what is printed to it."""

    def __init__(self):
        self.parts = []

    def write(self, text):
        self.parts.append(text)

    def flush(self):
        pass

    def text(self):
        return "".join(self.parts)


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    args = list(argv)
    status = None
    if "--status" in args:
        at = args.index("--status")
        if at + 1 >= len(args) or args[at + 1] not in STATUSES:
            print(f"check_expectations.py: --status takes one of {', '.join(STATUSES)}", file=sys.stderr)
            return 2
        status = args[at + 1]
        del args[at:at + 2]
    if not args or len(args) % 2 or any(a.startswith("--") for a in args) or (status and len(args) > 2):
        print("usage: check_expectations.py GRADE_JSON EXPECT_FILE [--status STATUS]\n"
              "       check_expectations.py GRADE_JSON EXPECT_FILE GRADE_JSON EXPECT_FILE ...\n"
              "       check_expectations.py --self-test", file=sys.stderr)
        return 2
    # Several pairs in one run save a start of python each; the worst status wins (2, then 1).
    statuses = [check_files(args[i], args[i + 1], status) for i in range(0, len(args), 2)]
    return 2 if 2 in statuses else max(statuses)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

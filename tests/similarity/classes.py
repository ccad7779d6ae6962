#!/usr/bin/env python3
"""Classes of submissions for testing and timing similarity detection.

    classes.py planted OUT [SEED]   the independent correct samples, and copies of them planted as
                                    a student would disguise them; OUT.meta/expected.txt names the
                                    pairs that must be found, OUT.meta/families.txt which submissions
                                    share a base, OUT.meta/related.txt the pairs that may match too
    classes.py mutated OUT N [SEED [RATE]]
                                    N submissions made from the correct samples, each renamed and
                                    mutated at random: each statement has chance RATE (default 0.25)
                                    of a statement added after it, and half that of being dropped or
                                    swapped with the one before

Made at test time from the assembled samples, build/samples/correct-*, so no big fixture is committed.
"""
import os
import random
import re
import shutil
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SAMPLES = os.path.join(ROOT, "build", "samples")  # the samples as make samples assembles them
FILES = ["linalg.c", "player.c", "raycaster.c", "renderer.c"]
TYPES = r"(?:float|int|double|char|unsigned|long|short|Vector3f|Ray|Matrix3f|RayType)"


# Correct samples made from another one by construction, so not independent solutions.
DERIVED = {
    "correct-2015-static": "correct-2015-kit with the 2015 header's static declarations",
    "correct-static-function": "the reference with its functions made static",
}


def is_part2_sample(name):
    """Part 2's samples are the reference with one renderer function changed: not independent solutions."""
    with open(os.path.join(SAMPLES, name, "EXPECT"), encoding="utf-8") as f:
        return any(line.strip() == "part 2" for line in f)


def correct_samples():
    return sorted(d for d in os.listdir(SAMPLES)
                  if d.startswith("correct-") and d not in DERIVED and not is_part2_sample(d))


def read(path):
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        return f.read()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)


def kit_names():
    """Every identifier of the kit's headers: the API, never renamed."""
    names = set()
    for folder in ["skeleton", os.path.join("skeleton", "engine")]:
        for name in os.listdir(os.path.join(ROOT, folder)):
            if name.endswith(".h"):
                names.update(re.findall(r"\b[A-Za-z_]\w*\b", read(os.path.join(ROOT, folder, name))))
    return names


KIT_NAMES = kit_names()
LIBRARY = {"sqrt", "sqrtf", "floor", "floorf", "fabs", "fabsf", "cos", "cosf", "sin", "sinf", "tan", "tanf",
           "atan2", "atan2f", "printf", "fprintf", "stderr", "main", "NULL", "abs", "fmin", "fminf", "fmax",
           "fmaxf", "round", "roundf", "ceil", "ceilf", "x", "y", "z", "vec", "intersectionType"}


def functions(text):
    """The top-level functions of C text as (start, end) spans: from after the previous top-level
    statement (so a function's comment goes with it) to its closing brace."""
    spans, depth, i, last_end, n = [], 0, 0, 0, len(text)
    previous = ""  # the last significant character at depth 0
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            i = text.find("\n", i) if text.find("\n", i) >= 0 else n
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        if c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            i = j + 1
            continue
        if c == "#" and depth == 0 and text[text.rfind("\n", 0, i) + 1:i].strip() == "":
            j = text.find("\n", i)
            i = n if j < 0 else j
            last_end = i
            continue
        if c == "{":
            if depth == 0 and previous == ")":
                start = i
                depth = 1
                i += 1
                while i < n and depth:
                    if text.startswith("//", i):
                        i = text.find("\n", i) if text.find("\n", i) >= 0 else n
                        continue
                    if text.startswith("/*", i):
                        j = text.find("*/", i + 2)
                        i = n if j < 0 else j + 2
                        continue
                    if text[i] in "\"'":
                        q, j = text[i], i + 1
                        while j < n and text[j] != q and text[j] != "\n":
                            j += 2 if text[j] == "\\" else 1
                        i = j + 1
                        continue
                    depth += text[i] == "{"
                    depth -= text[i] == "}"
                    i += 1
                spans.append((last_end, i))
                last_end = i
                previous = "}"
                continue
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0:
                previous = "}"
        elif c == ";" and depth == 0:
            last_end = i + 1
        if not c.isspace() and depth == 0 and c not in "{}":
            previous = c
        i += 1
    return spans


def function_name(chunk):
    head = chunk[:chunk.index("{")] if "{" in chunk else chunk
    head = re.sub(r"/\*.*?\*/|//[^\n]*", " ", head, flags=re.S)
    names = re.findall(r"([A-Za-z_]\w*)\s*\(", head)
    return names[-1] if names else None


def split_file(text):
    """(preamble, [function chunks], tail)."""
    spans = functions(text)
    if not spans:
        return text, [], ""
    return text[:spans[0][0]], [text[a:b] for a, b in spans], text[spans[-1][1]:]


def rename_variables(text, rng):
    """Renames every declared name that is not the kit's: locals, parameters, helpers."""
    declared = set(re.findall(TYPES + r"\s*\**\s*([A-Za-z_]\w*)", text))
    declared |= set(re.findall(r",\s*\**\s*([A-Za-z_]\w*)\s*(?:=|;|,)", text))
    declared -= KIT_NAMES | LIBRARY
    declared = {d for d in declared if not re.fullmatch(TYPES, d)}
    mapping = {}
    for name in sorted(declared):
        mapping[name] = "%s_%s%d" % (rng.choice(["tmp", "val", "my", "q", "w"]), name[:1].lower(),
                                     rng.randrange(10, 99))
    return re.sub(r"\b[A-Za-z_]\w*\b", lambda m: mapping.get(m.group(0), m.group(0)), text), len(mapping)


def reorder_functions(text, rng):
    preamble, chunks, tail = split_file(text)
    if len(chunks) < 2:
        return text
    order = list(range(len(chunks)))
    while order == sorted(order):
        rng.shuffle(order)
    return preamble + "".join("\n" + chunks[i].strip("\n") + "\n" for i in order) + tail


def strip_comments(text):
    return re.sub(r"/\*.*?\*/|//[^\n]*", "", text, flags=re.S)


def change_comments(text, rng):
    """Every comment gone, new ones added, the layout changed: indentation and blank lines."""
    lines = []
    for line in strip_comments(text).split("\n"):
        if not line.strip():
            continue
        stripped = line.strip()
        depth = (len(line) - len(line.lstrip())) // 4
        lines.append("\t" * depth + re.sub(r"\s+", " ", stripped))
        if rng.random() < 0.2:
            lines.append("\t" * depth + "// " + rng.choice(["step", "compute it", "see lecture 4", "done here"]))
    return "\n".join(lines) + "\n"


PLAIN = re.compile(r"^\s*(?!return\b|if\b|for\b|while\b|else\b|do\b|break\b|continue\b|case\b)[^{}]*;\s*$")


def swap_statements(text):
    """Swaps each pair of neighbouring plain statements (declarations, assignments) inside functions."""
    lines, depth, i = text.split("\n"), 0, 0
    while i < len(lines):
        line = lines[i]
        if depth > 0 and i + 1 < len(lines) and PLAIN.match(line) and PLAIN.match(lines[i + 1]):
            lines[i], lines[i + 1] = lines[i + 1], line
            i += 2
            continue
        depth += line.count("{") - line.count("}")
        i += 1
    return "\n".join(lines)


def replace_function(text, name, source_text):
    """text with its function name replaced by the one of source_text (or appended if text has none)."""
    donor = [c for c in split_file(source_text)[1] if function_name(c) == name]
    if not donor:
        raise SystemExit("no function %s to copy" % name)
    preamble, chunks, tail = split_file(text)
    replaced = [donor[0] if function_name(c) == name else c for c in chunks]
    if replaced == chunks:
        replaced.append(donor[0])
    return preamble + "".join(replaced) + tail


def copy_sample(sample, out):
    shutil.copytree(os.path.join(SAMPLES, sample), out, symlinks=True)
    expect = os.path.join(out, "EXPECT")
    if os.path.exists(expect):
        os.remove(expect)


def transform(folder, edit):
    for name in FILES:
        path = os.path.join(folder, name)
        if os.path.exists(path):
            write(path, edit(read(path)))


def planted(out, seed):
    """The independent samples, each under its own name, and five disguised copies:
    renamed variables, reordered functions, changed comments and layout, neighbouring statements
    swapped, one function copied; and two unedited skeletons."""
    rng = random.Random(seed)
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(out)
    samples = correct_samples()
    for sample in samples:
        copy_sample(sample, os.path.join(out, sample))
    families = {s: s for s in samples}
    expected = []

    copy_sample("correct-doubles", os.path.join(out, "planted-renamed"))
    transform(os.path.join(out, "planted-renamed"), lambda t: rename_variables(t, rng)[0])
    expected.append(("correct-doubles", "planted-renamed"))
    families["planted-renamed"] = "correct-doubles"

    copy_sample("correct-other-order", os.path.join(out, "planted-reordered"))
    transform(os.path.join(out, "planted-reordered"), lambda t: reorder_functions(rename_variables(t, rng)[0], rng))
    expected.append(("correct-other-order", "planted-reordered"))
    families["planted-reordered"] = "correct-other-order"

    copy_sample("correct-static-helpers", os.path.join(out, "planted-comments"))
    transform(os.path.join(out, "planted-comments"), lambda t: change_comments(t, rng))
    expected.append(("correct-static-helpers", "planted-comments"))
    families["planted-comments"] = "correct-static-helpers"

    copy_sample("correct-dda", os.path.join(out, "planted-swapped"))
    transform(os.path.join(out, "planted-swapped"), lambda t: swap_statements(rename_variables(t, rng)[0]))
    expected.append(("correct-dda", "planted-swapped"))
    families["planted-swapped"] = "correct-dda"

    # One function of one student in another's otherwise independent work, renamed.
    folder = os.path.join(out, "planted-one-function")
    copy_sample("correct-2015-kit", folder)
    donor = read(os.path.join(SAMPLES, "correct-doubles", "raycaster.c"))
    path = os.path.join(folder, "raycaster.c")
    write(path, rename_variables(replace_function(read(path), "raycast", donor), rng)[0])
    expected.append(("correct-doubles", "planted-one-function"))
    families["planted-one-function"] = "correct-2015-kit"

    # Unedited skeletons: two students who handed in nothing of their own.
    for name in ["skeleton-a", "skeleton-b"]:
        os.makedirs(os.path.join(out, name))
        for f in FILES:
            shutil.copy(os.path.join(ROOT, "skeleton", f), os.path.join(out, name, f))
        families[name] = name

    meta = os.path.join(os.path.dirname(out.rstrip("/")), os.path.basename(out.rstrip("/")) + ".meta")
    os.makedirs(meta, exist_ok=True)
    write(os.path.join(meta, "expected.txt"), "".join("%s,%s\n" % pair for pair in expected))
    write(os.path.join(meta, "families.txt"), "".join("%s,%s\n" % item for item in sorted(families.items())))
    # The one-function copy also belongs with the donor's family for the "never flagged" side.
    write(os.path.join(meta, "related.txt"), "correct-doubles,planted-one-function\n"
                                             "planted-renamed,planted-one-function\n")


RANDOM_OPERATORS = ["+", "-", "*", "/"]


def random_statement(rng, names):
    a, b, c = (rng.choice(names) if names and rng.random() < 0.7 else "%d.%df" % (rng.randrange(9), rng.randrange(9))
               for _ in range(3))
    shape = rng.randrange(4)
    fresh = "t%d" % rng.randrange(100000)
    if shape == 0:
        return "float %s = %s %s %s;" % (fresh, a, rng.choice(RANDOM_OPERATORS), b)
    if shape == 1:
        return "float %s = (%s %s %s) %s %s;" % (fresh, a, rng.choice(RANDOM_OPERATORS), b,
                                                 rng.choice(RANDOM_OPERATORS), c)
    if shape == 2:
        return "if (%s < %s) { %s = %s %s %s; }" % (a, b, a, a, rng.choice(RANDOM_OPERATORS), c) if names else ";"
    return "(void)(%s %s %s);" % (a, rng.choice(RANDOM_OPERATORS), b)


def mutate(text, rng, rate):
    """Adds, drops and swaps statements inside functions at random."""
    names = sorted(set(re.findall(TYPES + r"\s+([A-Za-z_]\w*)\s*=", text)) - KIT_NAMES)
    lines = text.split("\n")
    result = []
    depth = 0
    for line in lines:
        stripped = line.strip()
        inside = depth > 0
        depth += line.count("{") - line.count("}")
        if inside and stripped.endswith(";") and not stripped.startswith(("return", "for", "}")):
            roll = rng.random()
            if roll < rate:
                result.append(line)
                result.append("    " + random_statement(rng, [n for n in names if n in text]))
                continue
            if roll < 1.5 * rate and "=" in stripped and not stripped.startswith(TYPES_START):
                continue  # dropped
            if roll < 2 * rate and result and result[-1].strip().endswith(";"):
                result.insert(len(result) - 1, line)  # swapped with the one before
                continue
        result.append(line)
    return "\n".join(result)


TYPES_START = ("float", "int", "double", "Vector3f", "Ray", "Matrix3f", "char")


def mutated(out, count, seed, rate):
    rng = random.Random(seed)
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(out)
    samples = correct_samples()
    for i in range(count):
        folder = os.path.join(out, "student-%04d" % i)
        copy_sample(samples[i % len(samples)], folder)
        transform(folder, lambda t: mutate(rename_variables(t, rng)[0], rng, rate))


def main(argv):
    if len(argv) >= 3 and argv[1] == "planted":
        planted(argv[2], int(argv[3]) if len(argv) > 3 else 1)
    elif len(argv) >= 4 and argv[1] == "mutated":
        mutated(argv[2], int(argv[3]), int(argv[4]) if len(argv) > 4 else 1, float(argv[5]) if len(argv) > 5 else 0.25)
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

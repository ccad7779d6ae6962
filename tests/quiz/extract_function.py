"""extract_function.py - a function out of a C file, with the file's own helpers it uses, as a student
would paste it into a CodeRunner answer box: the static functions it calls (directly or through each other),
and the file's #define lines, typedefs and static variables those name. A small brace matcher: comments,
strings, character literals and preprocessor lines are stepped over; a brace at file level after a
parenthesised parameter list opens a function. The kit's own functions (`kit`, a set of names) are never taken
as helpers: the question brings them. A `static` before the function itself is dropped, as the grader drops it
(2015 files made student functions static; the kit's header declares them extern).

    python3 tests/quiz/extract_function.py FILE NAME     prints the function (and its helpers)
"""
import re
import sys

NAME = re.compile(r"[A-Za-z_]\w*")


def mask(text, keep_strings=False):
    """The text with comments, strings, character literals and preprocessor lines blanked (same length)."""
    out, i, n, line_start = list(text), 0, len(text), True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            for k in range(i, j):
                out[k] = " " if text[k] != "\n" else "\n"
            i = j
            continue
        if c == "\n":
            line_start = True
            i += 1
            continue
        if c in " \t\r":
            i += 1
            continue
        line_start = False
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j += 1
            if keep_strings:
                i = j
                continue
        else:
            i += 1
            continue
        for k in range(i, min(j, n)):
            if text[k] != "\n":
                out[k] = " "
        i = j
    return "".join(out)


def functions(text):
    """Every top-level function: a list of (name, start, end, is_static), start at its declaration."""
    masked, found, depth, declaration, i = mask(text), [], 0, 0, 0
    while i < len(masked):
        c = masked[i]
        if c in ";}" and depth == 0:
            declaration = i + 1
        elif c == "{" and depth == 0:
            head = masked[declaration:i]
            close, j = 0, i
            while j < len(masked):
                close += masked[j] == "{"
                close -= masked[j] == "}"
                if close == 0:
                    break
                j += 1
            match = re.search(r"([A-Za-z_]\w*)\s*\([^;{}]*\)\s*$", head)
            if match and "=" not in head:
                start = declaration + len(head) - len(head.lstrip())
                static = re.search(r"\bstatic\b", head[:match.start()]) is not None
                found.append((match.group(1), start, j + 1, static))
                declaration = j + 1
            i = j
        i += 1
    return found


def file_level_helpers(text):
    """The file's #define lines, typedefs and static variables: (name, source) each, in file order."""
    found, masked = [], mask(text)
    for match in re.finditer(r"^[ \t]*#[ \t]*define[ \t]+(\w+)(?:\\\n|[^\n])*", text, re.M):
        found.append((match.start(), match.group(1), match.group(0)))
    depth, start = 0, 0
    for i, c in enumerate(masked):
        depth += c == "{"
        depth -= c == "}"
        if depth == 0 and c in ";}":
            if c == ";":
                declaration = masked[start:i]
                words = declaration.split()
                if words and words[0] in ("typedef", "static") and "(" not in declaration.split("=")[0].replace(
                        "(*", "").replace("( *", ""):
                    pointer = re.search(r"\(\s*\*\s*(\w+)\s*\)", declaration)
                    names = [pointer.group(1)] if pointer else re.findall(r"(\w+)\s*(?:\[[^\]]*\]\s*)*(?:=|,|$)",
                                                                          declaration.split("{")[0].strip())
                    begin = start + len(declaration) - len(declaration.lstrip())
                    for declared in names:
                        found.append((begin, declared, text[begin:i + 1]))
                elif words and words[0] == "typedef":
                    pointer = re.search(r"\(\s*\*\s*(\w+)\s*\)", declaration)
                    if pointer:
                        begin = start + len(declaration) - len(declaration.lstrip())
                        found.append((begin, pointer.group(1), text[begin:i + 1]))
            start = i + 1
    return [(name, source) for _, name, source in sorted(found)]


def extract(text, name, kit=()):
    """The function `name` of the C text with the helpers it reaches, helpers first; None if absent."""
    spans = functions(text)
    by_name = {span[0]: span for span in spans}
    if name not in by_name:
        return None
    masked = mask(text)
    others = {n: s for n, s in file_level_helpers(text) if n not in kit}
    wanted, used, todo = set(), set(), [name]
    while todo:
        current = todo.pop()
        if current in wanted:
            continue
        wanted.add(current)
        if current in by_name:
            _, start, end, _ = by_name[current]
            body = masked[start:end]
        else:
            body = mask(others[current])
        for word in NAME.findall(body):
            if word in kit and word != name:
                continue
            if (word in by_name and by_name[word][3]) or word in others:
                if word not in wanted:
                    todo.append(word)
    declarations = [source for n, source in file_level_helpers(text) if n in wanted and n not in by_name]
    helpers = [s for s in spans if s[0] in wanted and s[0] != name]
    target = text[by_name[name][1]:by_name[name][2]]
    target = re.sub(r"^\s*static\s+", "", target)
    seen, pieces = set(), []
    for piece in declarations + [text[s[1]:s[2]] for s in helpers] + [target]:
        if piece not in seen:
            seen.add(piece)
            pieces.append(piece + "\n\n")
    return "".join(pieces)


def normalized(source):
    """The code without comments and with runs of white space as one: what two copies of a function share."""
    return " ".join(mask(source, keep_strings=True).split())


if __name__ == "__main__":
    with open(sys.argv[1], encoding="utf-8", errors="replace") as handle:
        source = extract(handle.read(), sys.argv[2])
    if source is None:
        sys.exit("%s: no function %s" % (sys.argv[1], sys.argv[2]))
    sys.stdout.write(source)

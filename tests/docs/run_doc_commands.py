#!/usr/bin/env python3
"""Runs the shell commands that documents show, so that the documents cannot drift.

Every fenced block whose info string is `sh` (a line "```sh") is runnable;
blocks marked text, console or anything else are only shown. The blocks of
one document run in order, each with `/bin/sh -e`, in one scratch folder that
stands for where the document's reader is, so that a later block sees what an
earlier one made (as a reader who follows along would). A document says which
place that is with a comment anywhere in it:

    <!-- doc-test: context=repo -->   the top of a copy of the repository
    <!-- doc-test: context=kit -->    a copy of the student kit (dist/raycaster-student)

The copy of the repository holds everything but build/test-scratch,
build/test-logs and dist/, with build/ as `make` left it (timestamps kept), so
commands that write under build/ or dist/ never touch the real tree. The kit
is what `make dist` writes in that copy, with the reference's four student
files in place of the stubs: a student who has done the work. If `make dist`
does not produce the kit, the skeleton folder stands in for it (said loudly),
so that the commands the skeleton can run are still checked.

Also checked, for every document: each fence has an info string (an unmarked
block is a mistake waiting to happen: runnable or not?), every ```sh block has
a command in it, and every relative link and image points at a file that
exists.

A block that exits 0 but prints a Python traceback (`python3 ... | head`
ending in BrokenPipeError) fails too: the reader would see the traceback.

Exit status: 0 when every block ran and exited 0 without a traceback, 1 when any failed (each is
named by document and line), 2 for a usage error.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([^`\s]*)\s*(.*)$")
CONTEXT = re.compile(r"<!--\s*doc-test:\s*context=(\w+)\s*-->")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
STUDENT_FILES = ("linalg.c", "player.c", "raycaster.c", "renderer.c")
BLOCK_SECONDS = 900
TRACEBACK = re.compile(r"^Traceback \(most recent call last\):|^[A-Za-z]*Error: \[Errno 32\] Broken pipe|BrokenPipeError", re.M)


class Block:
    def __init__(self, document, line, info, text):
        self.document = document
        self.line = line  # line of the opening fence, counted from 1
        self.info = info
        self.text = text


def read_blocks(path):
    """Returns (blocks, problems) for the fenced blocks of a Markdown file."""
    blocks, problems = [], []
    with open(path, encoding="utf-8") as handle:
        lines = handle.read().split("\n")
    opening = None
    body = []
    for number, line in enumerate(lines, 1):
        match = FENCE.match(line)
        if opening is None:
            if match:
                fence, info = match.group(2), match.group(3)
                opening = (number, fence, info)
                body = []
                if not info:
                    problems.append(f"{path}:{number}: a fenced block without an info string "
                                    "(mark it sh to run it, or text/console/c to show it)")
            continue
        if match and match.group(2).startswith(opening[1][0]) and len(match.group(2)) >= len(opening[1]) \
                and not match.group(3):
            blocks.append(Block(path, opening[0], opening[2], "\n".join(body) + "\n"))
            opening = None
        else:
            body.append(line)
    if opening is not None:
        problems.append(f"{path}:{opening[0]}: the fenced block is never closed")
    return blocks, problems


def heading_anchor(title):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces as hyphens."""
    title = re.sub(r"[`*_]", "", title.strip().lower())
    title = "".join(c for c in title if c.isalnum() or c in " -")
    return title.replace(" ", "-")


def outside_fences(path):
    """Yields (line number, line) for the lines of a Markdown file outside fenced blocks."""
    inside_fence = False
    with open(path, encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            if FENCE.match(line):
                inside_fence = not inside_fence
                continue
            if not inside_fence:
                yield number, line


def check_links(path, repo):
    """Returns problems with relative links, images and #anchors whose target is missing."""
    problems = []
    base = os.path.dirname(os.path.abspath(path))
    anchors = set()
    for _, line in outside_fences(path):
        heading = re.match(r"^#{1,6}\s+(.*)$", line)
        if heading:
            anchors.add(heading_anchor(heading.group(1)))
    for number, line in outside_fences(path):
        for target in LINK.findall(line):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue
            if target.startswith("#"):
                if target[1:] not in anchors:
                    problems.append(f"{path}:{number}: the link {target} names no heading of this document")
                continue
            file_part = target.split("#", 1)[0]
            resolved = os.path.normpath(os.path.join(base, file_part))
            if not os.path.exists(resolved):
                shown = os.path.relpath(resolved, repo)
                problems.append(f"{path}:{number}: the link {target} points at {shown}, which does not exist")
    return problems


def ignore_for_copy(repo):
    skipped = {os.path.join(repo, "build", "test-scratch"), os.path.join(repo, "build", "test-logs"),
               os.path.join(repo, "build", "test-runs"), os.path.join(repo, "dist")}

    def ignore(directory, names):
        return [name for name in names if os.path.join(directory, name) in skipped or name == "__pycache__"]

    return ignore


def prepare_repo(repo, scratch):
    target = os.path.join(scratch, "repo")
    if os.path.exists(target):
        shutil.rmtree(target)
    shutil.copytree(repo, target, symlinks=True, ignore=ignore_for_copy(os.path.abspath(repo)))
    return target


def prepare_kit(repo_copy, scratch, log, made_kit=None):
    """Returns (kit folder, note): the student kit (made_kit, a kit make dist wrote already, or else what make
    dist writes in the copy) with the reference's files in it."""
    target = os.path.join(scratch, "kit", "raycaster-student")
    if os.path.exists(os.path.dirname(target)):
        shutil.rmtree(os.path.dirname(target))
    os.makedirs(os.path.dirname(target))
    if made_kit:
        made = subprocess.CompletedProcess([], 0 if os.path.isdir(made_kit) else 1, f"no folder {made_kit}")
        built = made_kit
    else:
        made = subprocess.run(["make", "-s", "dist"], cwd=repo_copy, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, timeout=BLOCK_SECONDS)
        built = os.path.join(repo_copy, "dist", "raycaster-student")
    note = None
    if made.returncode == 0 and os.path.isdir(built):
        shutil.copytree(built, target, symlinks=True)
    else:
        said = made.stdout.strip().splitlines()[-3:]
        note = ("WARNING: `make dist` did not write dist/raycaster-student (exit %d%s); the kit's commands run "
                "in a copy of skeleton/ instead, which has no self-check" %
                (made.returncode, (": " + " / ".join(said)) if said else ""))
        shutil.copytree(os.path.join(repo_copy, "skeleton"), target, symlinks=True)
    for name in STUDENT_FILES:
        shutil.copy2(os.path.join(repo_copy, "reference", name), os.path.join(target, name))
    log(f"kit context: {os.path.relpath(target)}" + (" (from make dist)" if note is None else " (skeleton)"))
    return target, note


def run_block(block, cwd, env):
    started = time.monotonic()
    try:
        finished = subprocess.run(["/bin/sh", "-e", "-c", block.text], cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=BLOCK_SECONDS)
        status, output = finished.returncode, finished.stdout
    except subprocess.TimeoutExpired as expired:
        status, output = "timeout", expired.stdout or b""
    return status, output.decode("utf-8", "replace"), time.monotonic() - started


def main():
    parser = argparse.ArgumentParser(description="Run the ```sh blocks of Markdown documents.")
    parser.add_argument("documents", nargs="+", help="Markdown files, relative to --repo or absolute")
    parser.add_argument("--repo", default=".", help="the repository (default: here)")
    parser.add_argument("--scratch", default="build/test-scratch/docs",
                        help="where the copies go, relative to --repo (default: build/test-scratch/docs)")
    parser.add_argument("--list", action="store_true", help="only list the runnable blocks")
    parser.add_argument("--kit", help="a student kit make dist wrote already, for the kit's blocks "
                                      "(default: make dist in the copy of the repository)")
    parser.add_argument("--quiet-output", action="store_true", help="do not show the output of failed blocks")
    options = parser.parse_args()

    repo = os.path.abspath(options.repo)
    scratch = os.path.join(repo, options.scratch)
    documents = [os.path.relpath(os.path.join(repo, d), repo) for d in options.documents]

    def log(message):
        print(message, flush=True)

    problems, plan = [], []
    for document in documents:
        path = os.path.join(repo, document)
        if not os.path.isfile(path):
            print(f"run_doc_commands: {document}: no such file", file=sys.stderr)
            return 2
        with open(path, encoding="utf-8") as handle:
            contexts = CONTEXT.findall(handle.read())
        context = contexts[0] if contexts else "repo"
        if context not in ("repo", "kit") or len(set(contexts)) > 1:
            problems.append(f"{document}: doc-test context must be one of repo, kit (found {contexts})")
            continue
        blocks, found = read_blocks(path)
        for block in blocks:
            block.document = document
        problems += found
        problems += check_links(path, repo)
        runnable = [b for b in blocks if b.info == "sh"]
        for block in runnable:
            if not [l for l in block.text.splitlines() if l.strip() and not l.strip().startswith("#")]:
                problems.append(f"{document}:{block.line}: an sh block with no command in it")
        plan.append((document, context, runnable))

    if options.list:
        for document, context, runnable in plan:
            for block in runnable:
                first = block.text.strip().splitlines()[0]
                print(f"{document}:{block.line} [{context}] {first}")
        return 0

    os.makedirs(scratch, exist_ok=True)
    log(f"copying the repository into {os.path.relpath(scratch, repo)}/repo")
    repo_copy = prepare_repo(repo, scratch)
    kit, kit_note = None, None
    env = dict(os.environ, NO_COLOR="1", LC_ALL=os.environ.get("LC_ALL", "C.UTF-8"))

    failures, ran = [], 0
    for document, context, runnable in plan:
        if context == "kit" and kit is None:
            kit, kit_note = prepare_kit(repo_copy, scratch, log, options.kit and os.path.abspath(options.kit))
            if kit_note:
                log(kit_note)
        cwd = kit if context == "kit" else repo_copy
        for block in runnable:
            status, output, seconds = run_block(block, cwd, env)
            ran += 1
            # A block that exits 0 but shows the reader a Python traceback (a pipe into head, say) still fails.
            if status == 0 and TRACEBACK.search(output):
                status = "traceback"

            first = block.text.strip().splitlines()[0]
            if status == 0:
                log(f"ok    {document}:{block.line}  ({seconds:.1f} s)  {first}")
                continue
            how = {"timeout": "did not finish in %d s" % BLOCK_SECONDS,
                   "traceback": "printed a Python traceback"}.get(status, f"exited {status}")
            log(f"FAIL  {document}:{block.line}  {how}  {first}")
            if not options.quiet_output:
                for line in output.rstrip().splitlines()[-15:]:
                    log(f"      | {line}")
            failures.append(f"{document}:{block.line}: the sh block {how}")

    for problem in problems:
        log(f"FAIL  {problem}")
    log("")
    log(f"{ran} blocks run, {len(failures)} failed; {len(problems)} other problems")
    if kit_note:
        log(kit_note)
    for failure in failures + problems:
        log(f"  {failure}")
    return 1 if failures or problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""check_layers.py - the grader's folders are layers, and its files form no include cycle.

The layer order is the Makefile's GRADER_LAYERS, the lowest first (core, the base,
comes first). Checked, under --root (the repository by default):

  1. every folder of grader/ holding C files is one of the layers, and every layer exists;
  2. a file of a layer includes ("folder/name.h") headers of its own folder and of the
     layers before it only, never of one after it: so the base includes nothing above
     it, and the graph of which folder uses which has no cycle;
  3. every grader include names a header that exists;
  4. no cycle among the grader's modules (a module is name.c with name.h), such as
     a.h including b.h while b.c includes a.h; a header with no .c of its own (shared
     types, a folder's private header) counts as part of each module that includes it.

Prints one "ok ..." line per check passed; exits 1 with every violation found, else 0.
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def makefile_layers(root):
    """The words of GRADER_LAYERS in root/Makefile (continuation lines joined)."""
    text = open(os.path.join(root, "Makefile")).read().replace("\\\n", " ")
    found = re.search(r"^GRADER_LAYERS\s*:?=(.*)$", text, re.MULTILINE)
    if not found:
        sys.exit("check_layers: the Makefile defines no GRADER_LAYERS")
    return found.group(1).split()


def grader_files(grader):
    """Every .c and .h under grader/, as paths relative to it."""
    found = []
    for folder, _, names in os.walk(grader):
        for name in names:
            if name.endswith((".c", ".h")):
                found.append(os.path.relpath(os.path.join(folder, name), grader))
    return sorted(found)


def module_of(path):
    """The module a file belongs to: its path without .c or .h."""
    return path[:-2]


def find_cycle(graph):
    """One cycle of the graph (node -> set of nodes) as a list of nodes, or None."""
    state = {}
    stack = []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for after in sorted(graph.get(node, ())):
            if state.get(after) == "open":
                return stack[stack.index(after):] + [after]
            if after not in state:
                cycle = visit(after)
                if cycle:
                    return cycle
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def through_headers_alone(uses, with_source):
    """The module graph with each module that is a header alone (no .c: shared types, such as a folder's
    private header) replaced by what it includes, so that its includers use those instead."""
    def reached(module, seen):
        found = set()
        for after in uses.get(module, ()):
            if after in with_source:
                found.add(after)
            elif after not in seen:
                seen.add(after)
                found |= reached(after, seen)
        return found
    return {module: reached(module, {module}) - {module} for module in uses if module in with_source}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=".", help="the repository (default: .)")
    root = parser.parse_args().root
    grader = os.path.join(root, "grader")
    layers = makefile_layers(root)
    rank = {name: index for index, name in enumerate(layers)}
    problems = []

    if len(rank) != len(layers):
        problems.append("GRADER_LAYERS names a folder twice: " + " ".join(layers))
    files = grader_files(grader)
    folders = sorted({os.path.dirname(path) for path in files if os.path.dirname(path)})
    for folder in folders:
        if folder not in rank:
            problems.append(f"grader/{folder}/ is not one of the Makefile's GRADER_LAYERS")
    for layer in layers:
        if layer not in folders:
            problems.append(f"GRADER_LAYERS names {layer}, but grader/{layer}/ holds no C file")
    if not problems:
        ok_folders = f"{len(folders)} folders of grader/ are the {len(layers)} layers, {layers[0]} the base"
    folder_uses = {}
    module_uses = {}
    for path in files:
        folder = os.path.dirname(path)
        text = open(os.path.join(grader, path), errors="replace").read()
        for included in INCLUDE.findall(text):
            if "/" not in included:
                continue  # the kit's own headers (skeleton/, engine/, tools/), below every layer
            target = included.split("/")[0]
            if target not in rank:
                problems.append(f"grader/{path} includes \"{included}\", which is in no layer")
                continue
            if not os.path.isfile(os.path.join(grader, included)):
                problems.append(f"grader/{path} includes \"{included}\", which does not exist")
                continue
            if module_of(included) != module_of(path):
                module_uses.setdefault(module_of(path), set()).add(module_of(included))
            if not folder:
                continue  # grade.c, on top of every layer
            if target != folder:
                folder_uses.setdefault(folder, set()).add(target)
            if folder in rank and rank[target] > rank[folder]:
                problems.append(f"grader/{path} (layer {folder}) includes \"{included}\" of {target}, "
                                f"a layer above it")
    cycle = find_cycle(folder_uses)
    if cycle:
        problems.append("the grader's folders use each other in a cycle: " + " -> ".join(cycle))
    cycle = find_cycle(through_headers_alone(module_uses, {module_of(path) for path in files if path.endswith(".c")}))
    if cycle:
        problems.append("the grader's files include each other in a cycle: " + " -> ".join(cycle))

    if problems:
        for problem in problems:
            print("FAIL " + problem)
        return 1
    print("ok " + ok_folders)
    base_files = [path for path in files if os.path.dirname(path) == layers[0]]
    print(f"ok the base, grader/{layers[0]}/ ({len(base_files)} files), includes no other grader folder")
    print(f"ok every grader include names an existing header of its own layer or one below it "
          f"({sum(len(uses) for uses in folder_uses.values())} folder-to-folder uses, no cycle)")
    print(f"ok the {len({module_of(path) for path in files})} modules of grader/ include each other in no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())

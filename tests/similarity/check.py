#!/usr/bin/env python3
"""Checks of the instructor's pages and of similarity results (used by tests/suites/similarity.sh).

    check.py pages OUT                  every OUT/*.html parses, its elements balance, and every link
                                        and image names a file that exists (or an id on the page)
    check.py planted OUT META THRESHOLD the planted pairs score THRESHOLD or more and are shown in
                                        similarity.html; no other pair of different families does or is
    check.py index OUT                  index.html's numbers are marks.csv's, summary.txt's and (for the
                                        checks' pass rates) those counted from each result.json
Exits 1 with a message on the first problem.
"""
import csv
import html.parser
import json
import os
import re
import sys
import urllib.parse

VOID = {"meta", "img", "br", "hr", "link", "input"}


class Page(html.parser.HTMLParser):
    """Parses a page, keeping its open elements, tags, links, ids and table cells."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.tags, self.links, self.ids, self.problems = [], [], [], set(), []
        self.tables, self.table, self.row, self.cell = {}, None, None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self.tags.append(tag)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        for name in ("href", "src"):
            if name in attrs:
                self.links.append(attrs[name])
        if tag == "table":
            self.table = attrs.get("id")
            if self.table:
                self.tables[self.table] = []
        elif tag == "tr" and self.table:
            self.row = []
        elif tag in ("td", "th") and self.row is not None:
            self.cell = []
        if tag not in VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.problems.append("</%s> closes <%s>" % (tag, self.stack[-1] if self.stack else "nothing"))
            return
        self.stack.pop()
        if tag in ("td", "th") and self.cell is not None and self.row is not None:
            self.row.append("".join(self.cell).strip())
            self.cell = None
        elif tag == "tr" and self.row is not None and self.table:
            self.tables[self.table].append(self.row)
            self.row = None
        elif tag == "table":
            self.table = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell.append(data)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def parse(path):
    page = Page()
    with open(path, encoding="utf-8") as f:  # a page that is not UTF-8 fails here
        page.feed(f.read())
    page.close()
    if page.problems:
        fail("%s: %s" % (path, page.problems[0]))
    if page.stack:
        fail("%s: <%s> never closed" % (path, page.stack[-1]))
    for forbidden in ("script", "iframe", "object", "embed", "link"):
        if forbidden in page.tags:
            fail("%s has a <%s> element" % (path, forbidden))
    return page


def check_pages(out):
    pages = [name for name in os.listdir(out) if name.endswith(".html")]
    if not pages:
        fail("no page in " + out)
    for name in pages:
        page = parse(os.path.join(out, name))
        for link in page.links:
            target = urllib.parse.urlsplit(link)
            if target.scheme or target.netloc or link.startswith("/"):
                fail("%s links outside its folder: %s" % (name, link))
            if link.startswith("#"):
                if link[1:] not in page.ids:
                    fail("%s links to #%s, which it does not have" % (name, link[1:]))
                continue
            path = os.path.normpath(os.path.join(out, urllib.parse.unquote(target.path)))
            if not path.startswith(os.path.normpath(out) + os.sep) or not os.path.isfile(path):
                fail("%s links to %s, which is not a file in %s" % (name, link, out))
    print("ok: %d page(s) parse, balance and link only to files that exist" % len(pages))


def read_pairs(out):
    with open(os.path.join(out, "similarity.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if rows[0] != ["a", "b", "score", "functions"]:
        fail("similarity.csv's header is %s" % rows[0])
    return {frozenset(row[:2]): float(row[2]) for row in rows[1:]}


def shown_pairs(out):
    page = parse(os.path.join(out, "similarity.html"))
    return {frozenset(row[2:4]) for row in page.tables.get("pairs", [])[1:]}


def check_planted(out, meta, threshold):
    threshold = float(threshold)
    scores, shown = read_pairs(out), shown_pairs(out)
    families = dict(line.strip().split(",") for line in open(os.path.join(meta, "families.txt")))
    expected = {frozenset(line.strip().split(",")) for line in open(os.path.join(meta, "expected.txt"))}
    related = {frozenset(line.strip().split(",")) for line in open(os.path.join(meta, "related.txt"))}
    for pair in sorted(expected, key=sorted):
        if scores.get(pair, 0) < threshold:
            fail("the planted pair %s scores %s, under %s" % (sorted(pair), scores.get(pair, 0), threshold))
        if pair not in shown:
            fail("the planted pair %s is not shown in similarity.html" % sorted(pair))
    for pair, score in scores.items():
        a, b = sorted(pair)
        if families[a] != families[b] and pair not in expected | related:
            if score >= threshold:
                fail("independent submissions %s and %s score %.3f, at or over %s" % (a, b, score, threshold))
            if pair in shown:
                fail("independent submissions %s and %s are shown in similarity.html" % (a, b))
    for pair in scores:
        if any(name.startswith("skeleton-") for name in pair):
            fail("an unedited skeleton matches: %s" % sorted(pair))
    print("ok: %d planted pairs found at %s or more; no independent pair there, no skeleton anywhere"
          % (len(expected), threshold))


def check_index(out):
    page = parse(os.path.join(out, "index.html"))
    with open(os.path.join(out, "marks.csv"), newline="", encoding="utf-8") as f:
        marks = list(csv.reader(f))
    summary = open(os.path.join(out, "summary.txt"), encoding="utf-8").read()

    students = page.tables["students"]
    header = students[0]
    # The page writes marks.csv's column names for people: "student id" for student_id.
    if header[:len(marks[0])] != [name.replace("_", " ") for name in marks[0]]:
        fail("the students table's header %s is not marks.csv's %s" % (header, marks[0]))
    rows = [row[:len(marks[0])] for row in students[1:]]
    if rows != marks[1:]:
        fail("the students table differs from marks.csv:\n%s\n%s" % (rows, marks[1:]))

    stage_lines = re.findall(r"^(\w+)\s+([\d.]+)\s+([\d.]+)\s+(\d+)%$", summary, re.M)
    stages = [[row[0], row[2], row[3], row[4].rstrip("%")] for row in page.tables["stages"][1:-1]]
    if stages != [list(line) for line in stage_lines]:
        fail("the stages table %s is not summary.txt's %s" % (stages, stage_lines))
    total = re.search(r"^total\s+([\d.]+)\s+([\d.]+)$", summary, re.M)
    if page.tables["stages"][-1][2:4] != [total.group(1), total.group(2)]:
        fail("the total's mean differs from summary.txt's")

    bins = re.findall(r"^\s+([\d.]+)-([\d.]+)\s+(\d+)\s", summary, re.M)
    histogram = [row[:2] for row in page.tables["histogram"][1:]]
    if histogram != [["%s-%s" % (a, b), c] for a, b, c in bins]:
        fail("the histogram %s is not summary.txt's %s" % (histogram, bins))

    failing = re.findall(r"^\s+(\d+)\s+\[(\w+)\] (.*)$", summary, re.M)
    listed = [[row[0], row[1], row[2]] for row in page.tables.get("failing", [])[1:]]
    if listed != [list(line) for line in failing]:
        fail("the failing checks %s are not summary.txt's %s" % (listed, failing))

    statuses = dict(re.findall(r"^  ([a-z-]+)\s+(\d+)$", re.split(r"\nStatus of the \d+ submissions?\n", summary)[1].split("\n\n")[0], re.M))
    if dict(page.tables["statuses"][1:]) != statuses:
        fail("the statuses %s are not summary.txt's %s" % (page.tables["statuses"][1:], statuses))

    # Pass rates, counted again from each submission's own result.json.
    passed, graded = {}, 0
    for row in marks[1:]:
        if row[marks[0].index("status")] == "grader-error":
            continue
        graded += 1
        folder = os.path.join(out, row[0] if row[0] not in ("marks.csv", "summary.txt") else row[0] + ".submission")
        result = json.load(open(os.path.join(folder, "result.json"), encoding="utf-8"))
        for stage in result["stages"]:
            for check in stage["checks"]:
                key = (stage["id"], check["name"])
                passed[key] = passed.get(key, 0) + bool(check["passed"])
    for stage, name, _id, failed, rate in page.tables["checks"][1:]:
        want = passed.get((stage, name), 0)
        if int(failed) != graded - want or rate != "%.0f%%" % (100.0 * want / graded if graded else 0):
            fail("check %s: the page says %s failed, %s passed; result.json says %d of %d passed"
                 % (name, failed, rate, want, graded))
    print("ok: index.html's marks, stages, histogram, statuses, failing checks and pass rates are the batch's")


def main(argv):
    if len(argv) == 3 and argv[1] == "pages":
        check_pages(argv[2])
    elif len(argv) == 5 and argv[1] == "planted":
        check_planted(argv[2], argv[3], argv[4])
    elif len(argv) == 3 and argv[1] == "index":
        check_index(argv[2])
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

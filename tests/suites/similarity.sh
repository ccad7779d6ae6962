#!/bin/sh
# similarity: the class pages of a batch and similarity detection.
# 1. A class generated now (tests/similarity/classes.py) from the independent
#    correct samples with planted copies (renamed variables, reordered
#    functions, changed comments and layout, neighbouring statements swapped,
#    one function copied into another student's work): every copy is found at
#    the default threshold, no two independent solutions and no two unedited
#    skeletons are.
# 2. Student code that tries to break the page stays text; the pages parse,
#    balance and link only to files that exist.
# 3. Bad input: missing folders, a file, an empty class, garbage bytes, an
#    unterminated comment, bad options.
# 4. A batch with --frames --similarity: index.html's numbers are those of
#    marks.csv and summary.txt, and its frames and links are there; without
#    --similarity the page does not link to a similarity.html it did not make.
. tests/suites/lib.sh
# The samples, assembled from build/samples (what each changes in the reference) into build/samples.
assembled_samples >/dev/null
grade=build/grade
work=$(scratch similarity)
check="python3 tests/similarity/check.py"

threshold=$($grade --help | grep -A1 "similarity.html shows a pair" | sed -n "s/.*(default \([0-9.]*\)).*/\1/p")
[ -n "$threshold" ] || fail "--help does not state the default threshold"
ok "--help states the default threshold ($threshold)"

# --- 1. Planted copies ----------------------------------------------------------
for seed in 1 2 3; do
    python3 tests/similarity/classes.py planted "$work/planted-$seed" "$seed" || fail "cannot make the planted class"
    expect_status 0 $grade --similarity "$work/planted-$seed" --out "$work/planted-$seed-out"
    # As many submissions as the class has folders (the correct samples, the planted copies, two skeletons).
    n=$(find "$work/planted-$seed" -mindepth 1 -maxdepth 1 -type d | wc -l)
    expect_output "$n submissions, $((n * (n - 1) / 2)) pairs compared"
    out=$($check planted "$work/planted-$seed-out" "$work/planted-$seed.meta" "$threshold") || fail "$out"
    $check pages "$work/planted-$seed-out" >/dev/null || fail "seed $seed: $($check pages "$work/planted-$seed-out")"
done
ok "three planted classes: $out"

# The matching functions are named, and a renamed helper is matched to its original.
grep -q '^correct-doubles,planted-one-function,1.000,raycast~raycast 100%$' "$work/planted-1-out/similarity.csv" ||
    fail "the copied function is not named: $(grep planted-one-function "$work/planted-1-out/similarity.csv")"
grep '^correct-doubles,planted-renamed,' "$work/planted-1-out/similarity.csv" | grep -q 'stretchAlongRay~[a-z]*_s[0-9]* ' ||
    fail "the renamed helper was not matched to its original"
ok "similarity.csv names the matching functions, renamed ones too"

# Swapped statements change nothing at all: the order of plain statements is taken away.
grep -q '^correct-dda,planted-swapped,1.000,raycast~raycast 100%$' "$work/planted-1-out/similarity.csv" ||
    fail "swapping neighbouring statements changed the score: $(grep planted-swapped "$work/planted-1-out/similarity.csv")"
ok "a copy with its neighbouring statements swapped scores 1.000"

# Several DIRs: two submission folders and a class; the same name in two places is told apart by path.
expect_status 0 $grade --similarity "$work/planted-1/correct-doubles" "$work/planted-1/planted-renamed" \
    "$work/planted-2" --out "$work/several"
expect_output "$(($(find "$work/planted-2" -mindepth 1 -maxdepth 1 -type d | wc -l) + 2)) submissions"
grep -q "^$work/planted-1/correct-doubles,$work/planted-1/planted-renamed,1.000," "$work/several/similarity.csv" ||
    fail "two folders given on their own were not compared by their paths: $(head -3 "$work/several/similarity.csv")"
ok "--similarity takes submission folders and class folders together; same names are told apart by path"

# The threshold is the page's: at 1 only the exact copies are shown, at 0 every listed pair.
expect_status 0 $grade --similarity "$work/planted-1" --out "$work/all" --similarity-threshold 0
rows=$(($(wc -l <"$work/all/similarity.csv") - 1))
shown=$(grep -c '<tr><td class="number"><a href="#pair-' "$work/all/similarity.html")
[ "$rows" -eq "$shown" ] || fail "at threshold 0 the page shows $shown pairs of the $rows in similarity.csv"
ok "--similarity-threshold 0 shows every pair similarity.csv lists ($rows)"

# The sample submissions: many near-copies of the reference, each with its own bug, and independent
# correct ones: none may reach the threshold, and no reference copy may match another.
expect_status 0 $grade --similarity build/samples --out "$work/samples"
python3 - "$work/samples/similarity.csv" "$threshold" <<'PY' || fail "the sample submissions flag each other"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], encoding="utf-8")))
# Three families of samples were written as variants of a few files, by one author each, so they are alike
# by construction: the 2015-layout ones, Part 2's (the reference's renderer.c, one function rewritten) and the
# functions that call each other (one delegating linalg.c, its cycle hidden a different way in each).
def family(name):
    with open("build/samples/%s/EXPECT" % name, encoding="utf-8") as f:
        part2 = any(line.strip() == "part 2" for line in f)
    if "-cycle-" in name or "-delegates-" in name:
        return "cycles"
    return "variants" if part2 or "-2015-" in name else name
high = [r for r in rows if float(r["score"]) >= float(sys.argv[2]) and family(r["a"]) != family(r["b"])]
assert not high, high
assert not [r for r in rows if "correct-reference-copy" in (r["a"], r["b"])], "a reference copy matched"
PY
grep -q 'correct-reference-copy</td><td>homogeneousVectorSubtract' "$work/samples/similarity.html" ||
    fail "similarity.html does not list the functions identical to the reference's"
ok "the sample submissions: no pair at $threshold, reference copies listed as such and never matched"

# --- 2. Hostile code stays text ----------------------------------------------------
hostile="$work/hostile"
mkdir -p "$hostile/one" "$hostile/two"
for who in one two; do
    cp build/samples/correct-doubles/*.c "$hostile/$who/"
    python3 - "$hostile/$who/raycaster.c" <<'PY'
import sys
path = sys.argv[1]
text = open(path).read()
text = text.replace("{", "{ /* </pre></td></tr></table><script>alert(1)</script> */", 1)
text = text.replace("return ray;", 'printf("</pre><script src=x>&amp;</script>\\n"); return ray;', 1)
open(path, "w").write(text + "\n/* \xe9 \x01 */\n")
PY
done
expect_status 0 $grade --similarity "$hostile" --out "$work/hostile-out"
out=$($check pages "$work/hostile-out") || fail "$out"
grep -q '&lt;/pre&gt;&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;script&gt;alert(1)&lt;/script&gt;' "$work/hostile-out/similarity.html" ||
    fail "the hostile comment is not shown as escaped text"
ok "student code with </pre><script> in comments and strings stays text; $out"

# --- 3. Bad input ------------------------------------------------------------------------
expect_status 2 $grade --similarity "$work/no-such-folder" --out "$work/bad"
expect_output "no-such-folder: not a folder (no such folder)"
expect_status 2 $grade --similarity tests/suites/lib.sh --out "$work/bad"
expect_output "not a folder (a file, not a class's archive"
mkdir -p "$work/empty-class"
expect_status 2 $grade --similarity "$work/empty-class" --out "$work/bad"
expect_output "holds no submissions"
expect_status 2 $grade --similarity "$work/planted-1"
expect_output "--similarity needs --out OUT"
expect_status 2 $grade --similarity --out "$work/bad"
expect_output "needs the folders to compare"
expect_status 2 $grade --similarity "$work/planted-1" --out "$work/bad" --similarity-threshold 1.5
expect_output "takes a score from 0 to 1"
expect_status 2 $grade --batch "$work/planted-1" --out "$work/bad" --similarity-threshold 0.5
expect_output "goes with --similarity"
expect_status 2 $grade build/samples/correct-dda --frames
expect_output "--frames goes with --batch"
ok "missing folder, a file, an empty class, no --out, no DIR, a bad threshold, stray options: one line and the right status"

odd="$work/odd"
mkdir -p "$odd/garbage" "$odd/unterminated" "$odd/unterminated-copy" "$odd/huge" "$odd/link"
cp build/samples/bad-garbage-bytes/*.c "$odd/garbage/"
head -c 4000 /dev/urandom >"$odd/garbage/renderer.c"
printf '\0\0\377{{{{{{{{{{{{(((((((\n' >>"$odd/garbage/player.c"
for copy in unterminated unterminated-copy; do
    cp build/samples/correct-static-helpers/*.c "$odd/$copy/"
    printf '\n/* never closed\nVector3f lost(void) { return HOMOGENEOUS_V3; }\n' >>"$odd/$copy/linalg.c"
    printf 'Ray half(Ray r) { return r; /* cut "in the middle\n' >>"$odd/$copy/raycaster.c"
done
cp build/samples/bad-huge-file/*.c "$odd/huge/"
cp build/samples/correct-dda/*.c "$odd/link/" && rm "$odd/link/linalg.c" && ln -s /dev/zero "$odd/link/linalg.c"
expect_status 0 $grade --similarity "$odd" --out "$work/odd-out"
grep -q '^unterminated,unterminated-copy,1.000,' "$work/odd-out/similarity.csv" ||
    fail "the copies with unterminated comments were not found: $(cat "$work/odd-out/similarity.csv")"
grep -q 'linalg.c: larger than the grader accepts, not compared' "$work/odd-out/similarity.html" ||
    fail "the huge file is not said to be left out"
grep -q 'linalg.c: a link, not compared' "$work/odd-out/similarity.html" || fail "the link is not said to be left out"
out=$($check pages "$work/odd-out") || fail "$out"
ok "garbage bytes, unterminated comments and strings, a huge file, a link to /dev/zero: compared or said why not"

# --- 4. A batch: index.html, frames, similarity ---------------------------------------------
class="$work/class"
mkdir -p "$class"
for sample in correct-doubles buggy-dot-includes-z buggy-rays-mirrored bad-syntax-error hostile-infinite-loop; do
    cp -R "build/samples/$sample" "$class/$sample"
done
cp -R "$work/planted-1/planted-renamed" "$class/o'Brien, \"Lee\" <b>#1?"
mkdir -p "$class/nothing-here" "$class/marks.csv"
cp reference/*.c "$class/marks.csv/"
expect_status 0 $grade --batch "$class" --out "$work/batch" -j 2 --frames --similarity
expect_output "Wrote $work/batch/index.html"
expect_output "Similarity: 8 submissions, 28 pairs compared, 1 at $threshold or more"
out=$($check index "$work/batch") || fail "$out"
echo "$out"
out=$($check pages "$work/batch") || fail "$out"
echo "$out"
grep -q 'href="similarity.html"' "$work/batch/index.html" || fail "index.html does not link to similarity.html"
pictures=$(grep -o '<img src="[^"]*frames/student-scene.png"' "$work/batch/index.html" | wc -l)
[ "$pictures" -eq 8 ] || fail "index.html shows $pictures students' frames, wanted 8"
grep -qF "correct-doubles,\"o'Brien, \"\"Lee\"\" <b>#1?\",1.000," "$work/batch/similarity.csv" ||
    fail "the batch's similarity missed the copy: $(cat "$work/batch/similarity.csv")"
ok "a batch with --frames --similarity: the page's numbers are the batch's, a frame per student, every link good"

# The folder named marks.csv holds the reference's own files: similarity never pairs it (the reference is taken
# out), so the class page names it among the copies of the reference, with every file it handed in.
grep -q '^marks.csv,\|,marks.csv,' "$work/batch/similarity.csv" && fail "similarity paired the reference's copy"
grep -qF '<tr><td>marks.csv</td><td class="low">all it handed in: linalg.c, player.c, raycaster.c</td></tr>' \
    "$work/batch/index.html" || fail "the class page does not list the copy of the reference: $(grep -A3 'Copies of' "$work/batch/index.html")"
sed -n '/Copies of the reference/,$p' "$work/batch/index.html" | grep -q 'nothing-here' &&
    fail "the empty submission is listed as a copy of the reference"
ok "the class page lists the submissions that hand in the reference's files as they are"

# A rerun renders no frame again (they are as new as the marks); a changed submission's are redrawn.
before=$(stat -c %Y "$work/batch/correct-doubles/frames/student-scene.png")
cp build/samples/buggy-rays-mirrored/raycaster.c "$class/correct-doubles/raycaster.c"
sleep 1
expect_status 0 $grade --batch "$class" --out "$work/batch" -j 2 --frames
[ "$(stat -c %Y "$work/batch/buggy-dot-includes-z/frames/student-scene.png")" -le "$before" ] ||
    fail "an unchanged submission's frames were rendered again"
[ "$(stat -c %Y "$work/batch/correct-doubles/frames/student-scene.png")" -gt "$before" ] ||
    fail "a changed submission's frames were not rendered again"
grep -q 'similar submissions</a> <span class="note">(from an earlier run)' "$work/batch/index.html" ||
    fail "index.html does not say that similarity.html is from an earlier run"
out=$($check index "$work/batch") || fail "after the rerun: $out"
ok "a rerun redraws only what changed; an earlier run's similarity.html is linked as such"

# --similarity reads a class exactly as --batch does: its zip, and a Canvas download's flat files; a batch's
# output folder is no class (its report folders are no submissions) and is refused.
zip_to=$(cd "$work" && pwd)/class.zip
(cd "$class" && python3 -m zipfile -c "$zip_to" *) || fail "could not zip the class"
expect_status 0 $grade --similarity "$work/class.zip" --out "$work/zip-similarity"
expect_output "Similarity: 8 submissions, 28 pairs compared, 1 at $threshold or more"
grep -qF "correct-doubles,\"o'Brien, \"\"Lee\"\" <b>#1?\",1.000," "$work/zip-similarity/similarity.csv" ||
    fail "--similarity on the class's zip missed the copy: $(cat "$work/zip-similarity/similarity.csv")"
[ -e "$work/zip-similarity/.similarity-unpacked" ] && fail "the unpacked class was left behind"
mkdir -p "$work/canvas"
for f in linalg.c player.c raycaster.c; do
    cp "build/samples/correct-doubles/$f" "$work/canvas/doejane_101_9001_$f"
    cp "$work/planted-1/planted-renamed/$f" "$work/canvas/roepat_LATE_202_9002_$f"
    cp "build/samples/buggy-rays-mirrored/$f" "$work/canvas/zedann_303_9003_$f"
done
expect_status 0 $grade --similarity "$work/canvas" --out "$work/canvas-similarity"
expect_output "Similarity: 3 submissions, 3 pairs compared"
grep -q "^doejane_101,roepat_202,1.000," "$work/canvas-similarity/similarity.csv" ||
    fail "--similarity on Canvas's flat files missed the copy: $(cat "$work/canvas-similarity/similarity.csv")"
expect_status 2 $grade --similarity "$work/batch" --out "$work/batch-similarity"
expect_output "is a batch's output folder (it holds batch.txt), not a class"
[ "$(printf '%s\n' "$OUT" | wc -l)" -eq 1 ] || fail "the refusal said more than one line: $OUT"
ok "--similarity reads a class's zip and Canvas's flat files as --batch does, and refuses a batch's output folder"

# Without --frames and --similarity: still a page, with no frames and no link to a page that is not there.
expect_status 0 $grade --batch "$class" --out "$work/plain" -j 2
out=$($check index "$work/plain") || fail "$out"
out=$($check pages "$work/plain") || fail "$out"
grep -q 'similarity.html\|<img' "$work/plain/index.html" && fail "the plain batch's page links to frames or similarity"
mkdir -p "$work/empty"
ok "a batch without the options still gets a page that parses"
expect_status 2 $grade --batch "$work/empty" --out "$work/empty-out" --similarity
expect_output "holds no submissions"
ok "an empty class is a bad DIR: one line, exit 2, with --similarity too"

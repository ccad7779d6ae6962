#!/bin/sh
# batch-shards: a class graded in slices and joined again. Shards 1/3, 2/3
# and 3/3 grade disjoint slices that together are the class, each slice the
# same on every run; --merge of the three gives the very marks.csv an
# unsharded batch writes (student ids included), whatever order the shards
# are given in, and a summary of the whole class. --merge refuses shards that
# do not fit together (one missing, one twice, another seed), and --shard and
# --merge refuse bad arguments with exit 2.
. tests/suites/lib.sh
# The samples, assembled from tests/submissions (what each changes in the reference) into build/samples.
assembled_samples >/dev/null

grade=build/grade
work=$(scratch batch-shards)
[ -x "$grade" ] || fail "no $grade; run make first"
class="$work/class"
mkdir -p "$class"
for sample in correct-reference-copy correct-dda buggy-dot-includes-z buggy-rays-mirrored buggy-raycast-longer \
              bad-syntax-error hostile-exit bad-empty buggy-setup-degrees correct-angles; do
    cp -R "build/samples/$sample" "$class/$sample"
done
mkdir -p "$class/Ana Pérez_31_assignsubmission_file_"
cp build/samples/buggy-subtract-reversed/*.c "$class/Ana Pérez_31_assignsubmission_file_/"

expect_status 0 $grade --batch "$class" --out "$work/whole" -j 2
for k in 1 2 3; do
    expect_status 0 $grade --batch "$class" --out "$work/shard-$k" --shard $k/3 -j 2
    expect_output "this is slice $k of 3"
done
python3 - "$work" <<'PY' || fail "the slices are not a partition of the class"
import csv, sys
work = sys.argv[1]
names = lambda path: [r[0] for r in list(csv.reader(open(path, newline="", encoding="utf-8")))[1:]]
whole = names(f"{work}/whole/marks.csv")
slices = [names(f"{work}/shard-{k}/marks.csv") for k in (1, 2, 3)]
assert sorted(sum(slices, [])) == sorted(whole), (slices, whole)
assert len(set(sum(slices, []))) == len(whole) == 11
assert sum(1 for s in slices if s) >= 2, slices  # eleven names do not all hash to one slice
PY
expect_status 0 $grade --batch "$class" --out "$work/shard-1-again" --shard 1/3 -j 2
cmp -s "$work/shard-1/marks.csv" "$work/shard-1-again/marks.csv" || fail "slice 1/3 differs between two runs"
ok "shards 1/3, 2/3, 3/3 grade disjoint slices that make up the class; a slice is the same on every run"

expect_status 0 $grade --merge "$work/shard-2" "$work/shard-3" "$work/shard-1" --out "$work/merged"
expect_output "Joined 3 shards"
cmp "$work/merged/marks.csv" "$work/whole/marks.csv" || fail "the merged marks.csv differs from the unsharded batch's"
grep -q "^Batch of 11 submissions" "$work/merged/summary.txt" || fail "the merged summary is not the whole class's"
grep -q "Ana Pérez_31_assignsubmission_file_,.*,31,Ana Pérez,$" "$work/merged/marks.csv" ||
    fail "the merge lost the student's id"
ok "--merge of the three shards (in any order) writes the unsharded batch's marks.csv byte for byte, and the class's summary"

# Shards of --part 2: the merge writes Part 2's columns, as the shards graded them (their batch.txt says the part).
mkdir -p "$work/class-2"
for sample in correct-reference-copy correct-dda buggy-dot-includes-z correct-angles; do
    cp -R "build/samples/$sample" "$work/class-2/$sample"
done
expect_status 0 $grade --batch "$work/class-2" --out "$work/whole-2" --part 2 -j 2
for k in 1 2; do
    expect_status 0 $grade --batch "$work/class-2" --out "$work/shard-2-$k" --part 2 --shard $k/2 -j 2
done
expect_status 0 $grade --merge "$work/shard-2-1" "$work/shard-2-2" --out "$work/merged-part-2"
head -n 1 "$work/merged-part-2/marks.csv" | grep -qx "submission,height,untextured,textured,texcol,total,status,student_id,student_name,late" ||
    fail "the merge of --part 2 shards has the header $(head -n 1 "$work/merged-part-2/marks.csv")"
cmp "$work/merged-part-2/marks.csv" "$work/whole-2/marks.csv" || fail "the merged --part 2 marks.csv differs from the batch's"
ok "--merge of --part 2 shards writes Part 2's marks.csv, the unsharded batch's byte for byte"

expect_status 1 $grade --merge "$work/shard-1" "$work/shard-2" --out "$work/merged-2"
expect_output "slice 1 of 3, but 2 folders were given"
expect_status 1 $grade --merge "$work/shard-1" "$work/shard-1" "$work/shard-3" --out "$work/merged-2"
expect_output "are both slice 1"
expect_status 0 $grade --batch "$class" --out "$work/shard-2-other-seed" --shard 2/3 --seed 9 -j 2
expect_status 1 $grade --merge "$work/shard-1" "$work/shard-2-other-seed" "$work/shard-3" --out "$work/merged-2"
expect_output "were graded differently"
expect_status 1 $grade --merge "$work/merged" --out "$work/merged-2"
expect_output "itself a merge"
expect_status 1 $grade --merge "$class" --out "$work/merged-2"
expect_output "not a batch's output folder"
expect_status 1 $grade --merge "$work/shard-1" "$work/shard-2" "$work/shard-3" --out "$work/shard-1"
expect_output "is one of the shards' folders"
ok "--merge refuses a missing slice, a slice twice, another seed, a merge, a folder that is no batch's, and --out a shard's"

for bad in 0/3 4/3 3 a/b 1/0 "1/3x"; do
    expect_status 2 $grade --batch "$class" --out "$work/bad" --shard "$bad"
done
expect_status 2 $grade --shard 1/2 build/samples/correct-reference-copy
expect_status 2 $grade --merge --out "$work/bad"
expect_status 2 $grade --merge "$work/shard-1"
ok "bad --shard and --merge arguments: exit 2"

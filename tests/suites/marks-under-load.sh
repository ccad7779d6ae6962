#!/bin/sh
# marks-under-load: the same submission and seed get the same marks on a busy machine as on an idle
# one. A stage's budget counts its probes' processor time (grading/runner.c), so a function that
# hangs loses the same cases whoever else wants the processors. Each sample whose function hangs is
# graded, then again while two more busy loops, each in a session of its own (as another user's
# jobs would be, so that the scheduler's per-session sharing cannot hide them), compete for the
# cores; the marks must be equal, stage by stage (a probe starved below a third of a core would meet the
# clock's backstop, STAGE_WALL_FACTOR, so the load is kept light). Before the budget counted processor time,
# buggy-raycast-far-edge's raycast fell from 0.11 to 0 here about every other run on an idle machine.
. tests/suites/lib.sh
work=$(scratch marks-under-load)
samples=$(assembled_samples)
grade=build/grade

busy_pids=""
stop_busy() {
    for pid in $busy_pids; do kill "$pid" 2>/dev/null; done
    busy_pids=""
}
trap stop_busy EXIT INT TERM

stage_scores() {
    python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
print(" ".join("%s=%s" % (s["id"], s["score"]) for s in d["stages"]))' "$1"
}

hanging="buggy-raycast-far-edge hostile-infinite-loop hostile-setup-loops"
for sample in $hanging; do
    [ -d "$samples/$sample" ] || fail "no sample $sample"
    $grade --format json "$samples/$sample" >"$work/$sample-first.json" || fail "$sample: grading it failed"
done

for n in 1 2; do
    # Bounded: each loop ends by itself within a minute if the trap never runs.
    setsid timeout 60 sh -c 'while :; do :; done' </dev/null >/dev/null 2>&1 &
    busy_pids="$busy_pids $!"
done
for sample in $hanging; do
    $grade --format json "$samples/$sample" >"$work/$sample-busy.json" || fail "$sample: grading it under load failed"
done
stop_busy

for sample in $hanging; do
    first=$(stage_scores "$work/$sample-first.json")
    busy=$(stage_scores "$work/$sample-busy.json")
    [ "$first" = "$busy" ] || fail "$sample: other marks on a busy machine: first $first; busy $busy"
done
ok "samples that hang get the same marks, stage by stage, with two busy loops competing for the cores ($hanging)"

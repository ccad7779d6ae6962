#!/bin/sh
# student-view: what students may see of the cases. The platforms' reports
# (Gradescope's and PrairieLearn's results.json, and a batch's results.json)
# show a check on hidden, seeded cases with its name, marks, how many cases
# failed, what went wrong (a crash, a hang) and its hint, never its inputs or
# expected values; on Gradescope the whole message goes in a test hidden from
# students, for instructors. --reveal-hidden shows everything; so do checks on
# the kit's public cases (--public-cases); the instructors' text and JSON
# reports always keep everything.
. tests/suites/lib.sh
# The samples, assembled from tests/submissions (what each changes in the reference) into build/samples.
assembled_samples >/dev/null

grade=build/grade
work=$(scratch student-view)
[ -x "$grade" ] || fail "no $grade; run make first"

for sample in buggy-raycast-longer buggy-rays-mirrored buggy-setup-degrees; do
    dir=build/samples/$sample
    $grade --format json "$dir" >"$work/$sample.json" || fail "--format json failed on $sample"
    $grade --format text "$dir" >"$work/$sample.txt" || fail "--format text failed on $sample"
    $grade --format gradescope "$dir" >"$work/$sample.gs.json" || fail "--format gradescope failed on $sample"
    $grade --format prairielearn "$dir" >"$work/$sample.pl.json" || fail "--format prairielearn failed on $sample"
    $grade --format gradescope --reveal-hidden "$dir" >"$work/$sample.gs-reveal.json" || fail "--reveal-hidden failed"
    $grade --format prairielearn --reveal-hidden "$dir" >"$work/$sample.pl-reveal.json" || fail "--reveal-hidden failed"
    python3 - "$work" "$sample" <<'PY' || fail "$sample: students see what they should not, or miss what they should"
import json, sys
work, sample = sys.argv[1:]
load = lambda suffix: json.load(open(f"{work}/{sample}{suffix}", encoding="utf-8"))
spec, gs, pl = load(".json"), load(".gs.json"), load(".pl.json")
gs_reveal, pl_reveal = load(".gs-reveal.json"), load(".pl-reveal.json")
text = open(f"{work}/{sample}.txt", encoding="utf-8").read()
full = {c["name"]: c["message"] for s in spec["stages"] for c in s["checks"] if not c["passed"]}
assert full and all("input:" in m or m.startswith("not checked") for m in full.values()), full
# The instructors' reports keep everything.
for message in full.values():
    assert message.split("\n")[0] in text, message
def inputs(message):
    return [line for line in message.split("\n") if line.startswith(("input:", "expected"))]
def hint(message):
    return [line for line in message.split("\n") if line.startswith("hint:")]
visible = {t["name"]: t["output"] for t in gs["tests"] if t["visibility"] == "visible"}
hidden = {t["name"]: t["output"] for t in gs["tests"] if t["visibility"] == "hidden"}
messages = {t["name"]: t["message"] for t in pl["tests"]}
for name, message in full.items():
    for shown in (visible[name], messages[name]):
        for line in inputs(message):
            assert line not in shown and line.split(" ", 1)[1] not in shown, (name, line, shown)
        assert "input:" not in shown and "expected " not in shown, shown
        assert hint(message) == hint(shown), (name, hint(message), shown)
        if not message.startswith("not checked"):
            assert "hidden case" in shown, shown
    if not message.startswith("not checked"):
        assert hidden[name + " (the hidden case, for instructors)"] == message
assert len(hidden) == sum(1 for m in full.values() if not m.startswith("not checked")), hidden.keys()
assert all(t["max_score"] == 0 and t["score"] == 0 for t in gs["tests"] if t["visibility"] == "hidden")
# --reveal-hidden: everything, and no tests for instructors alone.
assert {t["name"]: t["output"] for t in gs_reveal["tests"] if t["output"]} == full, "gradescope --reveal-hidden"
assert all(t["visibility"] == "visible" for t in gs_reveal["tests"])
assert {t["name"]: t["message"] for t in pl_reveal["tests"] if t["message"]} == full, "prairielearn --reveal-hidden"
# The same marks whatever is shown.
assert gs["score"] == gs_reveal["score"] == spec["score"] and pl["score"] == pl_reveal["score"]
PY
done
# A hang's words change with the machine's load, so this one is checked on its own.
$grade --format gradescope build/samples/hostile-setup-loops >"$work/loops.gs.json" || fail "--format gradescope failed"
python3 - "$work/loops.gs.json" <<'PY' || fail "students are not told their code hung, or see its inputs"
import json, sys
d = json.load(open(sys.argv[1]))
seen = [t["output"] for t in d["tests"] if t["visibility"] == "visible" and t["status"] == "failed"]
assert any("no answer" in o for o in seen) and not any("input:" in o for o in seen), seen
PY
ok "Gradescope and PrairieLearn: hidden checks show name, marks, what went wrong and the hint, no input or answer; the whole message in tests hidden from students; --reveal-hidden shows all; text and JSON keep all"

$grade --format gradescope --public-cases build/samples/buggy-raycast-longer >"$work/public.gs.json" ||
    fail "--public-cases failed"
python3 - "$work/public.gs.json" <<'PY' || fail "checks on public cases do not show everything"
import json, sys
d = json.load(open(sys.argv[1]))
failed = [t for t in d["tests"] if t["status"] == "failed" and not t["output"].startswith("not checked")]
assert failed and all("input:" in t["output"] and "expected" in t["output"] for t in failed), failed[:1]
assert all(t["visibility"] == "visible" for t in d["tests"])
PY
ok "checks on the kit's public cases (--public-cases) show their inputs and answers to students"

class="$work/class"
mkdir -p "$class"
cp -R build/samples/buggy-raycast-longer "$class/longer"
expect_status 0 $grade --batch "$class" --out "$work/out" -j 2
grep -q '"visibility": "hidden"' "$work/out/longer/results.json" || fail "a batch's results.json has no hidden tests"
grep -q 'input:' "$work/out/longer/report.txt" || fail "a batch's report.txt lost the inputs"
python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert not any("input:" in t["output"] for t in d["tests"] if t["visibility"] == "visible")
' "$work/out/longer/results.json" || fail "a batch's results.json shows hidden inputs to students"
expect_status 0 $grade --batch "$class" --out "$work/out" -j 2 --reveal-hidden
printf '%s' "$OUT" | grep -q "unchanged" && fail "--reveal-hidden did not regrade (it changes results.json)"
grep -q '"visibility": "hidden"' "$work/out/longer/results.json" && fail "--reveal-hidden still hides tests"
ok "a batch's results.json hides the hidden cases' inputs unless --reveal-hidden (which regrades); report.txt keeps them"

expect_status 2 $grade --reveal-hidden build/samples/buggy-raycast-longer
expect_status 2 $grade --public-cases --seed 5 build/samples/buggy-raycast-longer
ok "--reveal-hidden with the instructors' formats, and --public-cases with a seed: exit 2"

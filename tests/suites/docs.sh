# docs.sh - the handout and the instructors' guide cannot drift from the kit.
#
# 1. The committed figures are exactly what `make handout` renders now (the
#    renderer and the PNG encoder are deterministic), and the handout shows
#    every one of them; its Appendix D holds the viewer's --help as it is now.
# 2. The block runner itself finds a failing block, and one that exits 0 but
#    prints a Python traceback (a pipe into head), and names its line.
# 3. Every ```sh block of handout/handout.md (run inside a copy of the student
#    kit) and handout/instructors.md (run inside a copy of the repository)
#    exits 0, and every link and image in them points at a file that exists
#    (tests/docs/run_doc_commands.py).
# 4. No file of the repository cites a document it lacks (the rules are in
#    handout/contracts.md, which the code cites).
# Every part runs, whatever the others did; the suite fails if any failed.
. tests/suites/lib.sh

failures=""
note_failure() {
    echo "FAIL: $*"
    failures="$failures
  $*"
}

scratch_dir=$(scratch docs)

# --- 1. The figures ---------------------------------------------------------------
fresh="$scratch_dir/figures"
# make handout also rewrites the handout's copy of --help: here, a copy of the handout.
cp handout/handout.md "$scratch_dir/handout.md"
if make -s handout HANDOUT_FIGURE_DIR="$fresh" HANDOUT_DOCUMENT="$scratch_dir/handout.md" \
    >"$scratch_dir/make-handout.log" 2>&1; then
    if cmp -s handout/handout.md "$scratch_dir/handout.md"; then
        ok "Appendix D's copy of ./raycaster --help is the viewer's own"
    else
        note_failure "handout/handout.md's copy of ./raycaster --help is out of date: run make handout and commit it"
        diff handout/handout.md "$scratch_dir/handout.md" | head -20
    fi
    for committed in handout/figures/*.png; do
        name=$(basename "$committed")
        if [ ! -f "$fresh/$name" ]; then
            note_failure "handout/figures/$name is committed but make handout no longer renders it"
        elif ! cmp -s "$committed" "$fresh/$name"; then
            note_failure "handout/figures/$name differs from what make handout renders now: run make handout and commit it"
        fi
    done
    for rendered in "$fresh"/*.png; do
        name=$(basename "$rendered")
        [ -f "handout/figures/$name" ] || note_failure "make handout renders $name, which is not committed in handout/figures/"
        grep -q "figures/$name" handout/handout.md || note_failure "handout/handout.md never shows figures/$name"
    done
    ok "the committed figures are what make handout renders"
else
    note_failure "make handout into $fresh failed: $(tail -n 5 "$scratch_dir/make-handout.log")"
fi

# Rendering twice gives the same bytes.
again="$scratch_dir/figures-again"
if make -s handout HANDOUT_FIGURE_DIR="$again" HANDOUT_DOCUMENT="$scratch_dir/handout.md" >/dev/null 2>&1 &&
    [ -d "$fresh" ]; then
    for rendered in "$fresh"/*.png; do
        cmp -s "$rendered" "$again/$(basename "$rendered")" ||
            note_failure "rendering $(basename "$rendered") twice gave different bytes"
    done
    ok "rendering the figures twice gives the same bytes"
fi

# --- 2. The runner on a document made to fail -----------------------------------
sample="$scratch_dir/sample.md"
cat >"$sample" <<'EOF'
<!-- doc-test: context=repo -->
# A sample

```sh
test -f Makefile
```

```text
this is only shown
```

```sh
echo "this block fails" && false
```

```sh
python3 -c 'for i in range(100000): print("line", i)' | head -n 1
```
EOF
runner_out=$(python3 tests/docs/run_doc_commands.py --scratch build/test-scratch/docs/selftest "$sample" 2>&1)
runner_status=$?
printf '%s\n' "$runner_out" | sed 's/^/    /'
if [ "$runner_status" -ne 1 ]; then
    note_failure "the runner exited $runner_status on a document with a failing block (wanted 1)"
elif ! printf '%s' "$runner_out" | grep -q "sample.md:12: the sh block exited 1"; then
    note_failure "the runner did not name the failing block's line (sample.md:12)"
elif ! printf '%s' "$runner_out" | grep -q "sample.md:16: the sh block printed a Python traceback"; then
    note_failure "the runner passed a block whose pipe into head ended in a traceback (sample.md:16)"
elif ! printf '%s' "$runner_out" | grep -q "ok    .*sample.md:4 "; then
    note_failure "the runner did not run the passing block (sample.md:4)"
else
    ok "the runner runs sh blocks only and names a failing block, and one that printed a traceback, by document and line"
fi
rm -rf build/test-scratch/docs/selftest

# --- 4 (first, as it is quick). The repository stands alone ------------------------
# No file cites a document the repository lacks: the course's own contract and notes files, by any of their
# names, or the folder they came from. The rules those held are in handout/contracts.md, which the code cites.
# (The names are put together here, so that this file does not cite them itself.)
outside="SP""EC|KIT20""15|CODE""RUNNER|DESIGN-""NOTES|/work/sha""red"
cited=$(git ls-files -z 2>/dev/null | xargs -0 grep -nE "(^|[^A-Za-z_])($outside)([^A-Za-z_]|\$)" 2>/dev/null | head -5)
if [ -n "$cited" ]; then
    note_failure "files cite documents the repository lacks: $cited"
elif [ ! -f handout/contracts.md ]; then
    note_failure "handout/contracts.md, which the code cites, is missing"
else
    ok "no file cites a document the repository lacks; handout/contracts.md holds the rules the code cites"
fi

# --- 3. The documents' own commands ----------------------------------------------
# The kit's blocks run in a copy of the run's student kit (lib.sh), made by make dist as a student gets it.
if ! kit=$(student_kit docs); then
    note_failure "make dist failed, so the kit's blocks could not run"
elif python3 tests/docs/run_doc_commands.py --kit "$kit" handout/handout.md handout/instructors.md; then
    ok "every sh block of the handout and the instructors' guide ran"
else
    note_failure "some sh blocks of the documents failed, or a link is broken (above)"
fi

if [ -n "$failures" ]; then
    echo
    echo "docs: failed:$failures"
    exit 1
fi
ok "the documents are up to date"

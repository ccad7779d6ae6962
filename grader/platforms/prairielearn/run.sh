#!/bin/sh
# run.sh - the entry point of PrairieLearn's external grader, run for every
# submission. This folder is copied into the grading job as
# /grade/serverFilesCourse/raycaster-grader; the student's files are in
# /grade/student (one file-upload element per file), and the results go to
# /grade/results/results.json. The grader is built here from its sources
# first (a C compiler and make are all it needs: about 15 s on two cores),
# unless the image already holds a build. The seed, the part graded (1, 2
# or all) and the mark scheme are the files SEED, PART and SCHEME here.
# Students see each check's marks and hint, never the inputs or answers of
# the hidden cases.
#
# GRADE_ROOT stands for /grade, to try the folder elsewhere.
root=${GRADE_ROOT:-/grade}
here=$(cd "$(dirname "$0")" && pwd)
results=$root/results
mkdir -p "$results" || exit 1

# Not the student's doing: PrairieLearn marks such a submission "not
# gradable", costing no attempt. The reason (plain words, no quotes) is shown.
ungradable() {
    printf '{"gradable": false, "message": "%s"}\n' "$1" >"$results/results.json"
    echo "run.sh: $1" >&2
    exit 0
}

source=$here/raycaster
if [ ! -x "$source/build/grade" ] && [ ! -w "$source" ]; then
    # A read-only copy of the course's files: build in a scratch copy.
    cp -R "$source" "${TMPDIR:-/tmp}/raycaster-grader" || ungradable "The grader could not be copied to build it."
    source=${TMPDIR:-/tmp}/raycaster-grader
fi
grade=$source/build/grade
if [ ! -x "$grade" ]; then
    log=${TMPDIR:-/tmp}/raycaster-grader-build.log
    if ! make -C "$source" -j"$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 2)" grader >"$log" 2>&1; then
        tail -n 30 "$log" >&2
        ungradable "The grader could not be built in this image (it needs a C compiler and make). Tell your instructor."
    fi
fi
set -- --format prairielearn --seed-file "$here/SEED"
# The part the package was made for (make ... PART=1|2|all); a package without PART grades Part 1.
if [ -f "$here/PART" ]; then
    set -- "$@" --part "$(tr -d '[:space:]' <"$here/PART")"
fi
if [ -f "$here/SCHEME" ]; then
    set -- "$@" --scheme "$here/SCHEME"
fi
if "$grade" "$@" "$root/student" >"$results/results.json.partial"; then
    mv "$results/results.json.partial" "$results/results.json"
else
    rm -f "$results/results.json.partial"
    ungradable "The grader failed on this submission. Tell your instructor."
fi

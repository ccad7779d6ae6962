#!/bin/sh
# package.sh - the platform packages (make gradescope, make prairielearn).
#
#   sh grader/platforms/package.sh gradescope|prairielearn OUT SEED [PART] [SCHEME]
#
# Run from the top of the repository after make. Each package holds the
# grader's sources (raycaster/: the Makefile, skeleton/, reference/,
# grader/), the platform's scripts, and the seed, the part graded (1, 2 or
# all; 1 when not given) and the mark scheme in files of their own (SEED,
# PART, SCHEME). Before packing, the three are tried by grading the reference
# with them, so that a package never fails on its platform for a typo.
#   gradescope    OUT/gradescope-autograder.zip: setup.sh, run_autograder, SEED,
#                 PART, SCHEME and raycaster/ at the zip's root
#   prairielearn  OUT/prairielearn/raycaster-grader/: run.sh, SEED, PART, SCHEME,
#                 raycaster/ and externalGradingOptions.json, for serverFilesCourse
# OUT is dist/ unless make is given PACKAGE_DIR=...
platform=$1
out=$2
seed=$3
part=${4:-1}
scheme=$5
fail() {
    echo "make $platform: $*" >&2
    exit 1
}
case $platform in
gradescope | prairielearn) ;;
*) fail "no such platform (gradescope or prairielearn)" ;;
esac
[ -n "$seed" ] || fail "give your secret seed, a whole number: make $platform SEED=48213 (and SCHEME=FILE for a mark scheme of your own)"
case $part in
1 | 2 | all) ;;
*) fail "PART=$part: the part is 1 (linalg.c, player.c, raycaster.c), 2 (renderer.c) or all (both)" ;;
esac
[ -z "$scheme" ] || [ -f "$scheme" ] || fail "SCHEME=$scheme: no such file"
[ -x build/grade ] || fail "build/grade is missing: run make first"

stage=build/package/$platform
rm -rf "$stage" && mkdir -p "$stage/raycaster" || fail "cannot make $stage"
printf '%s\n' "$seed" >"$stage/SEED"
printf '%s\n' "$part" >"$stage/PART"
[ -z "$scheme" ] || cp "$scheme" "$stage/SCHEME" || fail "cannot copy $scheme"
set -- --seed-file "$stage/SEED" --part "$part" --format json
[ -z "$scheme" ] || set -- "$@" --scheme "$stage/SCHEME"
build/grade "$@" reference >/dev/null || fail "the seed or the scheme is refused (see above)"

# The sources as the repository has them (tracked or new, never build output).
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files --cached --others --exclude-standard -- Makefile skeleton reference grader
else
    find Makefile skeleton reference grader -type f ! -name '*.o' ! -name '*.d' ! -path skeleton/raycaster
fi | while IFS= read -r file; do
    [ -f "$file" ] || continue
    mkdir -p "$stage/raycaster/$(dirname "$file")" && cp -p "$file" "$stage/raycaster/$file" || exit 1
done || fail "cannot copy the sources"

mkdir -p "$out" || fail "cannot make $out"
if [ "$platform" = gradescope ]; then
    cp grader/platforms/gradescope/setup.sh grader/platforms/gradescope/run_autograder "$stage/" &&
        chmod 755 "$stage/setup.sh" "$stage/run_autograder" || fail "cannot copy the scripts"
    build/grader/tools/zipfolder "$out/gradescope-autograder.zip" "$stage" || fail "cannot write the zip"
    echo "wrote $out/gradescope-autograder.zip: upload it as the autograder of a Gradescope programming assignment"
else
    cp grader/platforms/prairielearn/run.sh grader/platforms/prairielearn/externalGradingOptions.json "$stage/" &&
        chmod 755 "$stage/run.sh" || fail "cannot copy the scripts"
    rm -rf "$out/prairielearn" && mkdir -p "$out/prairielearn" &&
        cp -Rp "$stage" "$out/prairielearn/raycaster-grader" || fail "cannot write $out/prairielearn"
    echo "wrote $out/prairielearn/raycaster-grader/: copy it into your course's serverFilesCourse/, and" \
         "externalGradingOptions.json's settings into the question's info.json"
fi

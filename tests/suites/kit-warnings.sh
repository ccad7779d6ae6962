#!/bin/sh
# kit-warnings: the viewers and the grader build warning-free with -Wall
# -Wextra -Werror under every compiler installed of gcc and clang: the engine
# (skeleton/engine/*.c) with the skeleton's student files and with the
# reference's, each linked into a viewer that must run, and every
# grader/**/*.c with the include folders the Makefile gives it. Everything is
# built in a scratch folder; build/'s own objects are not touched.
. tests/suites/lib.sh

scratchdir=$(scratch kit-warnings)
flags="-std=gnu99 -O2 -Wall -Wextra -Werror"
kit_includes="-Iskeleton -Iskeleton/engine -Iskeleton/tools"
# As the Makefile: every grader include names its folder ("grading/grading.h").
grader_includes="-Igrader $kit_includes"
student_files="linalg player raycaster renderer"

compilers=""
for cc in gcc clang; do
    if command -v $cc >/dev/null 2>&1; then
        compilers="$compilers $cc"
    else
        ok "($cc is not installed: skipped)"
    fi
done
[ -n "$compilers" ] || fail "neither gcc nor clang is installed"

# compile CC OUTPUT FLAGS... : fails the suite, with the compiler's words, on any diagnostic.
compile() {
    cc=$1 output=$2
    shift 2
    "$cc" "$@" -o "$output" >"$scratchdir/diagnostics" 2>&1 ||
        fail "$cc $* failed: $(head -n 20 "$scratchdir/diagnostics")"
    [ ! -s "$scratchdir/diagnostics" ] || fail "$cc $* said: $(head -n 20 "$scratchdir/diagnostics")"
}

for cc in $compilers; do
    out=$scratchdir/$cc
    mkdir -p "$out" || fail "cannot make $out"
    version=$($cc --version | head -n 1)
    for files in skeleton reference; do
        sources=""
        for name in $student_files; do sources="$sources $files/$name.c"; done
        # shellcheck disable=SC2086
        compile $cc "$out/raycaster-$files" $flags $kit_includes skeleton/engine/*.c $sources -lm
        expect_status 0 "$out/raycaster-$files" --png "$out/$files.png" --keys wwaa
        ok "$cc ($version): the engine with the $files's student files builds with $flags and runs"
    done
    # shellcheck disable=SC2086
    compile $cc "$out/unstatic" $flags -Iskeleton/tools skeleton/tools/*.c
    ok "$cc: the kit's unstatic tool builds with $flags"
    count=0
    for source in $(find grader -name '*.c' | sort); do
        object=$out/$(printf '%s' "$source" | tr / _ | sed 's/\.c$/.o/')
        # shellcheck disable=SC2086
        compile $cc "$object" $flags $grader_includes -c "$source"
        count=$((count + 1))
    done
    [ $count -gt 0 ] || fail "no grader sources found"
    ok "$cc: all $count grader/**/*.c compile with $flags"
done

# Two compilers, the same sources: both' reference viewers must draw the same frame.
set -- $compilers
if [ $# -eq 2 ]; then
    cmp -s "$scratchdir/$1/reference.png" "$scratchdir/$2/reference.png" ||
        fail "the $1 and $2 builds of the reference draw different frames"
    ok "the $1 and $2 builds of the reference draw byte-identical frames"
fi

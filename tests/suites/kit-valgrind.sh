#!/bin/sh
# kit-valgrind: valgrind's memcheck finds no errors (no invalid read or write,
# no use of an uninitialised value, no definite or indirect leak) while the
# reference viewer plays a key script and renders a PNG: every view, textures
# off and fisheye on, a custom map, --ray-scale 50, --print-state, and the
# refusals of a bad map and a bad key script; and once for the skeleton.
# Skipped, with a note, when valgrind is not installed.
. tests/suites/lib.sh

viewer=build/reference/raycaster
[ -x "$viewer" ] || fail "no $viewer; run make first"
if ! command -v valgrind >/dev/null 2>&1; then
    ok "SKIPPED: valgrind is not installed, so memcheck was not run"
    exit 0
fi
scratchdir=$(scratch kit-valgrind)
keys='wwwwwaaaaa[wd]SSddWWWW.AAD'

# memcheck STATUS ARGS...: the program exits STATUS and memcheck reports nothing.
memcheck() {
    status=$1
    shift
    log=$scratchdir/memcheck.log
    valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        --track-origins=yes --log-file="$log" "$@" >"$scratchdir/out" 2>&1
    got_status=$?
    [ $got_status -ne 99 ] || fail "memcheck found errors in '$*': $(grep -v '^==[0-9]*== *$' "$log" | head -n 30)"
    [ $got_status -eq "$status" ] || fail "'$*' under valgrind exited $got_status, wanted $status: $(head -n 5 "$scratchdir/out")"
    grep -q "ERROR SUMMARY: 0 errors" "$log" || fail "memcheck's summary for '$*': $(grep 'ERROR SUMMARY' "$log")"
    command=$*
    ok "memcheck, no errors: ${command#"$viewer" }"
}

for view in scene map both; do
    memcheck 0 "$viewer" --png "$scratchdir/$view.png" --view $view --keys "$keys"
done
memcheck 0 "$viewer" --png "$scratchdir/flat.png" --view scene --keys "t${keys}f"
memcheck 0 "$viewer" --png "$scratchdir/custom.png" --map tests/maps/good-custom.txt --keys "$keys"
memcheck 0 "$viewer" --png "$scratchdir/crlf.png" --map tests/maps/good-comments-crlf.txt --view map --ray-scale 50
memcheck 0 "$viewer" --print-state --keys "$keys"
memcheck 2 "$viewer" --png "$scratchdir/refused.png" --map tests/maps/bad-garbage.bin
memcheck 2 "$viewer" --png "$scratchdir/refused.png" --keys "ww[wa"
memcheck 1 "$viewer" --png "$scratchdir/no-such-directory/frame.png"
memcheck 0 build/skeleton/raycaster --png "$scratchdir/skeleton.png" --keys "$keys" --ray-scale 50

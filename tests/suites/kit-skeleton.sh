#!/bin/sh
# kit-skeleton: the unedited skeleton is what a student starts from, so it must
# build and run before any TODO is done. build/skeleton/raycaster renders every
# view headless (with and without a key script, with --ray-scale 50) without
# crashing; and skeleton/ alone, copied to a scratch folder with nothing else
# of the repository, builds ./raycaster with `make` and renders too.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

viewer=build/skeleton/raycaster
[ -x "$viewer" ] || fail "no $viewer; run make first"
scratchdir=$(scratch kit-skeleton)

# renders VIEWER TAG [decode]: every view, three ways, exit 0 each time; with
# "decode", each PNG must decode to an image of the right size.
renders() {
    for view in scene map both; do
        size=640x480
        [ $view = both ] && size=1280x480
        n=0
        for keys in "" "wwwwwaaaaa[wd]SSddtf." ""; do
            n=$((n + 1))
            png="$scratchdir/$2-$view-$n.png"
            if [ $n -eq 3 ]; then
                expect_status 0 "$1" --png "$png" --view $view --keys "wwwwwaaaaa" --ray-scale 50
            else
                expect_status 0 "$1" --png "$png" --view $view --keys "$keys"
            fi
            if [ "${3:-}" = decode ]; then
                result=$("$python" tests/kit/png_pixels.py --size $size "$png") || fail "$2, --view $view: $result"
            fi
        done
        ok "$2: --view $view renders${3:+ a $size PNG} plain, after a key script, and with --ray-scale 50"
    done
}

renders "$viewer" built decode
expect_status 0 "$viewer" --print-state --keys wwwww
expect_output "playerPos 160.0000 185.0000"
ok "$viewer: walking works before any stage is done (the movement is the engine's)"

# skeleton/ on its own: a copy in a folder with nothing else around it.
kit=$scratchdir/alone/skeleton
mkdir -p "$scratchdir/alone" || fail "cannot make $scratchdir/alone"
cp -R skeleton "$kit" || fail "cannot copy skeleton/"
[ -z "$(find "$kit" -name '*.o' -o -name raycaster -type f)" ] ||
    fail "skeleton/ holds build products: $(find "$kit" -name '*.o' -o -name raycaster -type f)"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS -u MFLAGS make) >"$scratchdir/make.log" 2>&1 || fail "cd skeleton && make failed: $(tail -n 20 "$scratchdir/make.log")"
[ -x "$kit/raycaster" ] || fail "cd skeleton && make did not build ./raycaster"
grep -i 'warning' "$scratchdir/make.log" && fail "cd skeleton && make gave warnings (see $scratchdir/make.log)"
grep -n -e '\.\./' -e "$(pwd)" "$scratchdir/make.log" &&
    fail "cd skeleton && make reached outside the skeleton folder (see $scratchdir/make.log)"
ok "cd skeleton && make builds ./raycaster from the skeleton folder alone, without warnings"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS -u MFLAGS make) >"$scratchdir/make-again.log" 2>&1 || fail "a second make failed"
grep -q "up to date\|Nothing to be done" "$scratchdir/make-again.log" ||
    fail "a second make rebuilt something: $(cat "$scratchdir/make-again.log")"
ok "a second make has nothing to do"

renders "$kit/raycaster" "skeleton-alone"
for png in "$scratchdir"/built-*.png; do
    cmp -s "$png" "$scratchdir/skeleton-alone-${png#"$scratchdir"/built-}" ||
        fail "the skeleton folder's ./raycaster drew ${png#"$scratchdir"/built-} differently from $viewer"
done
ok "the skeleton folder's ./raycaster draws byte-identical frames to $viewer"
(cd "$kit" && env -u MAKELEVEL -u MAKEFLAGS -u MFLAGS make clean) >/dev/null 2>&1 || fail "make clean failed"
[ ! -e "$kit/raycaster" ] && [ -z "$(find "$kit" -name '*.o')" ] || fail "make clean left build products behind"
ok "make clean removes ./raycaster and the objects"

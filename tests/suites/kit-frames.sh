#!/bin/sh
# kit-frames: the reference viewer's frames are deterministic and have not
# changed. Every frame listed in tests/kit/expected-frames.txt is rendered
# twice with --png; the two files must be byte-identical, and the decoded
# pixels must hash to the stored checksum. After a deliberate rendering
# change, tests/kit/update-expected-frames.sh rewrites the checksums.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

viewer=build/reference/raycaster
list=tests/kit/expected-frames.txt
[ -x "$viewer" ] || fail "no $viewer; run make first"
[ -f "$list" ] || fail "no $list"
scratchdir=$(scratch kit-frames)

for view in scene map both; do
    grep -q "^[a-z0-9-]* [0-9x]* [0-9a-f]\{64\} --view $view\$" "$list" ||
        fail "$list has no checksum of the plain '--view $view' frame"
done
ok "$list holds the plain scene, map and both frames"

frames=0
while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in '#'* | '') continue ;; esac
    # shellcheck disable=SC2086 # the arguments are words without blanks
    set -- $line
    name=$1 size=$2 stored=$3
    shift 3
    expect_status 0 "$viewer" --png "$scratchdir/$name-1.png" "$@"
    expect_status 0 "$viewer" --png "$scratchdir/$name-2.png" "$@"
    cmp -s "$scratchdir/$name-1.png" "$scratchdir/$name-2.png" ||
        fail "$name: two runs of '$viewer --png FILE $*' wrote different files ($scratchdir/$name-1.png, $scratchdir/$name-2.png)"
    result=$("$python" tests/kit/png_pixels.py --size "$size" "$scratchdir/$name-1.png") ||
        fail "$name: the PNG does not decode: $result"
    actual=${result%% *}
    [ "$actual" = "$stored" ] ||
        fail "$name: the pixels of '$viewer --png FILE $*' hash to $actual, $list says $stored;" \
             "if the rendering changed on purpose, run tests/kit/update-expected-frames.sh and review the diff"
    ok "$name ($size, $*): two runs byte-identical, pixels match the stored checksum"
    frames=$((frames + 1))
done <"$list"
[ "$frames" -ge 6 ] || fail "only $frames frames in $list"
repeated=$(grep -v '^#' "$list" | awk 'NF >= 3 { print $3 }' | sort | uniq -d)
[ -z "$repeated" ] || fail "two frames of $list have the same pixels ($repeated): a key script that changes nothing?"
ok "$frames frames checked, each different from every other"

#!/bin/sh
# update-expected-frames.sh - re-renders every frame listed in
# tests/kit/expected-frames.txt with the reference viewer and writes the new
# pixel checksums into it, one line a frame, so that a deliberate change in
# the rendering is a reviewable diff. Comments, order and arguments are kept;
# only the SIZE and SHA256 fields are rewritten.
#
#   make && tests/kit/update-expected-frames.sh && git diff tests/kit/expected-frames.txt
#
# The frames it rendered stay in build/test-scratch/expected-frames/NAME.png
# for a look before committing. RAYCASTER=PATH renders with another binary.
cd "$(dirname "$0")/../.." || exit 1
viewer=${RAYCASTER:-build/reference/raycaster}
list=tests/kit/expected-frames.txt
out=build/test-scratch/expected-frames

[ -x "$viewer" ] || { echo "update-expected-frames: no $viewer; run make first" >&2; exit 1; }
if [ -z "${RAYCASTER:-}" ]; then
    stale=$(find skeleton reference -name '*.[ch]' -newer "$viewer" | head -n 1)
    [ -z "$stale" ] || { echo "update-expected-frames: $stale is newer than $viewer; run make first" >&2; exit 1; }
fi
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] ||
    { echo "update-expected-frames: python3 is not installed" >&2; exit 1; }
rm -rf "$out"
mkdir -p "$out" || exit 1

new="$out/expected-frames.txt"
changed=0
while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in
    '#'* | '')
        printf '%s\n' "$line" >>"$new"
        continue
        ;;
    esac
    # shellcheck disable=SC2086 # the arguments are words without blanks, split on purpose
    set -- $line
    name=$1 oldsize=$2 oldsum=$3
    shift 3
    png="$out/$name.png"
    "$viewer" --png "$png" "$@" || { echo "update-expected-frames: $name: $viewer --png $png $* failed" >&2; exit 1; }
    result=$("$python" tests/kit/png_pixels.py "$png") || { echo "update-expected-frames: $result" >&2; exit 1; }
    set -- $line
    shift 3
    sum=${result%% *}
    size=${result#* }
    size=${size%% *}
    printf '%s %s %s %s\n' "$name" "$size" "$sum" "$*" >>"$new"
    if [ "$sum" = "$oldsum" ] && [ "$size" = "$oldsize" ]; then
        echo "same     $name"
    else
        echo "changed  $name: $oldsize $oldsum -> $size $sum"
        changed=$((changed + 1))
    fi
done <"$list"

cp "$new" "$list" || exit 1
echo "$changed frame(s) changed in $list; the new frames are in $out/"

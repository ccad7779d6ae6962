#!/bin/sh
# kit-maps: --map FILE. Every kind of bad map is refused with exit 2 and a
# one-line message naming the file, and the line and column where one applies,
# never with a crash and never with a frame written; a good custom map and a
# map with comments, blank lines, trailing blanks and CRLF line ends load and
# render.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

viewer=build/reference/raycaster
maps=tests/maps
[ -x "$viewer" ] || fail "no $viewer; run make first"
scratchdir=$(scratch kit-maps)

# refused MAP WHERE PHRASE: the map must be refused with exit 2, no frame, and
# one line "raycaster: WHERE: ..." holding PHRASE; WHERE is FILE, FILE:LINE or
# FILE:LINE:COLUMN, so a message that names no line (or the wrong one) fails.
refused() {
    map=$1 where=$2 phrase=$3
    rm -f "$scratchdir/refused.png"
    expect_status 2 "$viewer" --map "$map" --png "$scratchdir/refused.png"
    [ "$(printf '%s\n' "$OUT" | wc -l)" -eq 1 ] || fail "--map $map: the message is not one line: $OUT"
    case "$OUT" in
    "raycaster: $where: "*"$phrase"*) ;;
    *) fail "--map $map: expected 'raycaster: $where: ...$phrase...', got: $OUT" ;;
    esac
    [ ! -e "$scratchdir/refused.png" ] || fail "--map $map: a frame was written for a refused map"
    ok "--map $map: exit 2, ${OUT#raycaster: }"
}

refused $maps/bad-too-few-rows.txt $maps/bad-too-few-rows.txt:9 "has 9 rows; it needs 10"
refused $maps/bad-too-many-rows.txt $maps/bad-too-many-rows.txt:11:1 "too many rows"
refused $maps/bad-row-too-long.txt $maps/bad-row-too-long.txt:5:11 "row is 11 cells long"
refused $maps/bad-row-too-short.txt $maps/bad-row-too-short.txt:7:10 "row is 9 cells long"
refused $maps/bad-open-border.txt $maps/bad-open-border.txt:6:10 "border is open"
refused $maps/bad-no-player.txt $maps/bad-no-player.txt "no P"
refused $maps/bad-two-players.txt $maps/bad-two-players.txt:8:8 "a second P (the first is at line 3, column 3)"
refused $maps/bad-unknown-character.txt $maps/bad-unknown-character.txt:5:8 "unknown character 'X'"
refused $maps/bad-garbage.bin $maps/bad-garbage.bin:1:1 "unknown byte 0x89"
refused $maps/bad-empty.txt $maps/bad-empty.txt "has 0 rows"
refused $maps/no-such-map.txt $maps/no-such-map.txt "cannot open"
refused $maps $maps "cannot read"

# The same refusals in the other modes: the map is checked before anything starts.
expect_status 2 "$viewer" --map $maps/bad-open-border.txt --print-state
expect_output "bad-open-border.txt:6:10:"
expect_status 2 "$viewer" --map $maps/bad-two-players.txt --bench 1
expect_output "bad-two-players.txt:8:8:"
expect_status 2 "$viewer" --map $maps/bad-garbage.bin </dev/null
expect_output "bad-garbage.bin:1:1:"
ok "a bad map is refused the same way with --print-state, --bench and with no mode"

# A good custom map: P at row 2, column 7 puts the player at the centre of that cell.
expect_status 0 "$viewer" --map $maps/good-custom.txt --print-state
expect_output "playerPos 480.0000 160.0000"
for view in scene map both; do
    expect_status 0 "$viewer" --map $maps/good-custom.txt --view $view --keys wwwwwaaaaa \
        --png "$scratchdir/custom-$view.png"
    OUT=$("$python" tests/kit/png_pixels.py "$scratchdir/custom-$view.png") || fail "custom map, $view: $OUT"
done
expect_status 0 "$viewer" --png "$scratchdir/default-both.png"
custom=$("$python" tests/kit/png_pixels.py "$scratchdir/custom-both.png") || fail "$custom"
default=$("$python" tests/kit/png_pixels.py "$scratchdir/default-both.png") || fail "$default"
[ "${custom%% *}" != "${default%% *}" ] || fail "the custom map drew the same frame as the built-in map"
ok "$maps/good-custom.txt loads (player at 480,160) and renders every view, unlike the built-in map"

# The built-in map written out with comments, blank lines, trailing blanks and CRLF ends.
grep -q "$(printf '\r')\$" $maps/good-comments-crlf.txt || fail "$maps/good-comments-crlf.txt has lost its CRLF line ends"
grep -q '^;' $maps/good-comments-crlf.txt || fail "$maps/good-comments-crlf.txt has no comment"
expect_status 0 "$viewer" --map $maps/good-comments-crlf.txt --print-state
expect_output "playerPos 160.0000 160.0000"
expect_status 0 "$viewer" --map $maps/good-comments-crlf.txt --png "$scratchdir/crlf-both.png"
cmp -s "$scratchdir/crlf-both.png" "$scratchdir/default-both.png" ||
    fail "$maps/good-comments-crlf.txt (the built-in map) did not draw the built-in map's frame"
ok "$maps/good-comments-crlf.txt loads and draws exactly the built-in map's frame"

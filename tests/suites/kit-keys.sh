#!/bin/sh
# kit-keys: key scripts move and turn the player as the handout says, seen
# through --print-state (playerPos, playerDir, viewplaneDir after the script).
# The map is the built-in one: the player starts at (160, 160) facing south,
# (0, 1), with the viewplane pointing to its right, (-1, 0); y grows south.
. tests/suites/lib.sh

viewer=build/reference/raycaster
[ -x "$viewer" ] || fail "no $viewer; run make first"

# repeat N TEXT: TEXT N times.
repeat() {
    awk -v n="$1" -v t="$2" 'BEGIN { s = ""; for (i = 0; i < n; i++) s = s t; print s }'
}

# state KEYS [VIEWER]: plays the script; sets px py dx dy vx vy.
state() {
    keys=$1
    expect_status 0 "${2:-$viewer}" --print-state --keys "$keys"
    STATE=$OUT
    # shellcheck disable=SC2046 # six numbers, split on purpose
    set -- $(printf '%s\n' "$OUT" | awk '
        $1 == "playerPos" { p = $2 " " $3 }
        $1 == "playerDir" { d = $2 " " $3 }
        $1 == "viewplaneDir" { v = $2 " " $3 }
        END { if (p != "" && d != "" && v != "") print p, d, v }')
    [ $# -eq 6 ] || fail "--print-state --keys '$keys' did not print playerPos, playerDir and viewplaneDir: $STATE"
    px=$1 py=$2 dx=$3 dy=$4 vx=$5 vy=$6
}

# near WHAT GOT WANTED TOLERANCE
near() {
    awk -v a="$2" -v b="$3" -v t="$4" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }' ||
        fail "$1 is $2, expected $3 (within $4); the state was: $(echo $STATE)"
}

# pose WHAT PX PY DX DY VX VY: the state is this, positions within 0.001 and directions within 0.0001.
pose() {
    near "$1: playerPos.x" "$px" "$2" 0.001
    near "$1: playerPos.y" "$py" "$3" 0.001
    near "$1: playerDir.x" "$dx" "$4" 0.0001
    near "$1: playerDir.y" "$dy" "$5" 0.0001
    near "$1: viewplaneDir.x" "$vx" "$6" 0.0001
    near "$1: viewplaneDir.y" "$vy" "$7" 0.0001
    ok "$1: playerPos ($px, $py), playerDir ($dx, $dy), viewplaneDir ($vx, $vy)"
}

# One turn is PLAYER_ROT_SPEED, 3 degrees.
sin3=0.052336
cos3=0.998630

state ""
pose "no keys: the start" 160 160 0 1 -1 0
state "....."
pose "five '.' frames: nothing moves" 160 160 0 1 -1 0
state wwwww
pose "w x5: 5 units a frame forward, south" 160 185 0 1 -1 0
state sssss
pose "s x5: back, north" 160 135 0 1 -1 0
state WWWWW
pose "W x5: running, 10 units a frame" 160 210 0 1 -1 0
state SS
pose "S x2: running back" 160 140 0 1 -1 0

state a
pose "a: turns left 3 degrees; facing south, left is east, so playerDir.x > 0" 160 160 $sin3 $cos3 -$cos3 $sin3
awk -v x="$dx" 'BEGIN { exit !(x > 0) }' || fail "after a, playerDir.x is $dx, not positive"
state d
pose "d: turns right, toward the west" 160 160 -$sin3 $cos3 -$cos3 -$sin3
state A
pose "A: running turns twice, 6 degrees (the 2015 kit's updatePlayer)" 160 160 0.104528 0.994522 -0.994522 0.104528
state "$(repeat 30 a)"
pose "a x30: a quarter turn left, facing east" 160 160 1 0 0 1
state "$(repeat 60 d)"
pose "d x60: a half turn, facing north" 160 160 0 -1 1 0
state "$(repeat 120 a)"
pose "a x120: a full turn brings the directions back" 160 160 0 1 -1 0
state "$(repeat 120 d)"
pose "d x120: a full turn the other way too" 160 160 0 1 -1 0
state "ad"
pose "a then d: back where it started" 160 160 0 1 -1 0
state "[ad]"
pose "[ad]: both turns in one frame cancel" 160 160 0 1 -1 0
state "[wa]"
pose "[wa]: turn, then walk along the new direction" 160.2617 164.9932 $sin3 $cos3 -$cos3 $sin3
state "[ws]"
pose "[ws]: forward and back cancel" 160 160 0 1 -1 0
state "wwwwwaaaaa"
pose "wwwwwaaaaa: walks to (160, 185), then turns 15 degrees left" 160 185 0.258819 0.965926 -0.965926 0.258819
state "tftf"
pose "t and f take a frame each and do not move the player" 160 160 0 1 -1 0

# Walls: the player is a box PLAYER_SIZE (20) across. As in the 2015 kit, a
# step that would make it touch a wall is not taken (clipMovement), so it stops
# at the last whole step clear of the face. South of the start, the wall cell
# (7, 2) has its face at y = 448: from y 160 in steps of 5 the last clear one is
# 435 (its edge at 445), in running steps of 10 it is 430. West, the border's
# face is at x = 64: the last clear step is x 75.
state "$(repeat 60 w)"
pose "w x60: stops at the last step clear of the wall at y 448" 160 435 0 1 -1 0
state "$(repeat 30 W)"
pose "W x30: running stops at its own last clear step" 160 430 0 1 -1 0
state "$(repeat 30 d)$(repeat 40 w)"
near "d x30 w x40: playerDir.x" "$dx" -1 0.0001
near "d x30 w x40: playerPos.x" "$px" 75 0.01
near "d x30 w x40: playerPos.y" "$py" 160 0.01
ok "d x30 w x40: facing west, stops short of the border at x 64: ($px, $py)"
state "$(repeat 60 s)"
pose "s x60: backing north stops short of the border at y 64" 160 75 0 1 -1 0
state "$(repeat 60 w)$(repeat 10 a)wwww"
pose "at the wall, turned 30 degrees: each step slides east by its x part, 2.5" 170 435 0.5 0.866025 -0.866025 0.5
state "$(repeat 60 w)$(repeat 10 w)$(repeat 20 s)"
pose "after the wall, walking still works both ways" 160 335 0 1 -1 0

# The skeleton: walking is the engine's and works at once; turning is stage 3's.
state wwwww build/skeleton/raycaster
pose "skeleton, w x5: walks as the reference does" 160 185 0 1 -1 0
state aaaaa build/skeleton/raycaster
pose "skeleton, a x5: rotatePlayer is a stub, so nothing turns" 160 160 0 1 -1 0

# Bad scripts: exit 2 and a message naming the position, before anything is drawn.
scratchdir=$(scratch kit-keys)
# bad KEYS PHRASE
bad() {
    rm -f "$scratchdir/bad.png"
    expect_status 2 "$viewer" --keys "$1" --png "$scratchdir/bad.png"
    expect_output "$2"
    [ ! -e "$scratchdir/bad.png" ] || fail "--keys '$1': a frame was written for a bad key script"
    ok "--keys '$1': exit 2, $OUT"
}
bad x "'x' at position 1 is not a key"
bad wwwx "'x' at position 4 is not a key"
bad "[" "'[' at position 1 is never closed"
bad "ww[wa" "'[' at position 3 is never closed"
bad "w]" "']' at position 2 closes nothing"
# A nested '[' is refused at its position. (The engine words it "is never
# closed", which is wrong for [w[a]]; reported, not asserted.)

bad "[w[a]]" "'[' at position 3 opens a group inside a group"
bad "[wq]" "'q' at position 3 is not a key"
bad "w w" "byte 0x20 at position 2 is not a key"
expect_status 2 "$viewer" --keys x --print-state
expect_output "position 1"
[ -z "$(printf '%s\n' "$OUT" | grep playerPos)" ] || fail "--keys x --print-state printed a state"
ok "--keys x --print-state: exit 2 and no state printed"

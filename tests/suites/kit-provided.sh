#!/bin/sh
# kit-provided: the provided API is the 2015 kit's (handout/contracts.md, section 3). The
# 373gfx calls draw headless and survive any argument (tests/unit/gfx_test.c);
# the tile lookups give the 2015 cells inside the world and off-map cells for
# NaN or huge vectors, and the movement keeps the 2015 rules with the '>='
# fix (tests/unit/provided_test.c): both under AddressSanitizer and UBSan when
# the compiler has them. The headers declare every function of kit_api.def
# with its listed signature and every provided name (api_matches_headers.c).
# The unstatic rewrite blanks exactly the static words it must (linkage_test.c).
. tests/suites/lib.sh

scratchdir=$(scratch kit-provided)
cc=${CC:-cc}
includes="-Iskeleton -Iskeleton/engine -Iskeleton/tools"
pick_sanitizers "$scratchdir"

unit gfx_test skeleton/engine/gfx.c
unit provided_test skeleton/engine/grid.c skeleton/engine/globals.c skeleton/engine/player_given.c \
    skeleton/engine/linalg_given.c skeleton/engine/guard.c

# shellcheck disable=SC2086
"$cc" -std=gnu99 -Wall -Wextra -Werror $includes -c -o "$scratchdir/api.o" tests/unit/api_matches_headers.c \
    >"$scratchdir/api.log" 2>&1 || fail "the headers and kit_api.def disagree: $(head -n 20 "$scratchdir/api.log")"
ok "the headers declare every function of kit_api.def with its signature, and every provided name"
# The same file must fail when they disagree: a copy of the list with one signature changed.
mkdir -p "$scratchdir/changed"
sed 's/PART1_FUNCTION(FN_SCALE, homogeneousVectorScale, LINALG, LINALG, VECTOR_AND_SCALAR_TO_VECTOR, Vector3f, (Vector3f v, float s))/PART1_FUNCTION(FN_SCALE, homogeneousVectorScale, LINALG, LINALG, VECTOR_AND_SCALAR_TO_VECTOR, Vector3f, (Vector3f v, double s))/' \
    skeleton/tools/kit_api.def >"$scratchdir/changed/kit_api.def"
cmp -s skeleton/tools/kit_api.def "$scratchdir/changed/kit_api.def" && fail "the sed did not change the list"
# shellcheck disable=SC2086
"$cc" -std=gnu99 -I"$scratchdir/changed" $includes -c -o "$scratchdir/api-changed.o" tests/unit/api_matches_headers.c \
    >/dev/null 2>&1 && fail "a list whose signature differs from the header still compiled"
ok "a list entry whose signature differs from the header's does not compile"

unit linkage_test skeleton/tools/linkage.c

#!/bin/sh
# png-decoder: the grader's PNG decoder (grader/compare/png_decode.c, with
# the inflater grader/core/inflate.c, which the comparison and the kit's make
# compare read stored frames with) against
# fixtures made independently by python's zlib, broken files that must be
# refused, round trips through the encoder, and a seeded mutation fuzz run,
# under AddressSanitizer when the compiler has it.
. tests/suites/lib.sh
work=$(scratch png-decoder)
CC=${CC:-cc}
python3 tests/png_make_fixtures.py "$work/fixtures" >"$work/fixtures.log" 2>&1 || fail "making the fixtures failed: $(tail -3 "$work/fixtures.log")"
ok "fixtures: $(ls "$work/fixtures" | grep -c '\.png$') PNGs made by python's zlib"
$CC -std=gnu99 -O2 -Wall -Wextra -Werror -Iskeleton/engine -Igrader tests/unit/png_decode_test.c \
    grader/compare/png_decode.c grader/core/inflate.c skeleton/engine/png.c -o "$work/png_decode_test" ||
    fail "the decoder test does not build warning-free"
"$work/png_decode_test" "$work/fixtures" >"$work/run.log" 2>&1 || fail "the decoder test failed: $(tail -5 "$work/run.log")"
ok "round trips, fixtures and refusals: $(tail -1 "$work/run.log")"
if $CC -fsanitize=address,undefined -x c -o "$work/probe-asan" - <<'C' 2>/dev/null && "$work/probe-asan"; then
int main(void) { return 0; }
C
    $CC -std=gnu99 -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -Iskeleton/engine -Igrader \
        tests/unit/png_decode_test.c grader/compare/png_decode.c grader/core/inflate.c skeleton/engine/png.c \
        -o "$work/png_decode_asan" ||
        fail "the sanitizer build failed"
    ASAN_OPTIONS=detect_leaks=1 "$work/png_decode_asan" "$work/fixtures" -n 20000 >"$work/asan.log" 2>&1 ||
        fail "the decoder failed under the sanitizers: $(tail -8 "$work/asan.log")"
    ok "20000 mutants decoded or refused under AddressSanitizer and UBSan, no report"
else
    ok "(no sanitizer runtime here: the sanitizer run is skipped)"
fi

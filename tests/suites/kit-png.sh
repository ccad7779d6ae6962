#!/bin/sh
# kit-png: the engine's PNG encoder. tests/unit/png_roundtrip.c (built here,
# warning-free, against skeleton/engine/png.c) writes test images with their
# expected pixels and checks the encoder's error paths; tests/png_decode.py
# decodes every image independently of the C code and compares the pixels.
. tests/suites/lib.sh
# The interpreter itself, not a wrapper that looks it up on every call (a pyenv shim costs a second under load).
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -n "$python" ] || fail "python3 is not installed"

cc=${CC:-cc}
scratchdir=$(scratch kit-png)
binary=$scratchdir/png_roundtrip
images=$scratchdir/images
mkdir -p "$images" || fail "cannot make $images"

expect_status 0 $cc -std=gnu99 -O2 -Wall -Wextra -Werror -Iskeleton/engine \
    tests/unit/png_roundtrip.c skeleton/engine/png.c -o "$binary"
ok "png_roundtrip builds with $cc -std=gnu99 -Wall -Wextra -Werror"

expect_status 0 "$binary" "$images"
printf '%s\n' "$OUT" | sed 's/^/    /'
expect_output "all png checks passed"
ok "png_roundtrip wrote its images and the encoder's error paths hold"

count=$(ls "$images"/*.png | wc -l)
[ "$count" -ge 7 ] || fail "png_roundtrip wrote $count images, expected at least 7"
others=$(find "$images" -type f ! -name '*.png' ! -name '*.rgb')
[ -z "$others" ] || fail "png_roundtrip left other files behind: $others"

expect_status 0 "$python" tests/png_decode.py "$images"
printf '%s\n' "$OUT" | sed 's/^/    /'
printf '%s\n' "$OUT" | grep -q '^FAIL' && fail "png_decode.py: $OUT"
[ "$(printf '%s\n' "$OUT" | grep -c '^ok ')" -eq "$count" ] || fail "png_decode.py did not check all $count images"
ok "png_decode.py decoded all $count images back to the pixels they were made from"

# tests/kit/png_pixels.py (which the frame checksums use) agrees with the .rgb files.
hashes=$("$python" tests/kit/png_pixels.py "$images"/*.png) || fail "png_pixels.py: $hashes"
mismatches=$(printf '%s\n' "$hashes" | "$python" -c '
import hashlib, sys
for line in sys.stdin:
    digest, size, png = line.split()
    with open(png[:-4] + ".rgb", "rb") as f:
        expected = hashlib.sha256(f.read()[8:]).hexdigest()
    if digest != expected:
        print("%s hashes to %s, its .rgb pixels to %s" % (png, digest, expected))
')
[ -z "$mismatches" ] || fail "png_pixels.py: $mismatches"
ok "tests/kit/png_pixels.py hashes every image to the hash of its expected pixels"

# The checker must be able to fail: a PNG whose pixels differ from its .rgb.
bad=$scratchdir/corrupt
mkdir -p "$bad" || fail "cannot make $bad"
cp "$images/noise_97x31.png" "$images/noise_97x31.rgb" "$bad/" || fail "cannot copy the noise image"
"$python" - "$bad/noise_97x31.rgb" <<'PY' || fail "cannot corrupt the .rgb file"
import sys
path = sys.argv[1]
data = bytearray(open(path, "rb").read())
data[8 + 100] ^= 0xFF
open(path, "wb").write(bytes(data))
PY
expect_status 1 "$python" tests/png_decode.py "$bad"
expect_output "FAIL noise_97x31"
ok "png_decode.py reports an image whose pixels differ (${OUT#FAIL })"

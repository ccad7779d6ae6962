#!/bin/sh
# inflate: the grader's one DEFLATE decoder (grader/core/inflate.c), which
# unpacks class downloads (zip, tar.gz) and the comparison's PNG frames, on
# its own: hand-written streams of every block type and every kind of damage,
# the cap a zip bomb stops at, a sink that stops, the streams python's zlib
# writes at every level and strategy, and random bit flips and cuts of valid
# streams (tests/unit/inflate_test.c), under AddressSanitizer and UBSan when
# the compiler has them.
. tests/suites/lib.sh

scratchdir=$(scratch inflate)
cc=${CC:-cc}
includes="-Igrader"
pick_sanitizers "$scratchdir"

# NAME.deflate (raw deflate, as zip and gzip hold it) and NAME.raw, what it inflates to.
python3 - "$scratchdir/zlib" <<'PY' || fail "python's zlib could not write the fixtures"
import os, random, sys, zlib
out = sys.argv[1]
os.makedirs(out)
rng = random.Random(1951)
sources = b"".join(open(os.path.join(folder, name), "rb").read()
                   for folder in ("grader/core", "grader/intake", "grader/compare")
                   for name in sorted(os.listdir(folder)) if name.endswith(".c"))
noise = bytes(rng.getrandbits(8) for _ in range(100000))
block = bytes(rng.getrandbits(8) for _ in range(5000))
data = {
    "empty": b"",
    "one-byte": b"x",
    "text": sources[:300000],
    "noise": noise,
    "runs": b"".join(bytes([rng.getrandbits(8)]) * rng.randint(1, 600) for _ in range(2000)),
    "far-repeats": (block + noise[:27000]) * 6,  # the same 5000 bytes 32000 back, again and again
}
settings = {"level0": (0, zlib.Z_DEFAULT_STRATEGY, 8), "level1": (1, zlib.Z_DEFAULT_STRATEGY, 8),
            "level6": (6, zlib.Z_DEFAULT_STRATEGY, 8), "level9": (9, zlib.Z_DEFAULT_STRATEGY, 9),
            "fixed": (6, zlib.Z_FIXED, 8), "huffman-only": (6, zlib.Z_HUFFMAN_ONLY, 8),
            "rle": (6, zlib.Z_RLE, 8), "filtered": (6, zlib.Z_FILTERED, 8),
            "small-blocks": (6, zlib.Z_DEFAULT_STRATEGY, 1)}
for name, raw in data.items():
    for setting, (level, strategy, memory) in settings.items():
        compressor = zlib.compressobj(level, zlib.DEFLATED, -15, memory, strategy)
        pieces = [compressor.compress(raw[:len(raw) // 2]), compressor.flush(zlib.Z_SYNC_FLUSH),
                  compressor.compress(raw[len(raw) // 2:]), compressor.flush()]
        with open(os.path.join(out, "%s-%s.deflate" % (name, setting)), "wb") as f:
            f.write(b"".join(pieces))
        with open(os.path.join(out, "%s-%s.raw" % (name, setting)), "wb") as f:
            f.write(raw)
PY
ok "python's zlib wrote $(ls "$scratchdir/zlib" | grep -c '\.deflate$') streams: 6 kinds of data, 9 levels and strategies"

unit_args="-n 20000 $scratchdir/zlib"
unit inflate_test grader/core/inflate.c

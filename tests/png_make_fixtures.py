#!/usr/bin/env python3
"""png_make_fixtures.py OUTDIR - PNG files for testing pngDecode, made without the C encoder.

Every PNG here is put together from scratch: its rows filtered in Python, its
zlib stream made by Python's zlib (or, where zlib would never produce what a
test needs, by a small deflate writer below), its chunks and CRCs packed with
struct. Two kinds are written into OUTDIR:

  NAME.png + NAME.rgba   a valid image and its pixels: width and height as
                         little-endian uint32, then R,G,B,A bytes row by row
                         (grey g reads as g,g,g; alpha is 255 where the PNG
                         has none).
  NAME.png + NAME.error  a broken or unsupported file that must be refused.
                         Line 1 says why; line 2, "expect: WORDS", gives words
                         the decoder's reason should contain (any case).

The valid ones cover every colour type pngDecode supports (0, 2, 4, 6), every
filter type forced on every row, zlib levels 0, 1 and 9 and the fixed-code,
Huffman-only and RLE strategies, a small window, mid-stream flushes, IDAT
chunks of odd sizes (and empty ones), ancillary chunks before and after the
data, and hand-made streams mixing stored and fixed blocks with overlapping
back-references. Prints one line per file. Standard library only.
"""
import os
import random
import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}
NONE, SUB, UP, AVERAGE, PAETH = range(5)
FILTER_NAMES = ["none", "sub", "up", "average", "paeth"]


# ---- Chunks and files ----

def chunk(kind, body=b""):
    crc = zlib.crc32(kind + body) & 0xFFFFFFFF
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", crc)


def ihdr(width, height, colour_type, depth=8, compression=0, filter_method=0, interlace=0):
    return chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, colour_type,
                                      compression, filter_method, interlace))


def idat_chunks(stream, sizes=None):
    """The stream in IDAT chunks: one chunk, or pieces of the given sizes in turn (0 makes an empty chunk)."""
    if not sizes:
        return chunk(b"IDAT", stream)
    out, pos, i = b"", 0, 0
    while pos < len(stream):
        size = sizes[i % len(sizes)]
        out += chunk(b"IDAT", stream[pos:pos + size])
        pos += size
        i += 1
    return out


def png_file(width, height, colour_type, stream, sizes=None, before=b"", after=b""):
    return (SIGNATURE + ihdr(width, height, colour_type) + before + idat_chunks(stream, sizes)
            + after + chunk(b"IEND"))


# ---- Filtering, done here independently of the C encoder ----

def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def predictor(kind, a, b, c):
    """The PNG prediction from the bytes left (a), above (b) and upper left (c)."""
    if kind == NONE:
        return 0
    if kind == SUB:
        return a
    if kind == UP:
        return b
    if kind == AVERAGE:
        return (a + b) // 2
    return paeth(a, b, c)


def filter_row(kind, row, prior, bpp):
    out = bytearray(len(row))
    for i, x in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        c = prior[i - bpp] if i >= bpp else 0
        out[i] = (x - predictor(kind, a, prior[i], c)) & 0xFF
    return bytes(out)


def filtered(rows, bpp, filter_for_row):
    """Each row as its filter type byte and the filtered samples; filter_for_row(y) picks the type."""
    prior = bytes(len(rows[0]))
    out = bytearray()
    for y, row in enumerate(rows):
        kind = filter_for_row(y)
        out.append(kind)
        out += filter_row(kind, row, prior, bpp)
        prior = row
    return bytes(out)


# ---- Images: rows of samples, and the RGBA they stand for ----

def sample_rows(width, height, channels, seed, style="mixed"):
    """Rows of samples: smooth gradients with some noise and a few flat patches, so every filter has work."""
    rng = random.Random(seed)
    rows = []
    for y in range(height):
        row = bytearray()
        for x in range(width):
            for c in range(channels):
                if style == "noise":
                    v = rng.randrange(256)
                elif style == "flat":
                    v = 0x65 + 40 * c
                else:
                    v = (x * (3 + c) + y * (5 - c) + (rng.randrange(24) if (x // 4 + y // 3) % 3 == 0 else 0)) & 0xFF
                    if (x // 8) % 4 == 2:
                        v = 200 - 30 * c
                row.append(v)
        rows.append(bytes(row))
    return rows


def rgba_of(rows, width, colour_type):
    out = bytearray()
    for row in rows:
        for x in range(width):
            if colour_type == 0:
                g = row[x]
                out += bytes((g, g, g, 255))
            elif colour_type == 4:
                g, a = row[2 * x], row[2 * x + 1]
                out += bytes((g, g, g, a))
            elif colour_type == 2:
                out += row[3 * x:3 * x + 3] + b"\xff"
            else:
                out += row[4 * x:4 * x + 4]
    return bytes(out)


def cycling(y):
    return y % 5


# ---- A deflate writer for streams zlib would never make ----

class BitWriter:
    """Deflate's bit order: values from their lowest bit, Huffman codes from their highest."""

    def __init__(self):
        self.value, self.count, self.out = 0, 0, bytearray()

    def bits(self, value, count):
        self.value |= value << self.count
        self.count += count
        while self.count >= 8:
            self.out.append(self.value & 0xFF)
            self.value >>= 8
            self.count -= 8

    def code(self, code, length):
        self.bits(int(format(code, "0%db" % length)[::-1], 2), length)

    def align(self):
        if self.count:
            self.bits(0, 8 - self.count)

    def fixed_symbol(self, symbol):
        if symbol < 144:
            self.code(0x30 + symbol, 8)
        elif symbol < 256:
            self.code(0x190 + symbol - 144, 9)
        elif symbol < 280:
            self.code(symbol - 256, 7)
        else:
            self.code(0xC0 + symbol - 280, 8)

    def fixed_match(self, length, distance):
        """Lengths 3-10 and distances 1-4 or 5-6 only: all that the fixtures need."""
        assert 3 <= length <= 10 and 1 <= distance <= 6
        self.fixed_symbol(257 + length - 3)
        if distance <= 4:
            self.code(distance - 1, 5)
        else:
            self.code(4, 5)
            self.bits(distance - 5, 1)

    def stored(self, data, final):
        self.bits(1 if final else 0, 1)
        self.bits(0, 2)
        self.align()
        self.out += struct.pack("<HH", len(data), len(data) ^ 0xFFFF) + data


def zlib_wrap(deflate, data):
    """A zlib stream around raw deflate bytes; the Adler-32 is of data, what they should inflate to."""
    return b"\x78\x01" + bytes(deflate) + struct.pack(">I", zlib.adler32(data) & 0xFFFFFFFF)


# ---- Writing fixtures ----

class Fixtures:
    def __init__(self, outdir):
        self.outdir = outdir
        self.good = self.bad = 0

    def path(self, name, ext):
        return os.path.join(self.outdir, name + ext)

    def good_image(self, name, png, width, height, rgba):
        assert len(rgba) == width * height * 4
        with open(self.path(name, ".png"), "wb") as f:
            f.write(png)
        with open(self.path(name, ".rgba"), "wb") as f:
            f.write(struct.pack("<II", width, height) + rgba)
        self.good += 1
        print("good %-32s %5dx%-5d %7d bytes" % (name, width, height, len(png)))

    def bad_image(self, name, png, why, expect):
        with open(self.path(name, ".png"), "wb") as f:
            f.write(png)
        with open(self.path(name, ".error"), "w") as f:
            f.write("must be refused: %s\nexpect: %s\n" % (why, expect))
        self.bad += 1
        print("bad  %-32s %s" % (name, why))

    def standard(self, name, width, height, colour_type, seed, compress, filter_for_row=cycling,
                 style="mixed", **layout):
        rows = sample_rows(width, height, CHANNELS[colour_type], seed, style)
        data = filtered(rows, CHANNELS[colour_type], filter_for_row)
        png = png_file(width, height, colour_type, compress(data), **layout)
        self.good_image(name, png, width, height, rgba_of(rows, width, colour_type))


def level(n):
    return lambda data: zlib.compress(data, n)


def strategy(s, n=6, wbits=15):
    def compress(data):
        z = zlib.compressobj(n, zlib.DEFLATED, wbits, 8, s)
        return z.compress(data) + z.flush()
    return compress


def with_flushes(data):
    """Sync and full flushes in the middle leave empty stored blocks, as streaming writers do."""
    z = zlib.compressobj(6)
    third = len(data) // 3
    return (z.compress(data[:third]) + z.flush(zlib.Z_SYNC_FLUSH) + z.compress(data[third:2 * third])
            + z.flush(zlib.Z_FULL_FLUSH) + z.compress(data[2 * third:]) + z.flush())


def make_good(fx):
    for ct, label in ((0, "grey"), (2, "rgb"), (4, "grey_alpha"), (6, "rgba")):
        fx.standard("%s_13x11" % label, 13, 11, ct, 10 + ct, level(9))
        fx.standard("%s_1x1" % label, 1, 1, ct, 20 + ct, level(6))
        fx.standard("%s_noise_40x9" % label, 40, 9, ct, 30 + ct, level(6), style="noise")
        for kind in range(5):
            fx.standard("filter_%s_%s_23x9" % (FILTER_NAMES[kind], label), 23, 9, ct, 40 + kind, level(6),
                        filter_for_row=lambda y, k=kind: k)
    fx.standard("column_1x40_paeth", 1, 40, 6, 50, level(6), filter_for_row=lambda y: PAETH)
    fx.standard("row_300x1_average", 300, 1, 2, 51, level(6), filter_for_row=lambda y: AVERAGE)

    fx.standard("zlib_level0_stored_200x150", 200, 150, 2, 60, level(0))  # 90 KB: two stored blocks
    fx.standard("zlib_level1_97x61", 97, 61, 2, 61, level(1))
    fx.standard("zlib_level9_97x61", 97, 61, 6, 62, level(9))
    fx.standard("zlib_fixed_codes_97x61", 97, 61, 2, 63, strategy(zlib.Z_FIXED))
    fx.standard("zlib_huffman_only_64x32", 64, 32, 4, 64, strategy(zlib.Z_HUFFMAN_ONLY))
    fx.standard("zlib_rle_64x32", 64, 32, 2, 65, strategy(zlib.Z_RLE))
    fx.standard("zlib_small_window_120x80", 120, 80, 2, 66, strategy(zlib.Z_DEFAULT_STRATEGY, 9, 9))
    fx.standard("zlib_flushes_80x40", 80, 40, 6, 67, with_flushes)
    fx.standard("frame_640x480", 640, 480, 2, 68, level(6))
    fx.standard("flat_640x480", 640, 480, 2, 69, level(9), style="flat")

    fx.standard("idat_odd_sizes_61x29", 61, 29, 2, 70, level(6), sizes=[1, 0, 7, 13, 2, 251, 3, 1021])
    fx.standard("idat_one_byte_each_17x5", 17, 5, 6, 71, level(6), sizes=[1])
    text = chunk(b"tEXt", b"Comment\x00made by png_make_fixtures.py")
    others = chunk(b"gAMA", struct.pack(">I", 45455)) + chunk(b"prVt", b"an unknown ancillary chunk")
    later = chunk(b"tEXt", b"Author\x00after the image data") + chunk(b"tIME", bytes((7, 234, 1, 2, 3, 4, 5)))
    fx.standard("ancillary_chunks_30x20", 30, 20, 2, 72, level(6), before=text + others, after=later)
    palette = chunk(b"PLTE", bytes(range(48)))  # a suggested palette, which truecolour images may carry
    fx.standard("rgb_suggested_palette_30x20", 30, 20, 2, 73, level(6), before=palette)

    # A hand-made stream: an empty stored block, a stored block, then a final fixed-code block with
    # a distance-1 run (the copy overlaps what it writes) and a distance-6 match.
    width, height = 12, 2  # grey: rows of 13 bytes
    rows = [bytes([9] * 8 + [1, 2, 3, 4]), bytes([1, 2, 3, 4, 1, 2] + [5] * 6)]
    data = bytes([0]) + rows[0] + bytes([0]) + rows[1]
    w = BitWriter()
    w.stored(b"", final=False)
    w.stored(data[:5], final=False)                 # 0, 9, 9, 9, 9
    w.bits(1, 1)
    w.bits(1, 2)                                    # final, fixed codes
    w.fixed_match(4, 1)                             # 9 9 9 9
    for b in data[9:14]:                            # 1 2 3 4 | 0
        w.fixed_symbol(b)
    w.fixed_match(4, 5)                             # 1 2 3 4
    w.fixed_symbol(1)
    w.fixed_symbol(2)
    w.fixed_symbol(5)
    w.fixed_match(5, 1)                             # 5 5 5 5 5
    w.fixed_symbol(256)
    w.align()
    fx.good_image("handmade_mixed_blocks_12x2", png_file(width, height, 0, zlib_wrap(w.out, data)),
                  width, height, rgba_of(rows, width, 0))


def make_bad(fx):
    rows = sample_rows(16, 8, 3, 99)
    data = filtered(rows, 3, cycling)
    stream = zlib.compress(data, 9)
    good = png_file(16, 8, 2, stream)
    header = SIGNATURE + ihdr(16, 8, 2)
    end = chunk(b"IEND")
    idat_at = len(header)

    fx.bad_image("bad_signature", b"\x89PNG\r\n\x1a\x0a"[:7] + b"\x00" + good[8:], "the signature is wrong", "signature")
    broken = bytearray(good)
    broken[8 + 8 + 13] ^= 0x01  # the first byte of IHDR's CRC
    fx.bad_image("bad_crc_ihdr", bytes(broken), "IHDR's CRC is wrong", "CRC")
    broken = bytearray(good)
    broken[idat_at + 8 + 5] ^= 0x40  # a byte of the IDAT data, its CRC left as it was
    fx.bad_image("bad_crc_idat", bytes(broken), "IDAT's data no longer matches its CRC", "CRC")
    fx.bad_image("truncated_in_idat", good[:idat_at + 8 + len(stream) // 2], "the file stops in the middle of IDAT",
                 "truncated")
    fx.bad_image("truncated_before_iend", good[:-12], "the file stops before IEND", "IEND")
    fx.bad_image("empty_file", b"", "the file is empty", "signature")
    fx.bad_image("missing_ihdr", SIGNATURE + chunk(b"IDAT", stream) + end, "there is no IHDR chunk", "IHDR")
    fx.bad_image("ihdr_after_idat", SIGNATURE + chunk(b"IDAT", stream) + ihdr(16, 8, 2) + end,
                 "IHDR is not the first chunk", "IHDR")
    fx.bad_image("ihdr_wrong_length", SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBBB", 16, 8, 8, 2, 0, 0, 0, 0))
                 + chunk(b"IDAT", stream) + end, "IHDR is 14 bytes long", "IHDR")
    fx.bad_image("two_ihdr", header + ihdr(16, 8, 2) + chunk(b"IDAT", stream) + end, "IHDR appears twice", "IHDR")
    fx.bad_image("zero_width", SIGNATURE + ihdr(0, 8, 2) + chunk(b"IDAT", stream) + end, "the width is 0", "zero")
    fx.bad_image("zero_height", SIGNATURE + ihdr(16, 0, 2) + chunk(b"IDAT", stream) + end, "the height is 0", "zero")
    fx.bad_image("huge_dimensions", SIGNATURE + ihdr(100000, 100000, 2) + chunk(b"IDAT", stream) + end,
                 "100000 x 100000 is beyond the decoder's limits", "large")
    fx.bad_image("width_over_16384", SIGNATURE + ihdr(16385, 1, 2) + chunk(b"IDAT", stream) + end,
                 "16385 wide is beyond the 16384 limit", "large")
    fx.bad_image("over_64_mi_pixels", SIGNATURE + ihdr(16384, 4097, 0) + chunk(b"IDAT", stream) + end,
                 "16384 x 4097 is more than 64 Mi pixels", "large")
    fx.bad_image("width_2_to_the_31", SIGNATURE + ihdr(1 << 31, 1, 2) + chunk(b"IDAT", stream) + end,
                 "a width of 2^31 is beyond every limit", "large")
    fx.bad_image("unknown_critical_chunk", header + chunk(b"CRIT", b"must be understood") + chunk(b"IDAT", stream)
                 + end, "a critical chunk the decoder does not know", "critical")
    fx.bad_image("bad_chunk_type", header + chunk(b"ID@T", stream) + end, "a chunk type that is not letters", "type")
    fx.bad_image("chunk_length_over_2_31", header + struct.pack(">I", 0x80000000) + b"IDAT" + stream + end,
                 "a chunk length of 2^31", "chunk")
    palette_rows = [bytes((x + y) % 4 for x in range(16)) for y in range(8)]
    palette_png = (SIGNATURE + ihdr(16, 8, 3) + chunk(b"PLTE", bytes(range(12)))
                   + chunk(b"IDAT", zlib.compress(filtered(palette_rows, 1, cycling))) + end)
    fx.bad_image("palette_image", palette_png, "palette images (colour type 3) are not supported", "palette")
    fx.bad_image("grey_with_plte", SIGNATURE + ihdr(16, 8, 0) + chunk(b"PLTE", bytes(range(12)))
                 + chunk(b"IDAT", zlib.compress(filtered([r[:16] for r in rows], 1, cycling))) + end,
                 "a PLTE chunk in a greyscale image", "PLTE")
    fx.bad_image("colour_type_5", SIGNATURE + ihdr(16, 8, 5) + chunk(b"IDAT", stream) + end,
                 "colour type 5 does not exist", "colour type")
    fx.bad_image("bit_depth_16", SIGNATURE + ihdr(16, 8, 2, depth=16) + chunk(b"IDAT", stream) + end,
                 "16-bit samples are not supported", "bit depth")
    fx.bad_image("interlaced", SIGNATURE + ihdr(16, 8, 2, interlace=1) + chunk(b"IDAT", stream) + end,
                 "Adam7 interlacing is not supported", "interlace")
    fx.bad_image("no_idat", header + end, "there is no image data", "IDAT")
    half = len(stream) // 2
    fx.bad_image("idat_not_consecutive", header + chunk(b"IDAT", stream[:half]) + chunk(b"tEXt", b"a\x00b")
                 + chunk(b"IDAT", stream[half:]) + end, "a tEXt chunk between two IDAT chunks", "consecutive")

    bad_filter = bytearray(data)
    bad_filter[3 * (1 + 16 * 3)] = 5  # row 3's filter type byte
    fx.bad_image("bad_filter_byte", png_file(16, 8, 2, zlib.compress(bytes(bad_filter))), "row 3 has filter type 5",
                 "filter")
    fx.bad_image("bad_zlib_header", png_file(16, 8, 2, b"\x78\x9d" + stream[2:]), "the zlib check bits are wrong",
                 "zlib header")
    fx.bad_image("zlib_not_deflate", png_file(16, 8, 2, b"\x77\x85" + stream[2:]), "zlib method 7, not deflate",
                 "deflate")
    fx.bad_image("zlib_preset_dictionary", png_file(16, 8, 2, b"\x78\xbb" + stream[2:]),
                 "the zlib stream asks for a dictionary", "dictionary")
    fx.bad_image("bad_adler", png_file(16, 8, 2, stream[:-1] + bytes([stream[-1] ^ 0x01])),
                 "the Adler-32 is wrong", "Adler")
    fx.bad_image("no_adler", png_file(16, 8, 2, stream[:-4]), "the zlib stream stops before its Adler-32", "Adler")
    fx.bad_image("garbage_after_zlib_stream", png_file(16, 8, 2, stream + b"\x00\x00"),
                 "two bytes follow the zlib stream inside IDAT", "end of the zlib stream")
    fx.bad_image("too_little_data", png_file(16, 9, 2, stream), "the data is one row short of a 16x9 image", "short")
    fx.bad_image("too_much_data", png_file(16, 7, 2, stream), "the data is one row more than a 16x7 image", "more")

    # Hand-made deflate streams for 8x1 grey (9 bytes: a filter byte and 8 samples).
    data9 = bytes(9)
    w = BitWriter()
    w.bits(1, 1)
    w.bits(1, 2)
    w.fixed_symbol(0)
    w.fixed_symbol(7)
    w.fixed_match(3, 5)  # only 2 bytes exist before it
    w.fixed_symbol(256)
    w.align()
    fx.bad_image("invalid_distance", png_file(8, 1, 0, zlib_wrap(w.out, data9)),
                 "a back-reference 5 bytes back when only 2 have been written", "distance")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(1, 2)
    w.fixed_symbol(0)
    w.fixed_symbol(257)
    w.code(30, 5)  # distance code 30 does not exist
    w.fixed_symbol(256)
    w.align()
    fx.bad_image("invalid_distance_code", png_file(8, 1, 0, zlib_wrap(w.out, data9)), "distance code 30",
                 "distance")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(1, 2)
    w.fixed_symbol(0)
    w.fixed_symbol(286)  # length code 286 does not exist
    w.align()
    fx.bad_image("invalid_length_code", png_file(8, 1, 0, zlib_wrap(w.out, data9)), "length code 286", "length")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(3, 2)
    w.align()
    fx.bad_image("reserved_block_type", png_file(8, 1, 0, zlib_wrap(w.out, data9)), "block type 3", "reserved")
    w = BitWriter()
    w.stored(data9, final=True)
    stored = bytearray(w.out)
    stored[3] ^= 0x01  # NLEN is no longer LEN's complement
    fx.bad_image("stored_length_mismatch", png_file(8, 1, 0, zlib_wrap(stored, data9)), "LEN and NLEN disagree",
                 "stored")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(2, 2)  # dynamic
    w.bits(0, 5)
    w.bits(0, 5)
    w.bits(15, 4)
    for _ in range(19):
        w.bits(1, 3)  # nineteen one-bit codes: far more than fit
    w.align()
    fx.bad_image("oversubscribed_code", png_file(8, 1, 0, zlib_wrap(w.out, data9)),
                 "a dynamic block's code-length code is over-subscribed", "over-subscribed")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(2, 2)
    w.bits(0, 5)
    w.bits(0, 5)
    w.bits(0, 4)
    for length in (0, 0, 0, 1):  # lengths of symbols 16, 17, 18 and 0: one code of one bit, half the space empty
        w.bits(length, 3)
    w.align()
    fx.bad_image("incomplete_code", png_file(8, 1, 0, zlib_wrap(w.out, data9)),
                 "a dynamic block's code-length code is incomplete", "incomplete")
    w = BitWriter()
    w.bits(1, 1)
    w.bits(1, 2)
    w.fixed_symbol(0)
    w.fixed_symbol(1)
    w.align()  # no end-of-block, no final block: the data just stops
    fx.bad_image("deflate_truncated", png_file(8, 1, 0, b"\x78\x01" + bytes(w.out)), "the deflate data stops mid-block",
                 "truncated")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: png_make_fixtures.py OUTDIR")
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    fx = Fixtures(outdir)
    make_good(fx)
    make_bad(fx)
    print("%d good and %d broken fixtures in %s" % (fx.good, fx.bad, outdir))


if __name__ == "__main__":
    main()

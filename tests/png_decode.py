#!/usr/bin/env python3
"""png_decode.py OUTDIR - decode the PNGs png_roundtrip wrote, independently of the C encoder.

For every NAME.png in OUTDIR with a NAME.rgb beside it (width and height as
little-endian uint32, then R,G,B bytes row by row), the PNG is decoded here
from scratch: the signature, every chunk's CRC, IHDR first and IEND last, the
IDAT data inflated by zlib (which checks the Adler-32), and each row's filter
undone. The pixels must equal the .rgb file.

Prints "ok NAME WxH" or "FAIL NAME: reason" per image. Exits 1 if any image
failed or none was found. Standard library only.
"""
import os
import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"
BYTES_PER_PIXEL = 3


class DecodeError(Exception):
    pass


def read_chunks(data):
    """The (type, body) pairs of the file, each CRC checked."""
    if data[:8] != SIGNATURE:
        raise DecodeError("bad PNG signature")
    chunks = []
    pos = 8
    while pos < len(data):
        if pos + 12 > len(data):
            raise DecodeError("truncated chunk header at byte %d" % pos)
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        end = pos + 8 + length
        if end + 4 > len(data):
            raise DecodeError("%s chunk runs past the end of the file" % kind.decode("latin-1"))
        body = data[pos + 8:end]
        (crc,) = struct.unpack(">I", data[end:end + 4])
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            raise DecodeError("bad CRC on the %s chunk at byte %d" % (kind.decode("latin-1"), pos))
        chunks.append((kind, body))
        pos = end + 4
    return chunks


def parse_header(chunks):
    """(width, height) from IHDR, after checking the chunk order and the format."""
    if not chunks or chunks[0][0] != b"IHDR":
        raise DecodeError("the first chunk is not IHDR")
    if chunks[-1][0] != b"IEND" or chunks[-1][1]:
        raise DecodeError("the last chunk is not an empty IEND")
    kinds = [kind for kind, _ in chunks]
    if kinds.count(b"IHDR") != 1 or kinds.count(b"IEND") != 1:
        raise DecodeError("IHDR or IEND appears more than once")
    idat = [i for i, kind in enumerate(kinds) if kind == b"IDAT"]
    if not idat:
        raise DecodeError("no IDAT chunk")
    if idat != list(range(idat[0], idat[-1] + 1)):
        raise DecodeError("the IDAT chunks are not consecutive")
    header = chunks[0][1]
    if len(header) != 13:
        raise DecodeError("IHDR is %d bytes, not 13" % len(header))
    width, height, depth, colour, compression, filtering, interlace = struct.unpack(">IIBBBBB", header)
    if width == 0 or height == 0:
        raise DecodeError("zero width or height")
    if (depth, colour, compression, filtering, interlace) != (8, 2, 0, 0, 0):
        raise DecodeError("not 8-bit RGB, deflate, adaptive filtering, no interlace: %r"
                          % ((depth, colour, compression, filtering, interlace),))
    return width, height


def inflate(chunks):
    stream = b"".join(body for kind, body in chunks if kind == b"IDAT")
    inflater = zlib.decompressobj()
    try:
        raw = inflater.decompress(stream)
    except zlib.error as error:
        raise DecodeError("zlib: %s" % error)
    if not inflater.eof:
        raise DecodeError("the zlib stream is truncated")
    if inflater.unused_data:
        raise DecodeError("%d bytes after the end of the zlib stream" % len(inflater.unused_data))
    return raw


def paeth(a, b, c):
    """The PNG specification's Paeth predictor (left, above, upper left)."""
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    if pb <= pc:
        return b
    return c


def unfilter_row(kind, line, prior):
    """Undoes one row's filter in place; prior is the previous reconstructed row (zeros for the first)."""
    n = BYTES_PER_PIXEL
    if kind == 0:
        return
    if kind == 1:
        for i in range(n, len(line)):
            line[i] = (line[i] + line[i - n]) & 0xFF
    elif kind == 2:
        for i in range(len(line)):
            line[i] = (line[i] + prior[i]) & 0xFF
    elif kind == 3:
        for i in range(len(line)):
            left = line[i - n] if i >= n else 0
            line[i] = (line[i] + ((left + prior[i]) >> 1)) & 0xFF
    elif kind == 4:
        for i in range(len(line)):
            if i >= n:
                line[i] = (line[i] + paeth(line[i - n], prior[i], prior[i - n])) & 0xFF
            else:
                line[i] = (line[i] + paeth(0, prior[i], 0)) & 0xFF
    else:
        raise DecodeError("unknown filter type %d" % kind)


def unfilter(raw, width, height):
    stride = width * BYTES_PER_PIXEL
    if len(raw) != height * (stride + 1):
        raise DecodeError("inflated to %d bytes, expected %d" % (len(raw), height * (stride + 1)))
    pixels = bytearray()
    prior = bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        line = bytearray(raw[start + 1:start + 1 + stride])
        unfilter_row(raw[start], line, prior)
        pixels += line
        prior = line
    return bytes(pixels)


def read_expected(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 8:
        raise DecodeError("%s is too short" % os.path.basename(path))
    width, height = struct.unpack("<II", data[:8])
    if len(data) != 8 + width * height * 3:
        raise DecodeError("%s has %d pixel bytes, expected %d"
                          % (os.path.basename(path), len(data) - 8, width * height * 3))
    return width, height, data[8:]


def first_difference(actual, expected, width):
    for i, (a, b) in enumerate(zip(actual, expected)):
        if a != b:
            pixel = i // 3
            return "pixel (%d,%d) channel %d is %d, expected %d" % (pixel % width, pixel // width, i % 3, a, b)
    return "lengths differ"


def check(png_path, rgb_path):
    """Returns the decoded (width, height); raises DecodeError on any problem."""
    with open(png_path, "rb") as f:
        chunks = read_chunks(f.read())
    width, height = parse_header(chunks)
    pixels = unfilter(inflate(chunks), width, height)
    expected_width, expected_height, expected = read_expected(rgb_path)
    if (width, height) != (expected_width, expected_height):
        raise DecodeError("PNG is %dx%d, expected %dx%d" % (width, height, expected_width, expected_height))
    if pixels != expected:
        raise DecodeError(first_difference(pixels, expected, width))
    return width, height


def main(argv):
    if len(argv) != 2:
        print("usage: %s OUTDIR" % argv[0], file=sys.stderr)
        return 2
    outdir = argv[1]
    try:
        names = sorted(entry[:-4] for entry in os.listdir(outdir) if entry.endswith(".png"))
    except OSError as error:
        print("FAIL cannot list %s: %s" % (outdir, error.strerror))
        return 1
    found = failed = 0
    for name in names:
        png_path = os.path.join(outdir, name + ".png")
        rgb_path = os.path.join(outdir, name + ".rgb")
        if not os.path.isfile(png_path) or not os.path.isfile(rgb_path):
            continue
        found += 1
        try:
            width, height = check(png_path, rgb_path)
            print("ok %s %dx%d" % (name, width, height))
        except (DecodeError, OSError) as error:
            print("FAIL %s: %s" % (name, error))
            failed += 1
    if found == 0:
        print("FAIL no NAME.png with a NAME.rgb beside it in %s" % outdir)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

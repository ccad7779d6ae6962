#!/usr/bin/env python3
"""png_pixels.py FILE.png... - decode PNGs and print a checksum of their pixels.

For every file it prints one line:

    SHA256 WIDTHxHEIGHT FILE

where SHA256 is the hashlib.sha256 of the raw pixels, R,G,B bytes row by row
from the top left, after the PNG is decoded. The decoding is not repeated
here: it is tests/png_decode.py's (the signature, every chunk's CRC, the
chunk order, IHDR's format, zlib's inflate with its Adler-32, and each row's
filter undone), so the frames the tests check are read by the same code that
checks the encoder against known pixels.

With --size WxH every file must be that size. Exits 0 when every file
decoded, 1 (with "FAIL FILE: reason" on stdout) when one did not, 2 on a
usage error. Standard library only.
"""
import hashlib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))
import png_decode  # noqa: E402  (tests/png_decode.py)


def decode(path):
    """Returns (width, height, pixels): the RGB bytes of the PNG at path.
    Raises png_decode.DecodeError or OSError."""
    with open(path, "rb") as f:
        chunks = png_decode.read_chunks(f.read())
    width, height = png_decode.parse_header(chunks)
    return width, height, png_decode.unfilter(png_decode.inflate(chunks), width, height)


def pixel_checksum(path):
    """Returns (sha256 hex digest of the pixels, width, height)."""
    width, height, pixels = decode(path)
    return hashlib.sha256(pixels).hexdigest(), width, height


def main(argv):
    args = argv[1:]
    size = None
    if len(args) >= 2 and args[0] == "--size":
        size = args[1]
        args = args[2:]
    if not args:
        print("usage: png_pixels.py [--size WxH] FILE.png...", file=sys.stderr)
        return 2
    status = 0
    for path in args:
        try:
            digest, width, height = pixel_checksum(path)
        except (png_decode.DecodeError, OSError) as error:
            print("FAIL %s: %s" % (path, error))
            status = 1
            continue
        found = "%dx%d" % (width, height)
        if size is not None and found != size:
            print("FAIL %s: the image is %s, expected %s" % (path, found, size))
            status = 1
            continue
        print("%s %s %s" % (digest, found, path))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))

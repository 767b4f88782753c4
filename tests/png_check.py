#!/usr/bin/env python3
"""A second PNG decoder, Python's standard library only, for the files Png_WriteRgb wrote.

    png_check.py DIR

For every DIR/NAME.png with its DIR/NAME.rgb (the pixels it must hold, 8-bit RGB, top row
first): the signature, every chunk's CRC-32, IHDR (8-bit RGB, no interlace), IDAT joined and
inflated with zlib (which checks the Adler-32), the five row filters undone, and the pixels
compared. Prints one line per file; exit status 1 on any failure, 2 on bad use.
"""
import binascii
import pathlib
import struct
import sys
import zlib


def chunks(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("no PNG signature")
    pos = 8
    while pos < len(data):
        if pos + 12 > len(data):
            raise ValueError("truncated chunk at byte %d" % pos)
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        if len(body) != length:
            raise ValueError("chunk %r runs past the end" % kind)
        if binascii.crc32(kind + body) & 0xFFFFFFFF != crc:
            raise ValueError("bad CRC in chunk %r" % kind)
        yield kind, body
        pos += 12 + length
        if kind == b"IEND":
            if pos != len(data):
                raise ValueError("bytes after IEND")
            return
    raise ValueError("no IEND")


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(data):
    found = list(chunks(data))
    if not found or found[0][0] != b"IHDR":
        raise ValueError("IHDR is not the first chunk")
    width, height, depth, colour, method, filt, interlace = struct.unpack(">IIBBBBB", found[0][1])
    if (depth, colour, method, filt, interlace) != (8, 2, 0, 0, 0):
        raise ValueError("not 8-bit RGB without interlace: %r" % (found[0][1],))
    raw = zlib.decompress(b"".join(body for kind, body in found if kind == b"IDAT"))
    stride = width * 3
    if len(raw) != height * (stride + 1):
        raise ValueError("%d bytes of rows, not %d" % (len(raw), height * (stride + 1)))
    out = bytearray()
    prior = bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - 3] if i >= 3 else 0
            b = prior[i]
            c = prior[i - 3] if i >= 3 else 0
            if kind == 0:
                pred = 0
            elif kind == 1:
                pred = a
            elif kind == 2:
                pred = b
            elif kind == 3:
                pred = (a + b) // 2
            elif kind == 4:
                pred = paeth(a, b, c)
            else:
                raise ValueError("row %d: filter type %d" % (y, kind))
            row[i] = (row[i] + pred) & 0xFF
        out += row
        prior = row
    return width, height, bytes(out)


def main(argv):
    if len(argv) != 2:
        print("usage: png_check.py DIR", file=sys.stderr)
        return 2
    pngs = sorted(pathlib.Path(argv[1]).glob("*.png"))
    if not pngs:
        print("png_check.py: no PNG files in %s" % argv[1], file=sys.stderr)
        return 1
    failed = 0
    for png in pngs:
        want = png.with_suffix(".rgb").read_bytes()
        try:
            width, height, pixels = decode(png.read_bytes())
            if len(pixels) != len(want):
                raise ValueError("%d bytes of pixels, not %d" % (len(pixels), len(want)))
            if pixels != want:
                bad = next(i for i in range(min(len(pixels), len(want))) if pixels[i] != want[i])
                raise ValueError("pixels differ from byte %d" % bad)
            print("%s: %dx%d, pixels as written" % (png.name, width, height))
        except (ValueError, zlib.error, struct.error) as e:
            print("%s: %s" % (png.name, e), file=sys.stderr)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

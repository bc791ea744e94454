#!/usr/bin/env python3
"""png_decode.py - an independent PNG reader for tests/cli/run.sh (zlib from
Python's standard library, not libpng, so the CLI's encoder is checked by
code that shares nothing with it).

    png_decode.py ppm FILE.png OUT.ppm   decode an 8-bit RGB, non-interlaced PNG
                                         to a binary P6 PPM; prints "ok WxH"
    png_decode.py chunks FILE.png        prints the chunk types in order, with
                                         gAMA's value and sRGB's intent:
                                         "IHDR gAMA=45455 sRGB=0 tEXt IDAT IEND"

Every chunk's CRC, the signature, IHDR first and IEND last, the filter
byte of every row and the exact amount of image data are checked; anything
else is an error (exit 1, the reason on stderr).
"""
import struct
import sys
import zlib

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def fail(msg):
    sys.stderr.write("png_decode: %s\n" % msg)
    sys.exit(1)


def chunks(data):
    if data[:8] != SIGNATURE:
        fail("no PNG signature")
    pos, out = 8, []
    while pos < len(data):
        if pos + 12 > len(data):
            fail("truncated chunk at byte %d" % pos)
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        crc, = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if len(body) != n or zlib.crc32(kind + body) != crc:
            fail("bad CRC or length in chunk %r at byte %d" % (kind, pos))
        out.append((kind.decode("latin-1"), body))
        pos += 12 + n
    if not out or out[0][0] != "IHDR" or out[-1][0] != "IEND":
        fail("chunks must start with IHDR and end with IEND: %s" % [k for k, _ in out])
    return out


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def decode(data):
    cs = chunks(data)
    w, h, depth, ctype, comp, filt, interlace = struct.unpack(">IIBBBBB", cs[0][1])
    if (depth, ctype, comp, filt, interlace) != (8, 2, 0, 0, 0):
        fail("not 8-bit RGB non-interlaced: depth %d type %d interlace %d" % (depth, ctype, interlace))
    raw = zlib.decompress(b"".join(b for k, b in cs if k == "IDAT"))
    stride = w * 3
    if len(raw) != h * (stride + 1):
        fail("%d bytes of image data, expected %d" % (len(raw), h * (stride + 1)))
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            elif f == 4:
                pred = paeth(a, b, c)
            else:
                fail("row %d: filter type %d" % (y, f))
            line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, b"".join(rows)


def main(argv):
    if len(argv) == 4 and argv[1] == "ppm":
        w, h, px = decode(open(argv[2], "rb").read())
        with open(argv[3], "wb") as f:
            f.write(b"P6\n%d %d\n255\n" % (w, h) + px)
        print("ok %dx%d" % (w, h))
    elif len(argv) == 3 and argv[1] == "chunks":
        words = []
        for kind, body in chunks(open(argv[2], "rb").read()):
            if kind == "gAMA":
                words.append("gAMA=%d" % struct.unpack(">I", body))
            elif kind == "sRGB":
                words.append("sRGB=%d" % body[0])
            elif not (kind == "IDAT" and words and words[-1] == "IDAT"):
                words.append(kind)      # consecutive IDATs print once
        print(" ".join(words))
    else:
        sys.stderr.write(__doc__)
        sys.exit(2)


if __name__ == "__main__":
    main(sys.argv)

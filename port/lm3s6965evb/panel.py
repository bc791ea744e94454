#!/usr/bin/env python3
"""panel.py - QEMU's capture of the LM3S6965EVB's OLED, decoded exactly.

  panel.py decode PANEL.ppm W H OUT.gray4
      PANEL.ppm is the monitor's `screendump` of the lm3s6965evb: QEMU's
      SSD0323 model (hw/display/ssd0323.c) draws the 128x64 panel as
      512x256, each pixel a 4x4 block (MAGNIFY 4), grey level n (0..15) as
      R = G = B = n * 17 (n << 4 | n) on a 24/32-bit surface. Every block
      must be one colour and every colour a grey of that form, or this
      fails naming the first pixel that is not. The top-left W x H pixels
      (W even) are written as gray4, scanray's --format gray4 (rows of W/2
      bytes, the left pixel in the high nibble); the rest of the panel must
      be black. Prints "ok LEVELS" (the number of distinct levels seen).
"""
import sys

MAGNIFY = 4
PANEL_W, PANEL_H = 128, 64


def read_ppm(path):
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:
        while pos < len(data) and data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while pos < len(data) and data[pos:pos + 1] != b"\n":
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    pos += 1
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError("%s: not a binary 8-bit PPM" % path)
    w, h = int(fields[1]), int(fields[2])
    pix = data[pos:]
    if len(pix) != w * h * 3:
        raise ValueError("%s: %d pixel bytes, expected %d" % (path, len(pix), w * h * 3))
    return w, h, pix


def decode(path, w, h, out):
    pw, ph, pix = read_ppm(path)
    if (pw, ph) != (PANEL_W * MAGNIFY, PANEL_H * MAGNIFY):
        return "%s is %dx%d, expected the panel magnified: %dx%d" % (
            path, pw, ph, PANEL_W * MAGNIFY, PANEL_H * MAGNIFY)
    levels = [[0] * PANEL_W for _ in range(PANEL_H)]
    for py in range(PANEL_H):
        for px in range(PANEL_W):
            first = None
            for dy in range(MAGNIFY):
                for dx in range(MAGNIFY):
                    i = ((py * MAGNIFY + dy) * pw + px * MAGNIFY + dx) * 3
                    c = pix[i:i + 3]
                    if first is None:
                        first = c
                    elif c != first:
                        return "panel pixel (%d,%d): its %dx%d block is not one colour (%s vs %s at +%d,+%d)" % (
                            px, py, MAGNIFY, MAGNIFY, tuple(first), tuple(c), dx, dy)
            r, g, b = first
            if not (r == g == b and r % 17 == 0):
                return "panel pixel (%d,%d): colour %s is not a grey n*17" % (px, py, (r, g, b))
            levels[py][px] = r // 17
    rows = bytearray()
    for y in range(PANEL_H):
        for x in range(PANEL_W):
            inside = x < w and y < h
            if not inside and levels[y][x]:
                return "panel pixel (%d,%d) outside the %dx%d image is level %d, not black" % (
                    x, y, w, h, levels[y][x])
        if y < h:
            for x in range(0, w, 2):
                rows.append(levels[y][x] << 4 | levels[y][x + 1])
    open(out, "wb").write(bytes(rows))
    return "ok %d" % len({v for row in levels for v in row})


def main(argv):
    if len(argv) == 5 and argv[0] == "decode":
        r = decode(argv[1], int(argv[2]), int(argv[3]), argv[4])
        print(r)
        return 0 if r.startswith("ok") else 1
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

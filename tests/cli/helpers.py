#!/usr/bin/env python3
"""helpers.py - byte-level checks and drivers for tests/cli/run.sh.

    helpers.py bytes FILE SKIP       histogram "value:count ..." of the bytes after SKIP
    helpers.py swapped A B           B is A with every 16-bit word byte-swapped
    helpers.py rgb565 PPM RAW        RAW (big-endian 565, no dither) rounds PPM's pixels
    helpers.py gray8 PPM RAW         each RAW byte lies within the pixel's min..max channel
    helpers.py gray4 PPM RAW D       RAW is PPM's luma in 16 levels, 2 a byte (D=1: dithered)
    helpers.py psnr A B              PSNR of two PPMs in dB, all channels ("inf": equal)
    helpers.py pty CMD...            run CMD with stdout on a pseudo-terminal; prints
                                     "RC BYTES_ON_TTY", CMD's stderr goes to our stderr
    helpers.py stream W H ROWS CMD...  read CMD's stdout as it comes; prints
                                     "T_FIRST T_TOTAL BYTES RC" (T_FIRST: header + ROWS rows)
    helpers.py gen KIND FILE         write a generated scene (the kinds are in gen())
"""
import math
import os
import random
import select
import subprocess
import sys
import threading
import time


def ppm_header(w, h):
    return b"P6\n%d %d\n255\n" % (w, h)


def cmd_bytes(path, skip):
    data = open(path, "rb").read()[int(skip):]
    hist = {}
    for b in data:
        hist[b] = hist.get(b, 0) + 1
    return " ".join("%d:%d" % (k, hist[k]) for k in sorted(hist))


def cmd_swapped(a, b):
    x, y = open(a, "rb").read(), open(b, "rb").read()
    if len(x) != len(y) or len(x) % 2:
        return "sizes %d and %d" % (len(x), len(y))
    for i in range(0, len(x), 2):
        if x[i] != y[i + 1] or x[i + 1] != y[i]:
            return "word %d: %02x%02x vs %02x%02x" % (i // 2, x[i], x[i + 1], y[i], y[i + 1])
    return "ok"


def read_ppm_pixels(path):
    data = open(path, "rb").read()
    parts = data.split(b"\n", 3)
    w, h = (int(v) for v in parts[1].split())
    px = parts[3]
    return w, h, [tuple(px[i:i + 3]) for i in range(0, w * h * 3, 3)]


def cmd_psnr(a, b):
    """PSNR in dB over all channels of two PPMs of one size ("inf" if equal)."""
    wa, ha, pa = read_ppm_pixels(a)
    wb, hb, pb = read_ppm_pixels(b)
    if (wa, ha) != (wb, hb):
        return "size %dx%d vs %dx%d" % (wa, ha, wb, hb)
    se = sum((x - y) ** 2 for p, q in zip(pa, pb) for x, y in zip(p, q))
    if se == 0:
        return "inf"
    return "%.2f" % (10 * math.log10(255.0 ** 2 * 3 * wa * ha / se))


def cmd_rgb565(ppm, raw):
    w, h, px = read_ppm_pixels(ppm)
    data = open(raw, "rb").read()
    if len(data) != w * h * 2:
        return "size %d, expected %d" % (len(data), w * h * 2)
    for i, (r, g, b) in enumerate(px):
        v = (data[2 * i] << 8) | data[2 * i + 1]          # big-endian
        r5, g6, b5 = v >> 11, (v >> 5) & 63, v & 31
        # rounding to the nearest level: at most half a level (255/62, 255/126) off
        for got, want, levels in ((r5, r, 31), (g6, g, 63), (b5, b, 31)):
            err = abs(got * 255.0 / levels - want)
            if err > 255.0 / (2 * levels) + 0.51:
                return "pixel %d (%d,%d): rgb %d,%d,%d became %d,%d,%d (565)" % (
                    i, i % w, i // w, r, g, b, r5, g6, b5)
    return "ok"


def cmd_gray8(ppm, raw):
    w, h, px = read_ppm_pixels(ppm)
    data = open(raw, "rb").read()
    if len(data) != w * h:
        return "size %d, expected %d" % (len(data), w * h)
    for i, p in enumerate(px):
        if not (min(p) - 1 <= data[i] <= max(p) + 1):
            return "pixel %d (%d,%d): rgb %s became gray %d" % (i, i % w, i // w, p, data[i])
    return "ok"


def cmd_gray4(ppm, raw, dithered):
    """RAW is gray4 of PPM: (w+1)//2 bytes a row, the left pixel in the high
    nibble; each level is the pixel's luma (77r+150g+29b, 8.8) times 15/65280,
    rounded (dithered=0) or its floor or ceiling (dithered=1); odd widths pad
    the last low nibble with 0."""
    w, h, px = read_ppm_pixels(ppm)
    data = open(raw, "rb").read()
    rb = (w + 1) // 2
    if len(data) != rb * h:
        return "size %d, expected %d" % (len(data), rb * h)
    for i, p in enumerate(px):
        x, y = i % w, i // w
        b = data[y * rb + x // 2]
        got = (b & 15) if x & 1 else (b >> 4)
        num = (77 * p[0] + 150 * p[1] + 29 * p[2]) * 15
        lo, hi = num // 65280, -(-num // 65280)
        want = (lo, hi) if dithered == "1" else ((num + 32640) // 65280,)
        if got not in want:
            return "pixel (%d,%d): rgb %s became level %d, expected %s" % (x, y, p, got, want)
    if w & 1:
        for y in range(h):
            if data[y * rb + rb - 1] & 15:
                return "row %d: the pad nibble is not 0" % y
    return "ok"


def cmd_pty(cmd):
    import pty
    master, slave = pty.openpty()
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=slave, stderr=subprocess.PIPE)
    os.close(slave)
    got = [0]

    def drain():                      # so a program writing to the tty never blocks
        while True:
            try:
                r, _, _ = select.select([master], [], [], 0.2)
                if not r:
                    if p.poll() is not None:
                        return
                    continue
                chunk = os.read(master, 65536)
            except OSError:           # EIO once the last slave fd is closed
                return
            if not chunk:
                return
            got[0] += len(chunk)

    t = threading.Thread(target=drain)
    t.start()
    err = p.stderr.read()
    rc = p.wait()
    t.join(10)
    os.close(master)
    sys.stderr.buffer.write(err)
    return "%d %d" % (rc, got[0])


def proc_cpu_seconds(pid):
    """utime + stime of a running process, from /proc/PID/stat."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def cmd_stream(w, h, rows, cmd):
    """How much of the renderer's own CPU work was done when the header and
    the first ROWS rows had arrived, against its whole CPU time: a streaming
    renderer writes them after a small part of its work; one that buffers the
    frame, after all of it. CPU time, not wall time, so other load on the
    machine does not move the figure."""
    need = len(ppm_header(int(w), int(h))) + int(rows) * int(w) * 3
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.DEVNULL)
    got, cpu_first = 0, None
    while True:
        chunk = p.stdout.read1(1 << 16)
        if not chunk:
            break
        got += len(chunk)
        if cpu_first is None and got >= need:
            try:
                cpu_first = proc_cpu_seconds(p.pid)
            except OSError:
                cpu_first = -1
    _, status, usage = os.wait4(p.pid, 0)
    rc = p.returncode = os.waitstatus_to_exitcode(status)
    cpu_total = usage.ru_utime + usage.ru_stime
    return "%.4f %.4f %d %d" % (cpu_first if cpu_first is not None else -1, cpu_total, got, rc)


# ---- hostile scenes ----------------------------------------------------------

KEYWORDS = ("sphere box plane camera light_source area_light adaptive jitter circular orient "
            "pigment finish texture color rgb rgbft location look_at aperture blur_samples "
            "focal_point reflection phong specular scale translate #declare #include "
            "global_settings max_trace_level background x y z pi sqrt pow").split()
PUNCT = list("{}<>(),+-*/;=\"") + ["/*", "*/", "//", "\n", "1", "0.5", "1e30", "-2", "Foo"]


def gen(kind, path):
    n = 100000
    if kind == "urandom":            # 1 MB of seeded pseudo-random bytes
        data = random.Random(20240607).randbytes(1000000)
    elif kind == "tokens":           # 1 MB of shuffled scene-language tokens
        r = random.Random(1234)
        out, size = [], 0
        words = KEYWORDS + PUNCT
        while size < 1000000:
            w = r.choice(words)
            out.append(w)
            size += len(w) + 1
        data = " ".join(out).encode()
    elif kind == "parens":
        data = ("#declare A = " + "(" * n + "1" + ")" * n + ";\n").encode()
    elif kind == "braces":
        data = ("{" * n + "}" * n + "\n").encode()
    elif kind == "sphere_braces":
        data = ("sphere { 0, 1 " + "texture { " * n + "\n").encode()
    elif kind == "vectors":
        data = ("sphere { " + "<" * n + "0" + ">" * n + ", 1 }\n").encode()
    elif kind == "unary":
        data = ("#declare A = " + "-" * n + "1;\n").encode()
    elif kind == "comments":         # nested block comments, closed
        data = ("/*" * n + "*/" * n + "\nsphere { 0, 1 }\n").encode()
    elif kind == "declares":         # 20000 declares, each naming the one before
        lines = ["#declare V0 = 0;"]
        lines += ["#declare V%d = V%d + 1;" % (i, i - 1) for i in range(1, 20000)]
        lines.append("camera { location <0, 0, -5> look_at 0 }")
        lines.append("light_source { <2, 3, -4> color rgb 1 }")
        lines.append("sphere { 0, V19999 / 19999 pigment { color rgb 1 } }")
        data = ("\n".join(lines) + "\n").encode()
    elif kind == "nul":              # a NUL byte between two tokens, line 2 column 15
        data = (b"camera { location <0, 0, -5> look_at 0 }\n"
                b"sphere { 0, 1 \x00 pigment { color rgb 1 } }\n")
    else:
        raise SystemExit("gen: unknown kind " + kind)
    with open(path, "wb") as f:
        f.write(data)
    return "ok"


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    cmd, args = argv[1], argv[2:]
    if cmd == "bytes":
        print(cmd_bytes(*args))
    elif cmd == "swapped":
        print(cmd_swapped(*args))
    elif cmd == "psnr":
        print(cmd_psnr(*args))
    elif cmd == "rgb565":
        print(cmd_rgb565(*args))
    elif cmd == "gray8":
        print(cmd_gray8(*args))
    elif cmd == "gray4":
        print(cmd_gray4(*args))
    elif cmd == "pty":
        print(cmd_pty(args))
    elif cmd == "stream":
        print(cmd_stream(args[0], args[1], args[2], args[3:]))
    elif cmd == "gen":
        print(gen(*args))
    else:
        raise SystemExit("helpers.py: unknown command " + cmd)


if __name__ == "__main__":
    main(sys.argv)

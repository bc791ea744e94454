#!/usr/bin/env python3
"""first_line.py - time to the first scanline of a streamed P6 image.

    python3 tests/bench/first_line.py [--runs N] -- COMMAND...
    e.g. python3 tests/bench/first_line.py --runs 5 -- \
             build/host/scanray -q -j 1 -W 640 -H 480 -o - scenes/soft_16x16.pov

Starts COMMAND (which must write a binary PPM to stdout), reads the stream
as it arrives and records, per run, the wall time from just before the
process is started until the header and one whole row (3 * width bytes)
have been read, and until the last byte has been read (end of stream).
Prints one line per run, "run=K first_row=SECONDS total=SECONDS bytes=N",
and a summary line with the medians. The whole stream is always read (the
process is never killed), so the total is the time a consumer waits for the
full image.

Used by tests/bench/bench.py (measure()); Python 3 standard library only.
"""
import os
import statistics
import subprocess
import sys
import time

_SPACE = b" \t\r\n\v\f"


class StreamError(Exception):
    pass


def _read_header(fd, buf):
    """Read a P6 header from fd (bytes already read are in buf).

    Returns (width, height, bytes_after_header). '#' comments are allowed
    between fields, as in any PPM.
    """
    fields = []
    pos = 0
    while True:
        # make sure there is data to look at
        while pos >= len(buf):
            chunk = os.read(fd, 65536)
            if not chunk:
                raise StreamError("stream ended inside the PPM header")
            buf += chunk
        c = buf[pos:pos + 1]
        if c == b"#":
            while True:
                nl = buf.find(b"\n", pos)
                if nl >= 0:
                    pos = nl + 1
                    break
                chunk = os.read(fd, 65536)
                if not chunk:
                    raise StreamError("stream ended inside a header comment")
                buf += chunk
            continue
        if c in _SPACE:
            pos += 1
            continue
        # a field: read to the next whitespace
        end = pos
        while True:
            while end >= len(buf):
                chunk = os.read(fd, 65536)
                if not chunk:
                    raise StreamError("stream ended inside the PPM header")
                buf += chunk
            if buf[end:end + 1] in _SPACE:
                break
            end += 1
        fields.append(buf[pos:end])
        pos = end
        if len(fields) == 4:
            pos += 1          # exactly one whitespace byte ends the header
            break
    if fields[0] != b"P6":
        raise StreamError("not a binary PPM (P6): %r" % fields[0])
    width, height, maxval = (int(f) for f in fields[1:])
    if maxval != 255:
        raise StreamError("maxval %d, expected 255" % maxval)
    return width, height, buf[pos:]


def time_stream(cmd):
    """Run cmd once; return (first_row_seconds, total_seconds, bytes_read)."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    fd = proc.stdout.fileno()
    try:
        width, height, rest = _read_header(fd, b"")
        have = len(rest)
        row = 3 * width
        while have < row:
            chunk = os.read(fd, 65536)
            if not chunk:
                raise StreamError("stream ended before the first row")
            have += len(chunk)
        t_first = time.perf_counter() - t0
        while True:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                break
            have += len(chunk)
        t_total = time.perf_counter() - t0
    finally:
        proc.stdout.close()
        rc = proc.wait()
    if rc != 0:
        raise StreamError("command exited with status %d" % rc)
    if have != 3 * width * height:
        raise StreamError("read %d pixel bytes, expected %d" % (have, 3 * width * height))
    return t_first, t_total, have


def main(argv):
    runs = 5
    args = argv[1:]
    if args[:1] == ["--runs"] and len(args) >= 2:
        runs = int(args[1])
        args = args[2:]
    if args[:1] != ["--"] or len(args) < 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    cmd = args[1:]
    firsts, totals = [], []
    for k in range(runs):
        try:
            f, t, n = time_stream(cmd)
        except (StreamError, OSError) as e:
            print("first_line: %s" % e, file=sys.stderr)
            return 1
        firsts.append(f)
        totals.append(t)
        print("run=%d first_row=%.4f total=%.4f bytes=%d" % (k + 1, f, t, n))
    print("median first_row=%.4f total=%.4f runs=%d" %
          (statistics.median(firsts), statistics.median(totals), runs))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

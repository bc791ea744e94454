#!/usr/bin/env python3
"""tests/fixed/random.py - fixed point against float on random valid scenes.

    random.py SCANRAY OUTDIR N [FIRST_SEED]

For seeds FIRST_SEED .. FIRST_SEED+N-1 (default 1): generate the scene
(gen_scene.py), render it at 32x24 with --math float and --math fixed, and
require one of exactly two outcomes:
  - fixed renders (exit 0) and is within 30 dB PSNR of float, or
  - fixed refuses the scene at load: exit 2 and one message
    "FILE:LINE:COL: reason" naming the scene file.
Anything else fails: float not rendering (the generator made an invalid
scene), fixed below 30 dB, any other exit status (a trap of FIXED_TRAP=1 is
SIGILL, a sanitizer report exits 1), a sanitizer report or trap message on
stderr, a render taking over 120 s. Run it with the ASan/UBSan +
FIXED_TRAP=1 build (make O=build/asan SANITIZE=1 FIXED_TRAP=1
check-fixed-random). Seeded, deterministic; prints one line per failure and
the summary last; exit 1 on any failure. Kept: the scenes and images of
failing seeds in OUTDIR.
"""
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import gen_scene  # noqa: E402

W, H = 32, 24
MIN_DB = 30.0
SANITIZER = re.compile(r"runtime error|AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|Illegal instruction")


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    head = b"P6\n%d %d\n255\n" % (W, H)     # what scanray writes
    if not data.startswith(head):
        raise ValueError("%s: not a %dx%d P6" % (path, W, H))
    px = data[len(head):]
    if len(px) != W * H * 3:
        raise ValueError("%s: short pixel data" % path)
    return px


def psnr(a, b):
    se = sum((x - y) * (x - y) for x, y in zip(a, b))
    if se == 0:
        return math.inf
    return 10 * math.log10(255.0 * 255.0 * len(a) / se)


def render(sr, math_kind, scene, out):
    run = os.environ.get("RUN_TARGET", "").split()
    cmd = run + [sr, "-q", "--math", math_kind, "-W", str(W), "-H", str(H), "-o", out, scene]
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120)
    except subprocess.TimeoutExpired:
        return None, "timeout after 120 s"
    return p.returncode, p.stderr.decode("utf-8", "replace")


def main():
    if len(sys.argv) not in (4, 5):
        sys.stderr.write(__doc__)
        return 2
    sr, out, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    first = int(sys.argv[4]) if len(sys.argv) == 5 else 1
    os.makedirs(out, exist_ok=True)
    rendered = refused = 0
    failures = []
    worst = (math.inf, None)
    reasons = {}
    for seed in range(first, first + n):
        scene = os.path.join(out, "s%d.pov" % seed)
        with open(scene, "w") as f:
            f.write(gen_scene.generate(seed))
        fl, fx = os.path.join(out, "s%d.float.ppm" % seed), os.path.join(out, "s%d.fixed.ppm" % seed)
        why = None
        rc_f, err_f = render(sr, "float", scene, fl)
        if rc_f != 0 or SANITIZER.search(err_f):
            why = "float did not render (exit %s): %s" % (rc_f, err_f.strip()[:300])
        else:
            rc_x, err_x = render(sr, "fixed", scene, fx)
            if SANITIZER.search(err_x):
                why = "sanitizer or trap (exit %s): %s" % (rc_x, err_x.strip()[:300])
            elif rc_x == 0:
                try:
                    db = psnr(read_ppm(fx), read_ppm(fl))
                except (OSError, ValueError) as e:
                    db, why = 0.0, str(e)
                if why is None and db < MIN_DB:
                    why = "fixed %.2f dB from float (min %g)" % (db, MIN_DB)
                if why is None:
                    rendered += 1
                    if db < worst[0]:
                        worst = (db, seed)
            elif rc_x == 2:
                lines = [l for l in err_x.strip().split("\n") if l]
                m = re.match(r"^scanray: " + re.escape(scene) + r":(\d+):(\d+): (\S.*)$", lines[0]) if len(lines) == 1 else None
                if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
                    why = "refused without FILE:LINE:COL: reason: %s" % err_x.strip()[:300]
                else:
                    refused += 1
                    key = re.sub(r"[-0-9.]+", "N", m.group(3))[:70]
                    reasons[key] = reasons.get(key, 0) + 1
            elif rc_x is not None and rc_x < 0:
                why = "fixed killed by signal %d%s: %s" % (-rc_x, " (SIGILL: a FIXED_TRAP=1 overflow trap)"
                                                           if -rc_x == 4 else "", err_x.strip()[:300])
            else:
                why = "fixed exit %s: %s" % (rc_x, err_x.strip()[:300])
        if why:
            failures.append(seed)
            print("fixed-random: seed %d FAIL: %s" % (seed, why))
        else:
            for f in (scene, fl, fx):
                if os.path.exists(f):
                    os.remove(f)
    for key, count in sorted(reasons.items(), key=lambda kv: -kv[1]):
        print("fixed-random: refused %d x: %s" % (count, key))
    print("fixed-random: %d scenes (seeds %d..%d): %d rendered within %g dB (worst %.1f dB, seed %s), "
          "%d refused with a message, %d failed%s"
          % (n, first, first + n - 1, rendered, MIN_DB, worst[0], worst[1], refused, len(failures),
             (": seeds " + " ".join(map(str, failures[:50]))) if failures else ""))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

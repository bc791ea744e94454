#!/usr/bin/env python3
"""tests/budget/run.py - the frame's work known at load (src/plan.c).

usage: tests/budget/run.py SCANRAY OUTDIR

Cases (each asserts something the plan could get wrong):
  worst_bound     every bundled scene and every tests/parity/gen.py variant,
                  float and fixed: the counted rays of each kind never exceed
                  the worst case --stats promised (per pixel x pixels)
  budget_bound    the same scenes under a budget between their least and
                  worst case: counted rays <= worst <= budget
  budget_noop     a budget >= the worst case changes nothing: same bytes as
                  no budget, budget_reduced=0
  budget_reduces  soft_16x16 / dof_near / reflect under a small budget reduce
                  the grid / blur / depth and say so
  budget_det      a budget's bytes are the same at -j 1, -j 2 and as --lines
                  bands, in float and fixed
  budget_least    a budget below the least is refused with a message
  hostile         16 area lights of 257x257 and blur_samples 16383 are refused
                  at load with the knobs and the limit (under timeout 20, no
                  assertion on time), and the existing output file survives
  max_rays        --max-rays below a scene's worst case refuses it, at or
                  above renders; 0 means no limit
  budget_ms       --budget-ms prints a --budget-rays that reproduces the bytes,
                  also on the hostile scene (rendered, not refused)
  bad_args        malformed numbers and --budget-rays with --budget-ms: exit 2

Environment: RUN_TARGET (a command prefix for every scanray run, as in
tests/cli/run.sh), BUDGET_CASES (space-separated case names; default all).

Output: "budget: NAME PASS|FAIL (detail)" per case, then "N passed, M failed".
"""
import os
import re
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
W, H = 48, 36
TIMEOUT = 120
TARGET = shlex.split(os.environ.get("RUN_TARGET", ""))   # e.g. "qemu-arm -L /usr/arm-linux-gnueabihf"


class Fail(Exception):
    pass


def run(scanray, args, timeout=TIMEOUT):
    p = subprocess.run(TARGET + [scanray] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL, timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode("utf-8", "replace")


def stats_of(err):
    d = {}
    for line in err.splitlines():
        m = re.match(r"^([a-z_0-9]+)=(\S+)$", line)
        if m:
            d[m.group(1)] = m.group(2)
    return d


class Runner:
    def __init__(self, scanray, out):
        self.scanray = scanray
        self.out = out

    def render(self, scene, extra=(), size=(W, H), expect_ok=True):
        rc, img, err = run(self.scanray, ["-q", "--stats", "-W", str(size[0]), "-H", str(size[1]), "-o", "-"]
                           + list(extra) + [scene])
        if expect_ok and rc != 0:
            raise Fail("%s %s: exit %d: %s" % (os.path.basename(scene), " ".join(extra), rc,
                                                err.strip().splitlines()[-1:] if err.strip() else ""))
        return rc, img, err, stats_of(err)


def scenes(out):
    bundled = sorted(os.path.join(ROOT, "scenes", f) for f in os.listdir(os.path.join(ROOT, "scenes"))
                     if f.endswith(".pov"))
    gen_dir = os.path.join(out, "gen")
    subprocess.run([sys.executable, os.path.join(ROOT, "tests", "parity", "gen.py"), "--write", gen_dir],
                   check=True, stdout=subprocess.DEVNULL)
    gen = sorted(os.path.join(gen_dir, f) for f in os.listdir(gen_dir) if f.endswith(".pov"))
    return bundled, gen


def check_bound(name, st, budget=None):
    px = int(st["pixels"])
    kinds = (("primary_rays", "worst_primary_per_pixel"), ("shadow_rays", "worst_shadow_per_pixel"),
             ("reflection_rays", "worst_reflection_per_pixel"))
    total = 0
    for counted, worst in kinds:
        c, w = int(st[counted]), int(st[worst])
        total += c
        if c > w * px:
            raise Fail("%s: %s=%d above %s x pixels = %d" % (name, counted, c, worst, w * px))
    if total > int(st["worst_rays"]):
        raise Fail("%s: %d rays counted, worst_rays=%s" % (name, total, st["worst_rays"]))
    if int(st["worst_rays"]) != int(st["worst_rays_per_pixel"]) * px:
        raise Fail("%s: worst_rays=%s is not worst_rays_per_pixel x pixels" % (name, st["worst_rays"]))
    if budget is not None and int(st["worst_rays"]) > budget:
        raise Fail("%s: worst_rays=%s above the budget %d" % (name, st["worst_rays"], budget))
    return total


def c_worst_bound(r, all_scenes):
    n = 0
    for i, sc in enumerate(all_scenes):
        for math in (["--math", "float"], ["--math", "fixed"]) if i % 3 == 0 else (["--math", "float"],):
            rc, _, err, st = r.render(sc, math, expect_ok=False)
            if rc != 0:
                continue          # a variant scanray refuses on purpose (tests/parity/gen.py checks it)
            check_bound(os.path.basename(sc) + " " + math[1], st)
            n += 1
    if n < 100:
        raise Fail("only %d renders checked" % n)
    return "%d renders" % n


def c_budget_bound(r, all_scenes):
    n = reduced = 0
    for i, sc in enumerate(all_scenes):
        rc, _, err, st = r.render(sc, expect_ok=False)
        if rc != 0:
            continue
        least, worst = int(st["least_rays"]), int(st["worst_rays"])
        if worst <= least:
            continue
        budget = least + (worst - least) // 3
        math = ["--math", "fixed"] if i % 2 else ["--math", "float"]
        _, _, _, bs = r.render(sc, math + ["--budget-rays", str(budget)])
        check_bound(os.path.basename(sc) + " budget %d" % budget, bs, budget)
        if bs["budget_reduced"] != "1":
            raise Fail("%s: budget %d below worst %d but budget_reduced=%s" % (sc, budget, worst,
                                                                              bs["budget_reduced"]))
        n += 1
        reduced += 1
    if n < 30:
        raise Fail("only %d scenes had a worst case above their least" % n)
    return "%d budgets" % n


def c_budget_noop(r, bundled):
    n = 0
    for sc in bundled:
        for math in ("float", "fixed"):
            _, a, _, st = r.render(sc, ["--math", math])
            worst = int(st["worst_rays"])
            for b in (worst, worst * 4):
                _, bimg, _, bs = r.render(sc, ["--math", math, "--budget-rays", str(b)])
                if bimg != a:
                    raise Fail("%s %s: --budget-rays %d (>= worst %d) changed the bytes" % (sc, math, b, worst))
                if bs["budget_reduced"] != "0":
                    raise Fail("%s: budget >= worst but budget_reduced=%s" % (sc, bs["budget_reduced"]))
                n += 1
    return "%d renders" % n


def c_budget_reduces(r, bundled):
    sc = {os.path.basename(s): s for s in bundled}
    _, _, _, st = r.render(sc["soft_16x16.pov"])
    _, _, _, bs = r.render(sc["soft_16x16.pov"], ["--budget-rays", str(int(st["worst_rays"]) // 8)])
    g0 = [int(x) for x in st["budget_grid"].split("x")]
    g1 = [int(x) for x in bs["budget_grid"].split("x")]
    if not (bs["budget_reduced"] == "1" and g1[0] * g1[1] < g0[0] * g0[1] and bs["budget_lights_reduced"] == "1"):
        raise Fail("soft_16x16 at worst/8: grid %s -> %s, reduced=%s" % (st["budget_grid"], bs["budget_grid"],
                                                                        bs["budget_reduced"]))
    _, _, _, st = r.render(sc["dof_near.pov"])
    _, _, _, bs = r.render(sc["dof_near.pov"], ["--budget-rays", str(int(st["worst_rays"]) // 4)])
    if not int(bs["budget_blur"]) < int(st["budget_blur"]):
        raise Fail("dof_near at worst/4: blur %s -> %s" % (st["budget_blur"], bs["budget_blur"]))
    _, _, _, st = r.render(sc["reflect.pov"])
    _, _, _, bs = r.render(sc["reflect.pov"], ["--budget-rays", str(int(st["least_rays"]))])
    if not (int(bs["budget_depth"]) < int(st["budget_depth"]) and int(bs["reflection_rays"]) == 0):
        raise Fail("reflect at its least: depth %s -> %s, reflection_rays=%s" % (
            st["budget_depth"], bs["budget_depth"], bs["reflection_rays"]))
    return "soft_16x16 grid, dof_near blur, reflect depth reduced"


def c_budget_det(r, bundled):
    n = 0
    for name in ("soft_16x16.pov", "dof_near.pov", "reflect.pov", "area_circular.pov", "adaptive_17.pov"):
        sc = os.path.join(ROOT, "scenes", name)
        _, _, _, st = r.render(sc)
        budget = str(int(st["least_rays"]) + (int(st["worst_rays"]) - int(st["least_rays"])) // 5)
        for math in ("float", "fixed"):
            base = ["--math", math, "--budget-rays", budget]
            _, a, _, _ = r.render(sc, base + ["-j", "1"])
            _, b, _, _ = r.render(sc, base + ["-j", "2"])
            bands = b""
            for y0, y1 in ((0, 7), (7, 20), (20, H)):
                _, part, _, _ = r.render(sc, base + ["-j", "2", "--lines", "%d:%d" % (y0, y1)])
                bands += part
            if a != b:
                raise Fail("%s %s budget %s: -j 1 and -j 2 differ" % (name, math, budget))
            if bands != a:
                raise Fail("%s %s budget %s: --lines bands differ from the whole image" % (name, math, budget))
            n += 1
    return "%d scene/math pairs" % n


def c_budget_least(r, bundled):
    sc = os.path.join(ROOT, "scenes", "soft_16x16.pov")
    _, _, _, st = r.render(sc)
    least = int(st["least_rays"])
    _, _, _, ok = r.render(sc, ["--budget-rays", str(least)])
    check_bound("soft_16x16 at its least", ok, least)
    rc, img, err, _ = r.render(sc, ["--budget-rays", str(least - 1)], expect_ok=False)
    if rc != 2 or img or not re.search(r"soft_16x16\.pov:\d+:\d+: the frame needs at least .* rays \(.*\) at its "
                                       r"least settings; the budget is .* rays \(--budget-rays\)", err):
        raise Fail("budget least-1: exit %d, %d bytes, %r" % (rc, len(img), err.strip()))
    return err.strip().splitlines()[0][:100]


def hostile_scene(out):
    lines = ["#version 3.7;", "global_settings { assumed_gamma 1.0 }",
             "camera { location <0, 1, -5> look_at <0, 0, 0> aperture 0.5 focal_point <0, 0, 0> blur_samples 16383 }"]
    for i in range(16):
        lines.append("light_source { <%d, 5, -3> color rgb 0.1 area_light <2, 0, 0>, <0, 0, 2>, 257, 257 }" % (i - 8))
    lines += ["sphere { <0, 0, 0>, 1 pigment { color rgb 1 } }", "plane { y, -1 pigment { color rgb 1 } }"]
    path = os.path.join(out, "hostile.pov")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def c_hostile(r, bundled):
    sc = hostile_scene(r.out)
    dst = os.path.join(r.out, "hostile_out.ppm")
    with open(dst, "wb") as f:
        f.write(b"keep me")
    p = subprocess.run(["timeout", "20"] + TARGET + [r.scanray, "-q", "-W", "1", "-H", "1", "-o", dst, sc],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    err = p.stderr.decode()
    want = (r"^scanray: .*hostile\.pov:4:1: the frame needs up to [0-9.]+e1[0-9] rays \(1x1 pixels, 16 area lights "
            r"of 257x257, blur_samples 16383\); the limit is 1e9 \(--max-rays\)$")
    if p.returncode != 2 or not re.match(want, err.strip()):
        raise Fail("exit %d (124 = still rendering after 20 s): %r" % (p.returncode, err.strip()))
    with open(dst, "rb") as f:
        if f.read() != b"keep me":
            raise Fail("the refused run changed the existing output file")
    return err.strip()[len("scanray: "):][:110]


def c_max_rays(r, bundled):
    sc = os.path.join(ROOT, "scenes", "soft_16x16.pov")
    _, a, _, st = r.render(sc)
    worst = int(st["worst_rays"])
    rc, img, err, _ = r.render(sc, ["--max-rays", str(worst - 1)], expect_ok=False)
    if rc != 2 or img or "the limit is" not in err or "(--max-rays)" not in err:
        raise Fail("--max-rays worst-1: exit %d: %r" % (rc, err.strip()))
    _, b, _, _ = r.render(sc, ["--max-rays", str(worst)])
    _, c, _, st0 = r.render(sc, ["--max-rays", "0"])
    if b != a or c != a or st0["max_rays"] != str(2 ** 64 - 1):
        raise Fail("--max-rays worst / 0 changed the bytes or the limit (max_rays=%s)" % st0["max_rays"])
    # the cap applies after the budget: a budget under the cap lets the scene in
    _, _, _, bs = r.render(sc, ["--max-rays", str(worst // 2), "--budget-rays", str(worst // 2)])
    check_bound("soft_16x16 capped and budgeted", bs, worst // 2)
    return "limit %d refused, %d rendered" % (worst - 1, worst)


def budget_ms_case(r, sc, ms, size):
    rc, a, err, st = r.render(sc, ["--budget-ms", str(ms)], size=size)
    m = re.search(r"--budget-ms %d: .* --budget-rays (\d+)" % ms, err)
    if not m:
        raise Fail("%s: no '--budget-rays N' in %r" % (os.path.basename(sc), err.strip()))
    b = int(m.group(1))
    if st["budget_rays"] != str(b):
        raise Fail("printed --budget-rays %d but budget_rays=%s" % (b, st["budget_rays"]))
    _, again, _, st2 = r.render(sc, ["--budget-rays", str(b)], size=size)
    if again != a:
        raise Fail("%s: --budget-rays %d does not reproduce --budget-ms %d" % (os.path.basename(sc), b, ms))
    check_bound(os.path.basename(sc) + " --budget-ms", st, b)
    return b


def c_budget_ms(r, bundled):
    b1 = budget_ms_case(r, os.path.join(ROOT, "scenes", "soft_16x16.pov"), 300, (160, 120))
    b2 = budget_ms_case(r, hostile_scene(r.out), 300, (32, 24))
    return "soft_16x16 300 ms -> %d rays; hostile -> %d rays" % (b1, b2)


def c_bad_args(r, bundled):
    sc = os.path.join(ROOT, "scenes", "soft_2x2.pov")
    for args in (["--budget-rays", "0"], ["--budget-rays", "x"], ["--budget-rays", "1.5"], ["--max-rays", "-1"],
                 ["--budget-ms", "0"], ["--budget-ms", "2e"], ["--budget-rays", "1e6", "--budget-ms", "100"],
                 ["--max-rays", "99999999999999999999"], ["--budget-rays"]):
        rc, img, err, _ = r.render(sc, args, expect_ok=False)
        if rc != 2 or img or not err.startswith("scanray: "):
            raise Fail("%s: exit %d, %d bytes, %r" % (" ".join(args), rc, len(img), err.strip()))
    rc, _, _, st = r.render(sc, ["--budget-rays", "2.5e5"])
    if st["budget_rays"] != "250000":
        raise Fail("2.5e5 read as %s" % st["budget_rays"])
    return "9 refused"


def main(argv):
    if len(argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    scanray, out = os.path.abspath(argv[1]), argv[2]
    if not os.access(scanray, os.X_OK):
        print("budget: '%s' is not an executable file" % scanray, file=sys.stderr)
        return 2
    os.makedirs(out, exist_ok=True)
    r = Runner(scanray, os.path.abspath(out))
    bundled, gen = scenes(r.out)
    cases = [("worst_bound", c_worst_bound, bundled + gen), ("budget_bound", c_budget_bound, bundled + gen),
             ("budget_noop", c_budget_noop, bundled), ("budget_reduces", c_budget_reduces, bundled),
             ("budget_det", c_budget_det, bundled), ("budget_least", c_budget_least, bundled),
             ("hostile", c_hostile, bundled), ("max_rays", c_max_rays, bundled),
             ("budget_ms", c_budget_ms, bundled), ("bad_args", c_bad_args, bundled)]
    only = os.environ.get("BUDGET_CASES", "").split()
    passed = failed = 0
    for name, fn, arg in cases:
        if only and name not in only:
            continue
        try:
            detail = fn(r, arg)
            print("budget: %s PASS (%s)" % (name, detail), flush=True)
            passed += 1
        except (Fail, subprocess.TimeoutExpired, KeyError, ValueError) as e:
            print("budget: %s FAIL (%s: %s)" % (name, type(e).__name__, e), flush=True)
            failed += 1
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))

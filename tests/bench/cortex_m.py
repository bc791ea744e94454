#!/usr/bin/env python3
"""cortex_m.py - the Cortex-M figures of the benchmark: flash, RAM and
instructions per pixel of the bare-metal images (port/cortex-m/README.md).

    python3 tests/bench/cortex_m.py [--quick] BUILD_ROOT OUTDIR

Runs, from the top of the tree,

    make PORT=cortex-m O=BUILD_ROOT size            flash / RAM / stack per image
    make PORT=cortex-m O=BUILD_ROOT size-features   flash per SR_ENABLE_* compiled out
    make PORT=cortex-m O=BUILD_ROOT cycles          instructions per pixel (QEMU -icount)

(--quick: size and cycles only), parses what they print and writes
OUTDIR/cortex_m.csv, OUTDIR/cortex_m.json and each target's output in
OUTDIR/cortex-m/TARGET.log. bench.py calls run() and keeps the result in
summary.json under "cortex_m"; report.py renders it. Run alone, it prints the
JSON. The port's knobs (SR_CM_SCENE, SR_CM_BLOCK, ...) come from the
environment, as for any make run; make's own MAKEFLAGS are not passed on, so
`make bench CC=...` does not reach the cross compiler.
"""
import csv
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
NA = "n/a"

# the images `size` and `cycles` report, in their order (port/cortex-m/port.mk)
IMAGES = [
    # (image, cycles.sh name, CPU, core)
    ("scanray", "fixed", "Cortex-M3 (mps2-an385)", "fixed point"),
    ("scanray-m3-softfloat", "softfloat", "Cortex-M3 (mps2-an385)", "float, soft-float"),
    ("scanray-m4f", "m4f", "Cortex-M4F (mps2-an386)", "float, FPv4-SP"),
]
TARGETS_FULL = ["size", "size-features", "cycles"]
TARGETS_QUICK = ["size", "cycles"]
CSV_FIELDS = ["section", "image", "cpu", "core", "text", "data", "bss", "flash", "stack_hw",
              "stack", "ram", "block", "used", "worker", "instructions_per_pixel",
              "render_ticks", "insns_per_tick", "pixels", "math_fixed", "compiled_out",
              "flash_delta"]


def _int(s):
    try:
        return int(s)
    except (TypeError, ValueError):
        return None


def parse_size(text):
    """`make size`: {image: dict(flash, data, bss, stack_hw, stack, ram, block, used,
    worker, text)} and [errors] (an image whose run failed)."""
    imgs, errors = {}, []
    for line in text.splitlines():
        m = re.match(r"^(\S+\.elf)\s+((?:-?\d+\s+){8}-?\d+)\s*$", line)
        if m:
            v = [int(x) for x in m.group(2).split()]
            d = dict(zip(["flash", "data", "bss", "stack_hw", "stack", "ram", "block", "used",
                          "worker"], v))
            d["text"] = d["flash"] - d["data"]
            imgs[os.path.basename(m.group(1))[:-4]] = d
            continue
        m = re.match(r"^(\S+\.elf): run failed (.*)$", line)
        if m:
            errors.append("%s: %s" % (os.path.basename(m.group(1)), m.group(2)))
    return imgs, errors


def parse_features(text):
    """`make size-features`: [dict(image, compiled_out, text, data, bss, flash, delta)],
    the full image first."""
    rows = []
    for line in text.splitlines():
        m = re.match(r"^(\S+\.elf)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+([-+]?\d+)\s*$", line)
        if not m:
            continue
        image = os.path.basename(m.group(1))[:-4]
        f = re.match(r"^scanray-no-(.+)$", image)
        if f is None:
            out = "nothing"
        elif f.group(1) == "all":
            out = "all of the above"
        else:
            out = "SR_ENABLE_%s=0" % f.group(1).upper()
        rows.append(dict(image=image, compiled_out=out, text=int(m.group(2)),
                         data=int(m.group(3)), bss=int(m.group(4)), flash=int(m.group(5)),
                         delta=int(m.group(6))))
    return rows


def parse_cycles(text):
    """`make cycles`: {fixed|softfloat|m4f: dict(instructions_per_pixel, render_ticks,
    insns_per_tick, pixels, math_fixed, timer)} and [errors]."""
    out, errors = {}, []
    for line in text.splitlines():
        m = re.match(r"^([a-z0-9]+): (timer=.*)$", line)
        if m:
            kv = dict(p.split("=", 1) for p in m.group(2).split() if "=" in p)
            out[m.group(1)] = dict(
                instructions_per_pixel=_int(kv.get("instructions_per_pixel")),
                render_ticks=_int(kv.get("render_ticks")),
                insns_per_tick=kv.get("insns_per_tick"), pixels=_int(kv.get("pixels")),
                math_fixed=_int(kv.get("math_fixed")), timer=kv.get("timer"))
            continue
        m = re.match(r"^(\S+\.elf): run failed (.*)$", line)
        if m:
            errors.append("%s: %s" % (os.path.basename(m.group(1)), m.group(2)))
        elif re.search(r"is not the fixed-point build", line):
            errors.append(line.strip())
    return out, errors


def build_config(build):
    """Scene, image size, block, stack and compiler line of the M3 image, from the
    flags files port.mk keeps beside its objects (n/a when they are not there)."""
    cfg = dict(scene=NA, width=None, height=None, block=None, stack=None, cc=NA)

    def read(name):
        try:
            with open(os.path.join(build, "m3", name)) as fh:
                return fh.read().strip()
        except OSError:
            return ""
    port, core, link = read("port.flags"), read("core.flags"), read("link.flags")
    for key, pat in (("width", r"-DSR_CM_WIDTH=(\d+)"), ("height", r"-DSR_CM_HEIGHT=(\d+)"),
                     ("block", r"-DSR_CM_BLOCK_SIZE=(\d+)")):
        m = re.search(pat, port)
        cfg[key] = int(m.group(1)) if m else None
    m = re.search(r"(\S+\.pov)\s*$", port)
    if m:
        cfg["scene"] = m.group(1)
    m = re.search(r"__stack_size=(\d+)", link)
    if m:
        cfg["stack"] = int(m.group(1))
    if core:
        cfg["cc"] = core.split()[0]
        opt = [w for w in core.split() if re.match(r"^-O[0-9sgz]?$", w)]
        cfg["opt"] = " ".join(opt) or NA
    return cfg


def tool_version(cmd):
    try:
        p = subprocess.run(cmd + ["--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, errors="replace")
        return (p.stdout.strip().splitlines() or [NA])[0]
    except OSError:
        return NA


def make_env():
    env = dict(os.environ)
    for k in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "GNUMAKEFLAGS"):
        env.pop(k, None)
    return env


def run(build_root, outdir, quick=False, log=print):
    """Run the targets, parse, write cortex_m.csv / .json. Returns the summary dict."""
    build_root = os.path.abspath(build_root)
    logdir = os.path.join(outdir, "cortex-m")
    os.makedirs(logdir, exist_ok=True)
    jobs = str(os.cpu_count() or 1)
    res = dict(build_root=build_root, targets={}, quick=quick, images=[], features=[],
               errors=[], jobs=jobs)
    texts = {}
    for t in (TARGETS_QUICK if quick else TARGETS_FULL):
        cmd = ["make", "--no-print-directory", "-j" + jobs, "PORT=cortex-m", "O=" + build_root, t]
        log("cortex-m: %s" % " ".join(cmd))
        t0 = time.time()
        p = subprocess.run(cmd, cwd=ROOT, env=make_env(), stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, errors="replace")
        dt = time.time() - t0
        texts[t] = p.stdout
        with open(os.path.join(logdir, t + ".log"), "w") as fh:
            fh.write("$ cd %s && %s\n%s(exit status %d, %.1f s)\n" % (ROOT, " ".join(cmd),
                                                                      p.stdout, p.returncode, dt))
        res["targets"][t] = dict(seconds=dt, status=p.returncode,
                                 log=os.path.join(logdir, t + ".log"))
        log("cortex-m: %s: exit status %d in %.1f s" % (t, p.returncode, dt))
        if p.returncode != 0:
            tail = [ln for ln in p.stdout.strip().splitlines() if not re.match(r"^  [A-Z]+ ", ln)]
            res["targets"][t]["error"] = " / ".join(tail[-3:])
    for t in TARGETS_FULL:
        if t not in texts:
            res["targets"][t] = dict(skipped="--quick")
    build = os.path.join(build_root, "cortex-m")
    res["config"] = build_config(build)
    cc = res["config"]["cc"]
    res["config"]["cc_version"] = tool_version([cc]) if cc != NA else NA
    res["config"]["qemu_version"] = tool_version([os.environ.get("QEMU_SYSTEM_ARM",
                                                                 "qemu-system-arm")])
    sizes, e1 = parse_size(texts.get("size", ""))
    cyc, e2 = parse_cycles(texts.get("cycles", ""))
    res["errors"] = ["size: " + e for e in e1] + ["cycles: " + e for e in e2]
    for image, name, cpu, core in IMAGES:
        d = dict(image=image, cpu=cpu, core=core)
        d.update(sizes.get(image, {}))
        c = cyc.get(name, {})
        d.update(c)
        if image == "scanray" and c.get("math_fixed") == 0:
            d["core"] = "float, soft-float (no src/real_fixed.c)"
        res["images"].append(d)
    res["features"] = parse_features(texts.get("size-features", ""))
    write_csv(res, os.path.join(outdir, "cortex_m.csv"))
    with open(os.path.join(outdir, "cortex_m.json"), "w") as fh:
        json.dump(res, fh, indent=1)
    return res


def write_csv(res, path):
    with open(path, "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=CSV_FIELDS, extrasaction="ignore")
        wr.writeheader()
        for d in res["images"]:
            row = {k: (NA if d.get(k) is None else d.get(k)) for k in CSV_FIELDS}
            row["section"] = "image"
            wr.writerow(row)
        for d in res["features"]:
            row = {k: NA for k in CSV_FIELDS}
            row.update(section="feature", image=d["image"], compiled_out=d["compiled_out"],
                       text=d["text"], data=d["data"], bss=d["bss"], flash=d["flash"],
                       flash_delta=d["delta"])
            wr.writerow(row)


def _why(res, target):
    """Why TARGET failed: its images' messages (the first, and how many), else make's
    last lines; [] when it succeeded."""
    t = res["targets"][target]
    errs = [e[len(target) + 2:] for e in res["errors"] if e.startswith(target + ": ")]
    if errs:
        return [errs[0] + (" (and %d more)" % (len(errs) - 1) if len(errs) > 1 else "")]
    return [t["error"]] if t.get("error") else []


def checks(res):
    """[(name, ok, detail)]: the figures parse and hang together (no thresholds)."""
    out = []
    t = res["targets"]
    imgs = res["images"]
    bad = []
    for d in imgs:
        if d.get("flash") is None:
            if not _why(res, "size"):
                bad.append("%s: no row" % d["image"])
        elif not (d["flash"] > 0 and 0 < d["stack_hw"] <= d["stack"] and
                  d["ram"] == d["data"] + d["bss"] + d["stack_hw"] and
                  0 < d["used"] <= d["block"] <= d["bss"]):
            bad.append("%s: %s" % (d["image"], {k: d[k] for k in ("flash", "ram", "stack_hw",
                                                                   "stack", "used", "block")}))
    detail = "; ".join(bad + _why(res, "size"))
    out.append(("cortex-m: make size parses", t["size"]["status"] == 0 and not bad,
                "%.1f s" % t["size"]["seconds"] + ("; " + detail if detail else "")))
    if "status" in t["cycles"]:
        bad = []
        for d in imgs:
            if not (d.get("instructions_per_pixel") or 0) > 0 and not _why(res, "cycles"):
                bad.append("%s: no instructions/pixel" % d["image"])
        w, h = res["config"]["width"], res["config"]["height"]
        if w and h and any(d.get("pixels") not in (None, w * h) for d in imgs):
            bad.append("pixels != %dx%d" % (w, h))
        if imgs[0].get("math_fixed") == 0:
            bad.append("scanray.elf is not the fixed-point build")
        detail = "; ".join(bad + _why(res, "cycles"))
        out.append(("cortex-m: make cycles parses", t["cycles"]["status"] == 0 and not bad,
                    "%.1f s" % t["cycles"]["seconds"] + ("; " + detail if detail else "")))
    if "status" in t["size-features"]:
        fs = res["features"]
        bad = []
        if len(fs) < 2 or fs[0]["compiled_out"] != "nothing" or fs[0]["delta"] != 0:
            bad.append("%d rows, the full image not first" % len(fs))
        bad += ["%s grows the flash (%+d)" % (x["compiled_out"], x["delta"])
                for x in fs if x["delta"] > 0]
        full = imgs[0].get("flash")
        if fs and full is not None and fs[0]["flash"] != full:
            bad.append("scanray.elf flash %d here, %d in size" % (fs[0]["flash"], full))
        detail = "; ".join(bad + _why(res, "size-features"))
        out.append(("cortex-m: size-features parses",
                    t["size-features"]["status"] == 0 and not bad,
                    "%.1f s" % t["size-features"]["seconds"] + ("; " + detail if detail else "")))
    return out


def main(argv):
    quick = "--quick" in argv
    args = [a for a in argv if a != "--quick"]
    if len(args) != 2:
        print("usage: cortex_m.py [--quick] BUILD_ROOT OUTDIR", file=sys.stderr)
        return 2
    os.makedirs(args[1], exist_ok=True)
    res = run(args[0], args[1], quick, log=lambda s: print(s, file=sys.stderr))
    json.dump(res, sys.stdout, indent=1)
    print()
    ok = True
    for name, good, detail in checks(res):
        ok &= good
        print("check: %-34s %s  (%s)" % (name, "PASS" if good else "FAIL", detail),
              file=sys.stderr)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

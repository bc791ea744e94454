#!/usr/bin/env python3
"""check.py - the bench's sanity checks: the numbers parse and hang together.

    python3 tests/bench/check.py OUTDIR REPORT_DIR

Reads OUTDIR/results.csv, meta.json, cortex_m.csv / cortex_m.json (or
skipped.txt) and checks what must hold whatever the machine: times > 0,
min <= median <= max, ray counts matching the knobs, PSNR rising with samples,
the Cortex-M figures consistent - never a timing threshold. Prints a line per
check and "N passed, M failed"; exits 1 if any failed.
"""
import csv
import json
import os
import sys

results = []


def check(name, ok, detail=""):
    results.append(bool(ok))
    print("check: %-36s %s%s" % (name, "PASS" if ok else "FAIL", "  (%s)" % detail if detail else ""))


def num(s):
    return None if s == "n/a" else float(s)


def main(argv):
    out, rdir = argv
    with open(os.path.join(out, "meta.json")) as f:
        meta = json.load(f)
    with open(os.path.join(out, "results.csv"), newline="") as f:
        raw = list(csv.DictReader(f))
    text = {"section", "knob", "value", "scene", "threads", "ref", "sr_times", "pov_times", "note"}
    bad, rows = [], []
    for r in raw:
        try:
            rows.append(dict(r, **{k: num(v) for k, v in r.items() if k not in text}))
        except ValueError as e:
            bad.append("%s=%s: %s" % (r["knob"], r["value"], e))
    check("results.csv parses", rows and not bad, "; ".join(bad[:3]))
    name = lambda r: "%s %s=%s" % (r["section"], r["knob"], r["value"])  # noqa: E731

    bad = [name(r) + " " + w for r in rows for w in ("sr", "pov") if r[w + "_wall_med"] is not None and
           not 0 < r[w + "_wall_min"] <= r[w + "_wall_med"] <= r[w + "_wall_max"]]
    bad += [name(r) + " trace" for r in rows if r["pov_trace_med"] is not None and r["pov_trace_med"] <= 0]
    check("times positive, min <= median <= max", not bad, ", ".join(bad[:3]))
    bad = [name(r) + ": " + r["note"] for r in rows if r["sr_wall_med"] is None]
    check("scanray rendered every variant", not bad, "; ".join(bad[:3]))
    if meta["povray"]:
        bad = meta["pov_failures"] + [name(r) for r in rows if r["section"] in ("sweep", "bvh") and
                                      r["knob"] not in ("math", "threads") and r["pov_wall_med"] is None]
        check("povray rendered every variant", not bad, "; ".join(bad[:3]))
    refs = meta["refs"]
    for ref in ("soft", "adaptive", "dof", "soft_ai", "size") + (("soft_pov",) if meta["povray"] else ()):
        check("reference %s rendered" % ref, refs.get(ref, {}).get("ok"), refs.get(ref, {}).get("note", "missing"))

    sweep = lambda knob: [r for r in rows if r["section"] == "sweep" and r["knob"] == knob]  # noqa: E731
    grid = [r for r in sweep("grid") if r["shadow_rays"]]
    base = [r for r in grid if r["value"] == "1"]
    worst = max((abs(r["shadow_rays"] / (float(r["value"]) ** 2 * base[0]["shadow_rays"]) - 1)
                 for r in grid), default=1) if base else 1
    check("grid: shadow_rays ~ n^2", len(grid) > 1 and worst < 0.10,
          "largest deviation from n^2 x shadow_rays(n=1): %.2f %%" % (100 * worst))
    bad = []
    for r in rows:
        if r["section"] == "dof":       # adaptive blur: checked just below
            continue
        want = r["width"] * r["height"] * (float(r["value"]) if r["knob"] == "blur_samples" else 1)
        if r["primary_rays"] is not None and r["primary_rays"] != want:
            bad.append("%s: %d != %d" % (name(r), r["primary_rays"], want))
    check("primary_rays = pixels x samples", not bad and any(r["primary_rays"] for r in rows), "; ".join(bad[:3]))
    # focal blur at its own settings stops each pixel early: between 1 and
    # blur_samples (24) primary rays per pixel, and POV-Ray's count beside it
    dof = [r for r in rows if r["section"] == "dof"]
    bad = ["%s: %s per pixel" % (name(r), r["primary_rays"] and r["primary_rays"] / r["pixels"])
           for r in dof if not (r["primary_rays"] and r["pixels"] and
                                r["pixels"] < r["primary_rays"] < 24 * r["pixels"])]
    check("dof: 1 < primary rays per pixel < 24", len(dof) == 2 and not bad, "; ".join(bad))
    bad = [name(r) for r in rows if r["reflection_rays"] not in (None, 0)]
    check("reflection_rays = 0 (no mirrors)", not bad, ", ".join(bad))
    for knob in ("grid", "blur_samples"):
        pts = sorted((float(r["value"]), r["sr_psnr"]) for r in sweep(knob) if r["sr_psnr"] is not None)
        check("%s: PSNR rises" % knob, len(pts) >= 3 and all(b[1] > a[1] for a, b in zip(pts, pts[1:])),
              " < ".join("%g:%.1f" % p for p in pts))
    for sec in ("sweep", "adaptive_hl"):
        for a in [r for r in rows if r["section"] == sec and r["knob"] == "adaptive"]:
            f = [r for r in rows if r["section"] == sec and r["knob"] == "full_grid" and r["value"] == a["value"]]
            check("%s %s: adaptive 1 casts fewer shadow rays" % (sec, a["value"]),
                  f and a["shadow_rays"] and f[0]["shadow_rays"] and a["shadow_rays"] < f[0]["shadow_rays"],
                  "%s vs %s" % (a["shadow_rays"], f and f[0]["shadow_rays"]))
    bvh = [r for r in rows if r["section"] == "bvh"]
    check("bvh: same primary rays, N+1 objects",
          bvh and len({r["primary_rays"] for r in bvh}) == 1 and
          all(r["objects"] == float(r["value"]) + 1 for r in bvh),
          ", ".join("%s:%s" % (r["value"], r["objects"]) for r in bvh))
    ttfl = [r for r in rows if r["section"] == "first_line"]
    check("first scanline: 0 < t <= whole image", len(ttfl) == 2 and all(
        r["first_row_min"] is not None and 0 < r["first_row_min"] and r["first_row_med"] <= r["sr_wall_med"]
        for r in ttfl), "; ".join(r["note"] for r in ttfl if r["note"]))
    x = meta.get("imagemagick")
    if x and x["imagemagick"] is not None:
        check("sr_psnr = ImageMagick PSNR", abs(x["sr_psnr"] - x["imagemagick"]) < 0.01,
              "%.4f vs %.4f" % (x["sr_psnr"], x["imagemagick"]))

    skipped = os.path.join(out, "skipped.txt")
    skipped = open(skipped).read() if os.path.exists(skipped) else ""
    if "Cortex-M" not in skipped:
        cortex_m(out)
        boards(out)
    check("plot written", os.path.exists(os.path.join(rdir, "accuracy_vs_time.png")) or "the plot" in skipped)
    print("%d passed, %d failed" % (sum(results), len(results) - sum(results)))
    return 0 if all(results) else 1


def cortex_m(out):
    try:
        with open(os.path.join(out, "cortex_m.csv"), newline="") as f:
            rows = [{k: v if k in ("kind", "image", "cpu", "core", "compiled_out") else num(v)
                     for k, v in r.items()} for r in csv.DictReader(f)]
        with open(os.path.join(out, "cortex_m.json")) as f:
            cm = json.load(f)
    except (OSError, ValueError) as e:
        check("cortex-m: results parse", False, str(e))
        return
    imgs = {r["image"]: r for r in rows if r["kind"] == "image"}
    t, cfg = cm["targets"], cm["config"]

    def target(name, bad):
        check("cortex-m: make %s parses" % name, t[name]["status"] == 0 and not bad,
              "; ".join(bad + t[name]["errors"])[:300])
    target("size", [i for i, d in imgs.items() if d["flash"] is None or not (
        d["flash"] > 0 and 0 < d["stack_hw"] <= d["stack"] and d["ram"] == d["data"] + d["bss"] + d["stack_hw"]
        and 0 < d["used"] <= d["block"] <= d["bss"])])
    target("cycles", [i for i, d in imgs.items() if not (d["instructions_per_pixel"] or 0) > 0 or
                      d["pixels"] != int(cfg["width"] or 0) * int(cfg["height"] or 0)] +
           ([] if imgs["scanray"]["math_fixed"] == 1 else ["scanray.elf is not the fixed-point build"]))
    if "size-features" in t:
        fs = [r for r in rows if r["kind"] == "feature"]
        target("size-features", (["the full image is not first"] if not fs or fs[0]["compiled_out"] != "nothing"
                                 or fs[0]["flash_delta"] != 0 else []) +
               ["%s grows the flash" % r["compiled_out"] for r in fs
                if r["flash_delta"] > 0 and "(put back)" not in r["compiled_out"]] +
               ["%s (put back) does not grow the flash" % r["compiled_out"] for r in fs
                if r["flash_delta"] <= 0 and "(put back)" in r["compiled_out"]] +
               (["full flash differs from make size"] if fs and fs[0]["flash"] != imgs["scanray"]["flash"] else []))


def boards_conventions():
    """boards.py's parse on the output shapes other ports print: cortex-m's
    cycles names, an image that reports its clock, a compiled-scene image
    (not given the count of the M0 image, which has no size row), a port
    whose cycles lines match its size rows only by order."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import boards as bd
    row = "%-42s 1000 4 900 500 600 1404 800 700 100\n"
    cm = bd.parse("cortex-m", "".join(row % ("build/cortex-m/%s.elf" % n) for n in
                                      ("scanray", "scanray-m4f", "scanray-compiled")),
                  "fixed: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=6000\n"
                  "m4f: timer=systick pixels=76800 math_fixed=0 instructions_per_pixel=2000\n"
                  "m0: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=17000"
                  " image=build/cortex-m/scanray-m0.elf\n"
                  "compiled: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=5900"
                  " image=build/cortex-m/scanray-compiled.elf\n")
    by = {r["image"]: r for r in cm}
    check("boards: cortex-m output parsed (names, clocks, parser)",
          len(cm) == 3 and by["scanray"]["instructions_per_pixel"] == 6000 and by["scanray"]["clock_hz"] == 72e6
          and by["scanray-m4f"]["clock_hz"] == 168e6 and by["scanray-m4f"]["math"] == "float"
          and by["scanray-compiled"]["parser"].startswith("no") and by["scanray"]["parser"] == "yes"
          and by["scanray-compiled"]["instructions_per_pixel"] == 5900
          and abs(by["scanray"]["frame_s_320x240"] - 6000 * 76800 / 72e6) < 0.001, repr(cm)[:300])
    # as many cycles lines as size rows, one of them the M0 image's (no size row): the compiled
    # image's row must not take its count by order (the bench once showed the M0's 16,883 there)
    sizes3 = "".join(row % ("build/cortex-m/%s.elf" % n) for n in ("scanray", "scanray-m4f", "scanray-compiled"))
    m0 = bd.parse("cortex-m", sizes3,
                  "fixed: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=6000"
                  " image=build/cortex-m/scanray.elf\n"
                  "m4f: timer=systick pixels=76800 math_fixed=0 instructions_per_pixel=2000"
                  " image=build/cortex-m/scanray-m4f.elf\n"
                  "m0: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=17000"
                  " image=build/cortex-m/scanray-m0.elf\n")
    check("boards: a cycles line naming an image without a size row gives no row its count",
          len(m0) == 3 and "instructions_per_pixel" not in {r["image"]: r for r in m0}["scanray-compiled"],
          repr(m0)[:300])
    st = bd.parse("stm32vldiscovery", row % "build/stm32vldiscovery/scanray-f100.elf",
                  "fixed: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=6500\n")
    mb = bd.parse("microbit", row % "build/microbit/scanray.elf",
                  "scanray: timer=systick pixels=76800 math_fixed=1 instructions_per_pixel=26000 "
                  "image=build/microbit/scanray.elf board=microbit cpu=Cortex-M0/nRF51822 clock_hz=16000000\n")
    check("boards: a row matched by order takes its port's clock; a reported clock wins",
          len(st) == 1 and st[0]["instructions_per_pixel"] == 6500 and st[0]["clock_hz"] == 24e6 and
          len(mb) == 1 and mb[0]["clock_hz"] == 16e6 and mb[0]["cpu"] == "Cortex-M0/nRF51822" and
          mb[0]["frame_s_320x240"] == 124.8, repr(st + mb)[:300])


def boards(out):
    """boards.py's table: every port's targets ran (or, off CI, a tool is
    missing and named), and each row's figures hang together."""
    boards_conventions()
    try:
        with open(os.path.join(out, "boards.csv"), newline="") as f:
            rows = [{k: num(v) if k in ("flash", "data", "bss", "stack_hw", "stack", "ram", "block", "used",
                                        "instructions_per_pixel", "pixels", "clock_hz", "frame_s_320x240")
                     else v for k, v in r.items()} for r in csv.DictReader(f)]
        with open(os.path.join(out, "boards.json")) as f:
            bj = json.load(f)
    except (OSError, ValueError) as e:
        check("boards: results parse", False, str(e))
        return
    check("boards: ports found (cortex-m among them)", "cortex-m" in bj["ports"], " ".join(bj["ports"]))
    for name, t in sorted(bj["targets"].items()):
        if t["status"] != 0 and t["missing"] and os.environ.get("CI") != "true":
            print("bench: *** boards: make PORT=%s %s: SKIPPED — install the Debian package %s ***"
                  % (t["port"], t["target"], t["missing"]))
            continue
        check("boards: make PORT=%s %s exits 0" % (t["port"], t["target"]), t["status"] == 0,
              "; ".join(t["errors"])[:300])
    for r in rows:
        bad = []
        if not (r["flash"] or 0) > 0:
            bad.append("flash")
        if r["stack_hw"] is None or not 0 < r["stack_hw"] <= r["stack"]:
            bad.append("stack high-water not in (0, reserved]")
        elif r["ram"] != r["data"] + r["bss"] + r["stack_hw"]:
            bad.append("ram != data + bss + stack_hw")
        if r["used"] is None or not 0 < r["used"] <= r["block"] <= r["bss"]:
            bad.append("not 0 < used <= block <= bss")
        if not (r["instructions_per_pixel"] or 0) > 0 or not (r["pixels"] or 0) > 0:
            bad.append("no instructions per pixel")
        if r["math"] not in ("fixed", "float"):
            bad.append("math unknown")
        if r["port"] in ("microbit", "hifive1") and (r["math"] != "fixed" or r["pixels"] != 320 * 240):
            bad.append("not the fixed-point image at 320x240")
        if r["frame_s_320x240"] is None or not r["clock_hz"]:
            bad.append("no clock, no frame time")
        elif abs(r["frame_s_320x240"] - r["instructions_per_pixel"] * 320 * 240 / r["clock_hz"]) > 0.01:
            bad.append("frame time != instructions/pixel x 76800 / clock")
        check("boards: %s %s figures hang together" % (r["port"], r["image"]), not bad, "; ".join(bad))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

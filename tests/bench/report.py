#!/usr/bin/env python3
"""report.py - the bench's tables and plot from its CSV/JSON.

    python3 tests/bench/report.py OUTDIR REPORT_DIR

Reads OUTDIR/results.csv, meta.json and (when the Cortex-M section ran)
cortex_m.csv / cortex_m.json and boards.csv / boards.json; writes REPORT_DIR/REPORT.md (the fixed text of
REPORT.md.in with the generated tables in its $$placeholders) and, through
gnuplot and plot.gp, REPORT_DIR/accuracy_vs_time.png.
"""
import csv
import json
import math
import os
import shutil
import statistics
import string
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def secs(x):
    return "n/a" if x is None else "%.4f" % x if x < 0.1 else "%.3f" % x if x < 10 else "%.2f" % x


def cnt(x):
    return "n/a" if x is None else "{:,}".format(int(x))


def db(x):
    return "n/a" if x is None else "inf" if math.isinf(x) else "%.2f" % x


def times(x):
    return "n/a" if x is None else "%.2f×" % x


def div(a, b):
    return a / b if a is not None and b else None


def spread(r, who):
    med = num(r[who + "_wall_med"])
    return "n/a" if med is None else "%s (%s–%s)" % (
        secs(med), secs(num(r[who + "_wall_min"])), secs(num(r[who + "_wall_max"])))


def table(head, rows, right=()):
    out = ["| " + " | ".join(head) + " |",
           "|" + "|".join("---:" if i in right else "---" for i in range(len(head))) + "|"]
    return "\n".join(out + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows])


def headlines(rows, meta, cm):
    def pick(section, knob, value=None):
        return [r for r in rows if r["section"] == section and r["knob"] == knob
                and (value is None or r["value"] == str(value))]

    def v(r, k):
        return num(r[k]) if r else None
    out = []
    hl = (pick("sweep", "size") or [None])[-1]
    if hl:
        sr_t, pov_t = [float(t) for t in hl["sr_times"].split()], [float(t) for t in hl["pov_times"].split()]
        pairs = [p / s for s, p in zip(sr_t, pov_t)]
        size = "%sx%s" % (hl["width"], hl["height"])
        out += [
            ("speed: soft_16x16 %s, POV-Ray +WT1 ÷ scanray -j 1, whole-process wall time, medians of %s "
             "interleaved runs (goal ≥ 5×, aim 10×)" % (size, hl["sr_runs"]),
             "**%s** (POV-Ray %s s, scanray %s s)" % (times(div(v(hl, "pov_wall_med"), v(hl, "sr_wall_med"))),
                                                      spread(hl, "pov"), spread(hl, "sr"))),
            ("same: median (min–max) of the per-pair ratios; ratio of the fastest runs",
             "%s (%s–%s); %s" % (times(statistics.median(pairs)) if pairs else "n/a",
                                 times(min(pairs, default=None)), times(max(pairs, default=None)),
                                 times(div(v(hl, "pov_wall_min"), v(hl, "sr_wall_min"))))),
            ("same, render only: POV-Ray Trace Time ÷ scanray `seconds=`",
             "%s (%s s vs %s s)" % (times(div(v(hl, "pov_trace_med"), v(hl, "sr_render_med"))),
                                    secs(v(hl, "pov_trace_med")), secs(v(hl, "sr_render_med")))),
            ("same: shadow rays scanray / POV-Ray; PSNR scanray vs POV-Ray; other cores busy",
             "%s / %s; %s dB; %.2f of %s" % (cnt(v(hl, "shadow_rays")), cnt(v(hl, "pov_shadow_tests")),
                                             db(v(hl, "sr_vs_pov_psnr")), v(hl, "other_cores"), meta["nproc"]))]
    full, ad = pick("adaptive_hl", "full_grid"), pick("adaptive_hl", "adaptive")
    if full and ad:
        out.append(("adaptive_17 %sx%s: 17x17 `adaptive 1` vs its full grid: shadow rays (goal ≥ 5× fewer); "
                    "PSNR adaptive vs full (goal ≥ 35 dB)" % (ad[0]["width"], ad[0]["height"]),
                    "**%s fewer** (%s vs %s); **%s dB**" % (
                        times(div(v(full[0], "shadow_rays"), v(ad[0], "shadow_rays"))),
                        cnt(v(ad[0], "shadow_rays")), cnt(v(full[0], "shadow_rays")), db(v(ad[0], "sr_psnr")))))
    for r in pick("dof", "own_settings"):
        px = v(r, "pixels")
        out.append(("focal blur: %s %sx%s at its own settings (24 samples, adaptive stop), POV-Ray +WT1 ÷ "
                    "scanray -j 1, wall medians (goal ≥ 5×, aim 10×); primary rays per pixel scanray vs "
                    "POV-Ray; PSNR vs POV-Ray (goal ≥ 40 dB)" % (r["value"], r["width"], r["height"]),
                    "**%s** (%s s vs %s s); %s vs %s; %s dB" % (
                        times(div(v(r, "pov_wall_med"), v(r, "sr_wall_med"))), spread(r, "pov"), spread(r, "sr"),
                        "%.2f" % div(v(r, "primary_rays"), px) if px else "n/a",
                        "%.2f" % div(v(r, "pov_rays"), px) if px and v(r, "pov_rays") else "n/a",
                        db(v(r, "sr_vs_pov_psnr")))))
    th = {r["value"]: r for r in pick("sweep", "threads")}
    if "1" in th and "2" in th:
        out.append(("threads: soft_16x16_g16 %sx%s, -j 1 ÷ -j 2 (goal ≥ 1.9× on 2 free cores): whole-process "
                    "wall; render `seconds=`; other cores busy" % (th["2"]["width"], th["2"]["height"]),
                    "**%s**; %s; %.2f of %s" % (times(div(v(th["1"], "sr_wall_med"), v(th["2"], "sr_wall_med"))),
                                               times(div(v(th["1"], "sr_render_med"), v(th["2"], "sr_render_med"))),
                                               v(th["2"], "other_cores"), meta["nproc"])))
    mt = {r["value"]: r for r in pick("sweep", "math")}
    if "float" in mt and "fixed" in mt:
        out.append(("fixed point on x86-64: soft_16x16_g16 %sx%s, fixed ÷ float, -j 1 (goal ≤ 2×): whole-process "
                    "wall; render `seconds=`" % (mt["fixed"]["width"], mt["fixed"]["height"]),
                    "**%s**; %s" % (times(div(v(mt["fixed"], "sr_wall_med"), v(mt["float"], "sr_wall_med"))),
                                    times(div(v(mt["fixed"], "sr_render_med"), v(mt["float"], "sr_render_med"))))))
    bvh = pick("bvh", "spheres")
    if len(bvh) > 1:
        out.append(("BVH: many_spheres %s → %s spheres: wall time ratio (goal: far slower than the objects)"
                    % (bvh[0]["value"], bvh[-1]["value"]), "scanray ×%s (render ×%s); POV-Ray ×%s" % tuple(
                        "%.2f" % (div(v(bvh[-1], k), v(bvh[0], k)) or math.nan)
                        for k in ("sr_wall_med", "sr_render_med", "pov_wall_med"))))
    for r in pick("first_line", "threads"):
        out.append(("time to first scanline, soft_16x16 %sx%s, -j %s (header + 1 row on the pipe); whole image"
                    % (r["width"], r["height"], r["value"]),
                    "%s s (%s–%s); %s s" % (secs(v(r, "first_row_med")), secs(v(r, "first_row_min")),
                                            secs(v(r, "first_row_max")), secs(v(r, "sr_wall_med")))))
    ipp = {r["image"]: num(r["instructions_per_pixel"]) for r in cm if r["kind"] == "image"}
    if ipp:
        out.append(("Cortex-M3 (no FPU): fixed point vs float in soft-float, instructions per pixel; "
                    "Cortex-M4F float", "**%s fewer** (%s vs %s); %s" % (
                        times(div(ipp["scanray-m3-softfloat"], ipp["scanray"])), cnt(ipp["scanray"]),
                        cnt(ipp["scanray-m3-softfloat"]), cnt(ipp["scanray-m4f"]))))
    return table(["figure", "measured"], out)


def all_rows(rows):
    head = ["section", "knob", "value", "scene", "size", "threads", "scanray wall s, median (min–max)",
            "scanray render s", "primary", "shadow", "reflection", "objects", "reference", "scanray RMSE",
            "scanray PSNR", "POV-Ray wall s, median (min–max)", "POV-Ray trace s", "POV-Ray shadow tests",
            "POV-Ray RMSE", "POV-Ray PSNR", "scanray vs POV-Ray dB", "other cores", "note"]
    out = []
    for r in rows:
        if r["section"] == "first_line":
            continue
        n = {k: num(r[k]) for k in r}
        out.append([r["section"], r["knob"], r["value"], r["scene"], "%sx%s" % (r["width"], r["height"]),
                    r["threads"], spread(r, "sr"), secs(n["sr_render_med"]), cnt(n["primary_rays"]),
                    cnt(n["shadow_rays"]), cnt(n["reflection_rays"]), cnt(n["objects"]), r["ref"],
                    "%.3f" % n["sr_rmse"] if n["sr_rmse"] is not None else "n/a", db(n["sr_psnr"]),
                    spread(r, "pov"), secs(n["pov_trace_med"]), cnt(n["pov_shadow_tests"]),
                    "%.3f" % n["pov_rmse"] if n["pov_rmse"] is not None else "n/a", db(n["pov_psnr"]),
                    db(n["sr_vs_pov_psnr"]), "%.2f" % n["other_cores"], r["note"]])
    return table(head, out, right=range(6, 22))


def cortex_m(cm, cmj):
    if not cm:
        return "(not measured: see the run table)", "", ""
    c, t = cmj["config"], cmj["targets"]
    config = table(["", ""], [
        ("scene, size", "`%s` at %sx%s" % (c["scene"], c["width"], c["height"])),
        ("compiler", "%s `%s`" % (c["cc"], c["opt"])), ("QEMU", c["qemu"]),
        ("targets (seconds, builds included)", ", ".join("`%s` %s s (exit %d)" % (k, x["seconds"], x["status"])
                                                         for k, x in t.items()))])
    imgs = []
    for r in (r for r in cm if r["kind"] == "image"):
        n = {k: num(r[k]) for k in r}
        imgs.append(["`%s.elf`" % r["image"], r["cpu"], r["core"],
                     "**%s** (%s + %s)" % (cnt(n["flash"]), cnt(n["text"]), cnt(n["data"])),
                     "**%s** (%s + %s + %s)" % (cnt(n["ram"]), cnt(n["data"]), cnt(n["bss"]), cnt(n["stack_hw"])),
                     "%s / %s" % (cnt(n["stack_hw"]), cnt(n["stack"])), "%s / %s" % (cnt(n["used"]), cnt(n["block"])),
                     cnt(n["worker"]), "**%s**" % cnt(n["instructions_per_pixel"])])
    images = table(["image", "CPU", "core", "flash: text + data", "RAM: data + bss + stack high-water",
                    "stack high-water / reserved", "core block: used / size", "sizeof(sr_worker)",
                    "instructions/pixel"], imgs, right=range(3, 9))
    feats = [r for r in cm if r["kind"] == "feature"]
    if not feats:
        return config, images, "(`size-features` not run: the quick run leaves it out)"
    full = num(feats[0]["flash"])
    features = table(["compiled out", "flash", "delta", "delta %", "bss"], [
        (r["compiled_out"], cnt(num(r["flash"])), "{:+,}".format(int(r["flash_delta"])),
         "%+.1f %%" % (100 * int(r["flash_delta"]) / full) if full else "n/a", cnt(num(r["bss"])))
        for r in feats], right=range(1, 5))
    return config, images, features


def frame(x):
    return "n/a" if x is None else "%.2f s" % x if x < 100 else "%.0f s (%.1f min)" % (x, x / 60)


def boards(bd, bdj):
    """The board table (boards.csv) and a line per port target that did not run."""
    if not bdj:
        return "(not measured: see the run table)"
    rows = []
    for r in bd:
        n = {k: num(r[k]) for k in r}
        rows.append([r["board"], r["cpu"], "`%s.elf` (`PORT=%s`)" % (r["image"], r["port"]), r["math"], r["parser"],
                     "**%s**" % cnt(n["flash"]),
                     "**%s** (%s + %s + %s)" % (cnt(n["ram"]), cnt(n["data"]), cnt(n["bss"]), cnt(n["stack_hw"])),
                     "**%s** (over %s px)" % (cnt(n["instructions_per_pixel"]), cnt(n["pixels"])), r["clock_note"],
                     "**%s**" % frame(n["frame_s_320x240"])])
    text = table(["board", "CPU", "image", "math", "parser", "flash", "RAM: data + bss + stack high-water",
                  "instructions/pixel", "clock used", "frame %dx%d at that clock" % (bdj["width"], bdj["height"])],
                 rows, right=range(5, 8))
    notes = []
    for t in bdj["targets"].values():
        if t["status"] != 0:
            notes.append("- `make PORT=%s %s` exit %d%s: %s" % (
                t["port"], t["target"], t["status"],
                " (install the Debian package %s)" % t["missing"] if t["missing"] else "",
                "; ".join(t["errors"])[:200]))
    return text + ("\n\nNot measured:\n" + "\n".join(notes) if notes else "")


def main(argv):
    if len(argv) != 2:
        print("usage: report.py OUTDIR REPORT_DIR", file=sys.stderr)
        return 2
    out, rdir = argv

    def load(name, read, default=None):
        if not os.path.exists(os.path.join(out, name)):
            return default
        with open(os.path.join(out, name), newline="") as f:
            return read(f)
    rows, meta = load("results.csv", lambda f: list(csv.DictReader(f))), load("meta.json", json.load)
    cm, cmj = load("cortex_m.csv", lambda f: list(csv.DictReader(f)), []), load("cortex_m.json", json.load)
    bd, bdj = load("boards.csv", lambda f: list(csv.DictReader(f)), []), load("boards.json", json.load)
    run = table(["run", ""], [
        ("date, duration", "%s, %.1f min (%s run); tree %s" % (meta["start"], meta["minutes"], meta["mode"],
                                                                meta["tree"])),
        ("machine", "`nproc` = %s, CPU: %s" % (meta["nproc"], meta["cpu"])),
        ("load average (1, 5, 15 min)", "%s at the start, %s at the end" % (meta["load_start"], meta["load_end"])),
        ("other work on the machine", "%.2f cores on average during the run" % meta["other_cores"]),
        ("scanray", "%s (binary sha256 %s…, copied before the run)" % (meta["scanray"].replace("\n", " "),
                                                                     meta["scanray_sha"])),
        ("POV-Ray", meta["povray"] or "not installed")] +
        [("skipped", s) for s in load("skipped.txt", lambda f: f.read().splitlines(), [])])
    ref = [r for r in rows if r["knob"] == "grid"]
    x, crosschecks = meta.get("imagemagick"), []
    if x:
        crosschecks.append("- sr_psnr vs ImageMagick `compare -metric PSNR` on %s: %s dB vs %s dB (%s)." % (
            x["pair"], "%.4f" % x["sr_psnr"], "%.4f" % x["imagemagick"] if x["imagemagick"] else "n/a",
            x["version"]))
    crosschecks.append("- The scanray reference (soft_16x16, %s) vs POV-Ray's render of the same converged "
                       "scene: %s dB." % (ref[0]["ref"] if ref else "n/a", db(meta["ref_vs_pov"])))
    cm_config, cm_images, features = cortex_m(cm, cmj)
    with open(os.path.join(HERE, "REPORT.md.in")) as f:
        text = string.Template(f.read()).substitute(
            run=run, headlines=headlines(rows, meta, cm), rows=all_rows(rows),
            cortex_m_config=cm_config, cortex_m=cm_images, features=features, boards=boards(bd, bdj),
            crosschecks="\n".join(crosschecks))
    with open(os.path.join(rdir, "REPORT.md.tmp"), "w") as f:
        f.write(text)
    os.replace(os.path.join(rdir, "REPORT.md.tmp"), os.path.join(rdir, "REPORT.md"))
    if shutil.which("gnuplot"):
        png = os.path.join(rdir, "accuracy_vs_time.png")
        p = subprocess.run(["gnuplot", "-e", "csv='%s'; png='%s.tmp'" % (os.path.join(out, "results.csv"), png),
                            os.path.join(HERE, "plot.gp")], capture_output=True, text=True)
        if p.returncode != 0 or not os.path.exists(png + ".tmp"):
            print("bench: gnuplot failed: " + p.stderr.strip(), file=sys.stderr)
            return 1
        os.replace(png + ".tmp", png)
    print("bench: wrote %s" % os.path.join(rdir, "REPORT.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

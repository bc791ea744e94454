"""report.py - write REPORT.md from a finished bench.Bench (tests/bench/bench.py).

Everything in the report is computed from the run's numbers, including the
"reading" (where the knee is, what each knob buys), so a rerun on other
hardware or a newer scanray rewrites it consistently.
"""
import datetime
import math
import os
import subprocess
import sys

NA = "n/a"


def f(x, d=2):
    if x is None:
        return NA
    if isinstance(x, str):
        return x
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if isinstance(x, int):
        return "{:,}".format(x)
    return "%.*f" % (d, x)


def secs(x):
    if x is None:
        return NA
    if x < 0.1:
        return "%.4f" % x
    if x < 10:
        return "%.3f" % x
    return "%.2f" % x


def spread(med, lo, hi):
    if med is None:
        return NA
    return "%s (%s–%s)" % (secs(med), secs(lo), secs(hi))


def git_describe(root):
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--", "src", "port",
                                "include", "Makefile"],
                               capture_output=True, text=True).stdout.strip()
        return head + (" (src/port/include/Makefile modified)" if dirty else "")
    except OSError:
        return "unknown"


# ---- the reading ---------------------------------------------------------------

def curve(rows, knob, who="sr"):
    """[(value, time, psnr)] of one knob in sweep order, finite PSNR only."""
    return [(r["value"], r[who + "_wall_med"], r[who + "_psnr"]) for r in rows
            if r["knob"] == knob and r[who + "_wall_med"] and r[who + "_psnr"] is not None
            and not math.isinf(r[who + "_psnr"])]


def knee(pts):
    """The knee of an error-vs-time curve: in (log10 time, PSNR), both scaled
    to [0, 1], the point farthest above the chord from the cheapest to the most
    expensive setting (where extra time stops buying much)."""
    if len(pts) < 3:
        return None
    xs = [math.log10(p[1]) for p in pts]
    ys = [p[2] for p in pts]
    dx, dy = (xs[-1] - xs[0]) or 1.0, (ys[-1] - ys[0]) or 1.0
    best, best_d = None, 0.0
    for i in range(1, len(pts) - 1):
        x, y = (xs[i] - xs[0]) / dx, (ys[i] - ys[0]) / dy
        d = y - x                     # above the chord y = x
        if d > best_d:
            best, best_d = pts[i], d
    return best


def steps(pts):
    out = []
    for a, b in zip(pts, pts[1:]):
        ratio = b[1] / a[1]
        gain = b[2] - a[2]
        # dB per doubling of time; meaningless while the time hardly moves
        per = gain / math.log2(ratio) if ratio > 1.2 else None
        out.append((a[0], b[0], gain, ratio, per))
    return out


def steps_text(pts, unit=""):
    parts = []
    for a, b, gain, ratio, per in steps(pts):
        parts.append("%s→%s%s: %+.1f dB for ×%.2f time%s" % (
            a, b, unit, gain, ratio, "" if per is None else " (%.1f dB per doubling)" % per))
    return "; ".join(parts)


def med_of(xs):
    xs = sorted(xs)
    if not xs:
        return None
    n = len(xs)
    return xs[n // 2] if n % 2 else (xs[n // 2 - 1] + xs[n // 2]) / 2


def knee_text(k, name):
    if not k:
        return "No knee in this range (fewer than 3 points or a straight line)."
    return "Knee: **%s=%s** (%.1f dB in %s s)." % (name, k[0], k[2], secs(k[1]))


def cheapest(pts, db):
    for v, t, p in pts:
        if p >= db:
            return v, t, p
    return None


def reading(b):
    rows = b.rows
    lines = []
    g = curve(rows, "grid")
    gr = next((r for r in rows if r["knob"] == "grid"), None)
    if g:
        c40, c50 = cheapest(g, 40), cheapest(g, 50)
        lines.append(
            "- **Area-light grid n×n** (soft_16x16, %dx%d): PSNR goes from %.1f dB at n=%s to "
            "%.1f dB at n=%s while the time goes ×%.1f. %s. %s Cheapest n reaching 40 dB: %s; "
            "50 dB: %s. Shadow rays grow as n², so once they dominate the time each doubling "
            "of n costs about 4× time and buys a roughly constant number of dB." % (
                gr["width"], gr["height"], g[0][2], g[0][0], g[-1][2], g[-1][0],
                g[-1][1] / g[0][1], steps_text(g), knee_text(knee(g), "n"),
                "n=%s" % c40[0] if c40 else "none", "n=%s" % c50[0] if c50 else "none"))
    bl = curve(rows, "blur_samples")
    if bl:
        k = knee(bl)
        per_n = ["%s→%s: %+.1f dB" % (a[0], b2[0], (b2[2] - a[2]) / math.log2(b2[0] / a[0]))
                 for a, b2 in zip(bl, bl[1:])]
        lines.append(
            "- **blur_samples N** (dof_near, exactly N samples: `variance 0`): %s. Per doubling "
            "of N: %s (independent random samples give 3.0 dB per doubling; more means the "
            "lens/pixel sample pattern is stratified; less at the top end means the %d-sample "
            "reference's own noise shows). %s" % (steps_text(bl), ", ".join(per_n), b.cfg["conv_blur"],
                                  knee_text(k, "N")))
    full = {r["value"]: r for r in rows if r["knob"] == "full_grid"}
    ad = {r["value"]: r for r in rows if r["knob"] == "adaptive"}
    for n in sorted(set(full) & set(ad)):
        F, A = full[n], ad[n]
        if F["shadow_rays"] and A["shadow_rays"]:
            lines.append(
                "- **adaptive 1 vs full %dx%d** (adaptive_17): %.1f× fewer shadow rays "
                "(%s vs %s), time %s s vs %s s (×%s); error vs the converged reference "
                "%s dB adaptive vs %s dB full. POV-Ray: %s s vs %s s." % (
                    n, n, F["shadow_rays"] / A["shadow_rays"], f(A["shadow_rays"]),
                    f(F["shadow_rays"]), secs(A["sr_wall_med"]), secs(F["sr_wall_med"]),
                    f(F["sr_wall_med"] / A["sr_wall_med"]) if A["sr_wall_med"] else NA,
                    f(A["sr_psnr"]), f(F["sr_psnr"]),
                    secs(A["pov_wall_med"]), secs(F["pov_wall_med"])))
    sz = [r for r in rows if r["knob"] == "size" and r["sr_wall_med"]]
    if len(sz) >= 2:
        a, z = sz[0], sz[-1]
        px = (z["width"] * z["height"]) / (a["width"] * a["height"])
        fixed = [r["sr_wall_med"] - r["sr_render_med"] for r in sz if r["sr_render_med"]]
        per_px = ["%.2f µs at %s" % (1e6 * r["sr_render_med"] / (r["width"] * r["height"]),
                                     r["value"]) for r in sz if r["sr_render_med"]]
        lines.append(
            "- **Image size** (soft_16x16, each render upscaled by pixel replication to %dx%d and "
            "compared with a 2×2-supersampled render of that size — the error a viewer of a "
            "%dx%d display sees): %s. %.0f× the pixels cost ×%.1f wall time. Render time per "
            "pixel (`seconds=` ÷ pixels): %s — the same shadow rays per pixel at every size; "
            "on top of it each process spends about %s s outside the render (start-up, parse, "
            "output), which is what the smallest images mostly pay for." % (
                z["width"], z["height"], z["width"], z["height"],
                "; ".join("%s %s dB in %s s" % (r["value"], f(r["sr_psnr"]), secs(r["sr_wall_med"]))
                          for r in sz),
                px, z["sr_wall_med"] / a["sr_wall_med"], ", ".join(per_px),
                secs(med_of(fixed))))
    ai = {r["value"]: r for r in rows if r["knob"] == "area_illumination"}
    if ai:
        off, on = ai.get("off"), ai.get("on")
        ref = b.refs.get("soft_ai", {})
        txt = ("- **area_illumination** (grid %d, reference: the %dx%d grid with "
               "area_illumination on, rendered by %s): centre-only shading (off) scores %s dB "
               "(scanray) / %s dB (POV-Ray) against it — that is the model error of shading once "
               "from the light's centre" % (b.cfg["ai_grid"], b.cfg["conv_grid"], b.cfg["conv_grid"],
                                             ref.get("by", NA), f(off and off["sr_psnr"]),
                                             f(off and off["pov_psnr"])))
        if on:
            txt += ("; shading at every sample (on) scores %s dB (POV-Ray) and takes POV-Ray ×%s "
                    "the wall time of off (trace time ×%s)" % (
                        f(on["pov_psnr"]),
                        f(on["pov_wall_med"] / off["pov_wall_med"])
                        if on["pov_wall_med"] and off and off["pov_wall_med"] else NA,
                        f(on["pov_trace_med"] / off["pov_trace_med"])
                        if on["pov_trace_med"] and off and off["pov_trace_med"] else NA))
            if on["sr_wall_med"] is None:
                txt += "; scanray: n/a (%s)" % (on["note"] or "not supported")
            else:
                txt += "; scanray: %s dB in %s s" % (f(on["sr_psnr"]), secs(on["sr_wall_med"]))
        lines.append(txt + ".")
    mt = {r["value"]: r for r in rows if r["knob"] == "math"}
    if mt:
        fx = mt.get("fixed")
        if fx and fx["sr_wall_med"] is not None:
            fl = mt.get("float")
            lines.append(
                "- **--math fixed vs float** (soft_16x16 %dx%d, on this x86-64 host with its "
                "FPU): fixed %s dB in %s s, float %s dB in %s s (fixed takes ×%s the time; "
                "scanray fixed vs float images: %s dB apart)." % (
                    fx["width"], fx["height"], f(fx["sr_psnr"]), secs(fx["sr_wall_med"]),
                    f(fl and fl["sr_psnr"]), secs(fl and fl["sr_wall_med"]),
                    f(fx["sr_wall_med"] / fl["sr_wall_med"]) if fl and fl["sr_wall_med"] else NA,
                    f(b.compare(b.measured["math_fixed_%dx%d" % (fx["width"], fx["height"])]["sr_img"],
                                b.measured["math_float_%dx%d" % (fx["width"], fx["height"])]["sr_img"])[0])
                    if fl and fl["sr_wall_med"] else NA))
        else:
            lines.append("- **--math fixed**: n/a — %s. The row fills in by itself once "
                         "`scanray --math fixed` renders." % ((fx and fx["note"]) or "not built"))
    th = {r["value"]: r for r in rows if r["knob"] == "threads"}
    one, dflt = th.get("1"), th.get("default")
    if one and dflt and one["sr_wall_med"] and dflt["sr_wall_med"]:
        same = b.compare(b.measured["threads_1_%dx%d" % (one["width"], one["height"])]["sr_img"],
                         b.measured["threads_def_%dx%d" % (one["width"], one["height"])]["sr_img"])
        lines.append(
            "- **Threads** (soft_16x16 %dx%d, %s cores): scanray %s s at -j 1, %s s at its "
            "default: ×%.2f; POV-Ray %s s at +WT1, %s s at its default: ×%s. scanray's "
            "-j 1 and default-thread images: %s dB apart (inf = the same bytes). Other "
            "processes used %s of the %s cores while these rows ran, so the speed-up is "
            "bounded by the cores that were free." % (
                one["width"], one["height"], b.nproc, secs(one["sr_wall_med"]),
                secs(dflt["sr_wall_med"]), one["sr_wall_med"] / dflt["sr_wall_med"],
                secs(one["pov_wall_med"]), secs(dflt["pov_wall_med"]),
                f(one["pov_wall_med"] / dflt["pov_wall_med"])
                if one["pov_wall_med"] and dflt["pov_wall_med"] else NA,
                f(same[0]) if same else NA, f(b.summary.get("threads_other_cores")), b.nproc))
    return lines


# ---- Cortex-M (cortex_m.py) -------------------------------------------------------

def _cm_image(cm, name):
    return next((d for d in cm.get("images", []) if d["image"] == name), {})


def cm_ratio(cm):
    """(fixed, soft-float) instructions per pixel on the M3, or None."""
    fx = _cm_image(cm, "scanray").get("instructions_per_pixel")
    sf = _cm_image(cm, "scanray-m3-softfloat").get("instructions_per_pixel")
    fixed = _cm_image(cm, "scanray").get("math_fixed") == 1
    return (fx, sf) if fx and sf and fixed else None


def cm_headline(cm):
    r = cm_ratio(cm)
    if not r:
        return []
    c = cm.get("config", {})
    return ["| Cortex-M3 (no FPU): fixed point vs float in soft-float, instructions per pixel "
            "(%s %sx%s under QEMU `-icount`) | **%.2f× fewer** (%s vs %s) | — |" % (
                os.path.basename(c.get("scene", NA)), c.get("width"), c.get("height"),
                r[1] / r[0], f(r[0]), f(r[1]))]


def cortex_m_section(cm, out_rel="build/bench"):
    """The "Cortex-M" section of REPORT.md from summary["cortex_m"]."""
    L = ["## Cortex-M: flash, RAM and instructions per pixel", ""]
    if "targets" not in cm:
        L.append("**Skipped: %s.**" % cm.get("skipped", "not run"))
        L.append("")
        return L
    c = cm.get("config", {})
    t = cm["targets"]
    ran = [(k, v) for k, v in t.items() if "seconds" in v]
    L.append("The bare-metal images of `port/cortex-m/` (its README), measured by `make "
             "PORT=cortex-m O=%s %s` at the start of the bench, right "
             "after the host binaries were copied: `%s` at %sx%s, core block %s bytes, stack %s bytes; %s `%s`; %s. Flash "
             "and RAM are bytes (`size` runs each image once for its stack high-water mark). "
             "Instructions per pixel are `sr_render`'s, counted by QEMU with `-icount shift=0`: "
             "QEMU retires one instruction per cycle, a real Cortex-M3 spends more (loads 2, taken "
             "branches 2–4, `sdiv` up to 12), so they are a lower bound on its cycles. The targets "
             "took %s (builds included, `make -j%s`). Raw numbers: `%s/cortex_m.csv`, make output "
             "in `%s/cortex-m/`." % (
                 os.path.relpath(cm["build_root"], os.getcwd()), " ".join(k for k, _ in ran),
                 c.get("scene", NA),
                 c.get("width"), c.get("height"), f(c.get("block")), f(c.get("stack")),
                 c.get("cc_version", NA), c.get("opt", NA), c.get("qemu_version", NA),
                 ", ".join("`%s` %.1f s%s" % (k, v["seconds"],
                                              "" if v["status"] == 0 else
                                              " (**failed**, exit status %d)" % v["status"])
                           for k, v in ran) or "nothing",
                 cm.get("jobs", "") , out_rel, out_rel))
    fails = [(k, v) for k, v in ran if v["status"] != 0]
    if fails or cm.get("errors"):
        L.append("")
        for k, v in fails:
            by_msg = {}                # the same message from every image: say it once
            for e in cm.get("errors", []):
                if e.startswith(k + ": "):
                    img, _, msg = e[len(k) + 2:].partition(": ")
                    by_msg.setdefault(msg, []).append(img)
            L.append("- **`make PORT=cortex-m %s` failed** (exit status %d): %s" % (
                k, v["status"], "; ".join("%s: %s" % (", ".join("`%s`" % i for i in imgs), msg)
                                          for msg, imgs in by_msg.items())
                or v.get("error", NA)))
    L.append("")
    L.append("| image | CPU | core | flash: text + data | RAM: data + bss + stack high-water "
             "| stack high-water / reserved | core block: used / size | sizeof(sr_worker) "
             "| instructions/pixel |")
    L.append("|---|---|---|---:|---:|---:|---:|---:|---:|")
    for d in cm.get("images", []):
        has = d.get("flash") is not None
        L.append("| `%s.elf` | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            d["image"], d["cpu"], d["core"],
            "**%s** (%s + %s)" % (f(d["flash"]), f(d["text"]), f(d["data"])) if has else NA,
            "**%s** (%s + %s + %s)" % (f(d["ram"]), f(d["data"]), f(d["bss"]), f(d["stack_hw"]))
            if has else NA,
            "%s / %s" % (f(d["stack_hw"]), f(d["stack"])) if has else NA,
            "%s / %s" % (f(d["used"]), f(d["block"])) if has else NA,
            f(d.get("worker")), "**%s**" % f(d["instructions_per_pixel"])
            if d.get("instructions_per_pixel") else NA))
    L.append("")
    fx, sf, m4 = (_cm_image(cm, n) for n in ("scanray", "scanray-m3-softfloat", "scanray-m4f"))
    r = cm_ratio(cm)
    if r:
        txt = ("On the Cortex-M3, which has no FPU, the fixed-point core takes **%s instructions "
               "per pixel against %s** for the float core in soft-float (libgcc `__aeabi_f*`): "
               "**%.2f× fewer** — that is where fixed point pays" % (f(r[0]), f(r[1]), r[1] / r[0]))
        if fx.get("flash") and sf.get("flash"):
            txt += (", for %s bytes %s flash (%s vs %s)" % (
                f(abs(fx["flash"] - sf["flash"])), "more" if fx["flash"] > sf["flash"] else "less",
                f(fx["flash"]), f(sf["flash"])))
        txt += "."
        if m4.get("instructions_per_pixel"):
            txt += (" With an FPU (M4F) the float core needs %s, %.2f× fewer again. These are "
                    "ratios of instruction counts; on silicon the cycles per instruction differ "
                    "between the builds (loads, divides, libgcc calls), so the cycle ratio will "
                    "not be exactly the same." % (
                        f(m4["instructions_per_pixel"]), r[0] / m4["instructions_per_pixel"]))
        L.append(txt)
        L.append("")
    elif "status" in t.get("cycles", {}):
        L.append("No fixed vs soft-float ratio: %s." % (
            "the M3 image is not the fixed-point build (src/real_fixed.c missing)"
            if fx.get("math_fixed") == 0 else "`make cycles` gave no figures"))
        L.append("")
    rams = [d["ram"] for d in (fx, sf, m4) if d.get("ram")]
    if rams and fx.get("bss"):
        L.append("RAM is %s–%s bytes in all three: the core's block (%s of the %s-byte bss; "
                 "`sr_memory_used()` = %s) and the stack, whose high-water mark (%s bytes in the "
                 "fixed-point image) is %.0f %% `sr_worker`, which `sr_render` keeps there "
                 "(%s bytes)." % (
                     f(min(rams)), f(max(rams)), f(fx["block"]), f(fx["bss"]), f(fx["used"]),
                     f(fx["stack_hw"]), 100.0 * fx["worker"] / fx["stack_hw"], f(fx["worker"])))
        L.append("")
    fs = cm.get("features", [])
    if fs:
        base = fs[0]
        L.append("Flash of the M3 image (`%s.elf`, %s) with features compiled out "
                 "(`make size-features`: link-only builds, not run — without area lights "
                 "the scene would not load):" % (base["image"], fx.get("core", NA)))
        L.append("")
        L.append("| compiled out | flash | delta | delta % | bss |")
        L.append("|---|---:|---:|---:|---:|")
        for x in fs:
            L.append("| %s | %s | %s | %s | %s |" % (
                x["compiled_out"] if x["compiled_out"] in ("nothing", "all of the above")
                else "`%s`" % x["compiled_out"], f(x["flash"]),
                "{:+,}".format(x["delta"]) if x["delta"] else "0",
                "%+.1f %%" % (100.0 * x["delta"] / base["flash"]) if x["delta"] else "—",
                f(x["bss"])))
        L.append("")
        single = [x for x in fs[1:] if x["compiled_out"] != "all of the above"]
        allx = next((x for x in fs if x["compiled_out"] == "all of the above"), None)
        txt = []
        if single:
            big = min(single, key=lambda x: x["delta"])
            txt.append("Alone, `%s` saves the most flash (%s bytes)" % (
                big["compiled_out"], f(-big["delta"])))
        if allx:
            txt.append("all of them together %s bytes (%.1f %%)" % (
                f(-allx["delta"]), -100.0 * allx["delta"] / base["flash"]))
        same_bss = len({x["bss"] for x in fs}) == 1
        L.append("; ".join(txt) + (". RAM does not change: the bss is the core's block, sized "
                                    "by `SR_CM_BLOCK`, not by the features." if same_bss else "."))
        L.append("")
    elif t.get("size-features", {}).get("skipped"):
        L.append("Flash per feature compiled out: not measured (`make size-features` is left "
                 "out of `%s`)." % t["size-features"]["skipped"])
        L.append("")
    return L


# ---- the report -----------------------------------------------------------------

def table(rows):
    head = ("| knob | value | scene | size | scanray wall s, median (min–max) | scanray render s "
            "| primary | shadow | reflection | reference | scanray RMSE | scanray PSNR "
            "| POV-Ray wall s, median (min–max) | POV-Ray trace s | POV-Ray shadow tests "
            "| POV-Ray RMSE | POV-Ray PSNR | scanray vs POV-Ray dB |")
    out = [head, "|" + "---|" * 4 + "---:|" * 14]
    for r in rows:
        out.append("| %s | %s | %s | %dx%d%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s "
                   "| %s | %s | %s | %s |" % (
                       r["knob"], r["value"], r["scene"], r["width"], r["height"],
                       "" if r["threads"] == "1" else " " + r["threads"],
                       spread(r["sr_wall_med"], r["sr_wall_min"], r["sr_wall_max"]),
                       secs(r["sr_render_med"]), f(r["primary_rays"]), f(r["shadow_rays"]),
                       f(r["reflection_rays"]), r["ref"] or "—", f(r["sr_rmse"], 3),
                       f(r["sr_psnr"]),
                       spread(r["pov_wall_med"], r["pov_wall_min"], r["pov_wall_max"]),
                       secs(r["pov_trace_med"]), f(r["pov_shadow_tests"]), f(r["pov_rmse"], 3),
                       f(r["pov_psnr"]), f(r["sr_vs_pov_psnr"])))
    return out


def main(argv):
    """report.py --cortex-m OUTDIR: print the Cortex-M section from OUTDIR/cortex_m.json
    (or OUTDIR/summary.json), to check it without a whole bench run."""
    import json
    if len(argv) != 2 or argv[0] != "--cortex-m":
        print("usage: report.py --cortex-m OUTDIR", file=sys.stderr)
        return 2
    p = os.path.join(argv[1], "cortex_m.json")
    if os.path.exists(p):
        with open(p) as fh:
            cm = json.load(fh)
    else:
        with open(os.path.join(argv[1], "summary.json")) as fh:
            cm = json.load(fh).get("cortex_m", {})
    print("\n".join(cm_headline(cm) + [""] + cortex_m_section(cm, os.path.relpath(argv[1]))))
    return 0


def write(b, path, png):
    s = b.summary
    m = s["machine"]
    c = b.cfg
    L = []
    L.append("# What accuracy costs in time — scanray vs POV-Ray 3.7")
    L.append("")
    L.append("Generated by `tests/bench/run.sh%s` (%s) on %s in %.1f min; tree at %s. "
             "**Do not edit: rerun `make bench`.**" % (
                 " --quick" if b.quick else "", "`make bench-quick`" if b.quick else "`make bench`",
                 datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), s["elapsed_s"] / 60,
                 git_describe(os.path.dirname(os.path.dirname(os.path.dirname(
                     os.path.abspath(__file__)))))))
    L.append("")
    L.append("- Machine: `nproc` = %s, CPU: %s; load average (1, 5, 15 min) %s at the start, %s at "
             "the end; other processes used %s cores on average during the run (machine CPU time "
             "from /proc/stat minus the bench's own). The machine is shared and noisy: times are "
             "medians with (min–max); nothing here asserts on timing." % (
                 m["nproc"], m["cpu"], m["load_start"], m["load_end"], f(m.get("other_cores"))))
    L.append("- %s (binary sha256 %s…, copied before the run); POV-Ray: %s. scanray runs `-j 1`, POV-Ray `+WT1` (one thread each) except "
             "the `threads` row. Wall time is the whole process (start-up, parse, render, write); "
             "scanray's own render time is `seconds=` from `--stats`, POV-Ray's is its "
             "`Trace Time`." % (b.sr_version, b.sr_sha, b.pov_version))
    if not b.use_pov:
        L.append("- **POV-Ray columns skipped: povray is not installed (Debian package `povray`).**")
    L.append("")
    L.append("## Headlines")
    L.append("")
    L.append("| figure | measured | project goal |")
    L.append("|---|---|---|")
    sp = s.get("speed", {})
    if sp:
        L.append("| speed: soft_16x16 %dx%d, POV-Ray +WT1 ÷ scanray -j 1, whole-process wall time "
                 "(medians of %d interleaved runs) | **%s×** (POV-Ray %s s, scanray %s s) | ≥ 5× (aim 10×) |" % (
                     sp["width"], sp["height"], sp["runs"], f(sp.get("ratio_wall")),
                     spread(sp["pov_wall"], sp["pov_wall_min"], sp["pov_wall_max"]),
                     spread(sp["sr_wall"], sp["sr_wall_min"], sp["sr_wall_max"])))
        L.append("| same, robust to load drift: median (min–max) of the %d per-pair ratios; ratio of the fastest runs | %s× (%s–%s); %s× | — |" % (
            sp["runs"], f(sp.get("ratio_pairs_med")), f(sp.get("ratio_pairs_min")),
            f(sp.get("ratio_pairs_max")), f(sp.get("ratio_min"))))
        L.append("| same, render only: POV-Ray Trace Time ÷ scanray `seconds=` | %s× (%s s vs %s s) | — |" % (
            f(sp.get("ratio_trace")), secs(sp["pov_trace"]), secs(sp["sr_render"])))
        L.append("| same scene: shadow rays scanray / POV-Ray; PSNR scanray vs POV-Ray | %s / %s; %s dB | — |" % (
            f(sp["sr_shadow"]), f(sp["pov_shadow"]), f(sp["sr_vs_pov_psnr"])))
        L.append("| other work on the machine during the headline (CPU time not ours ÷ wall time) | %s of %s cores | — |" % (
            f(sp.get("other_cores")), m["nproc"]))
    ad = s.get("adaptive", {})
    if "ratio" in ad:
        L.append("| adaptive_17 %dx%d: 17x17 `adaptive 1` vs its full grid, shadow rays | **%s× fewer** (%s vs %s) | ≥ 5× fewer |" % (
            ad["width"], ad["height"], f(ad["ratio"]), f(ad["adaptive_shadow"]), f(ad["full_shadow"])))
        L.append("| same, PSNR adaptive vs full | **%s dB** | ≥ 35 dB |" % f(ad["psnr"]))
    bvh = [r for r in b.rows if r["section"] == "bvh" and r["sr_wall_med"]]
    if len(bvh) >= 2:
        a, z = bvh[0], bvh[-1]
        L.append("| BVH: many_spheres %d → %d spheres (×%.0f objects) | scanray time ×%.2f (render ×%s); POV-Ray ×%s | time grows far slower than objects |" % (
            a["value"], z["value"], z["value"] / a["value"], z["sr_wall_med"] / a["sr_wall_med"],
            f(z["sr_render_med"] / a["sr_render_med"]) if a["sr_render_med"] and z["sr_render_med"] else NA,
            f(z["pov_wall_med"] / a["pov_wall_med"]) if a["pov_wall_med"] and z["pov_wall_med"] else NA))
    tt = s.get("ttfl", {})
    for j, v in sorted(tt.get("by_threads", {}).items()):
        if "first_med" in v:
            L.append("| time to first scanline, soft_16x16 %dx%d, -j %d (header + 1 row on the pipe) | %s s (%s–%s); whole image %s s | — |" % (
                tt["width"], tt["height"], j, secs(v["first_med"]), secs(v["first_min"]),
                secs(v["first_max"]), secs(v["total_med"])))
        else:
            L.append("| time to first scanline -j %d | failed: %s | — |" % (j, v.get("error")))
    L.extend(cm_headline(s.get("cortex_m", {})))
    L.append("")
    L.append("![error vs time](accuracy_vs_time.png)" if png else "_(plot not written: %s)_" % s.get("plot"))
    L.append("")
    L.append("## Reading")
    L.append("")
    L.extend(reading(b))
    L.append("")
    L.append("## All rows")
    L.append("")
    L.append("Reference of each row (`reference`): the same scene converged — %dx%d area-light "
             "grid (no `adaptive`), %d blur samples with `variance 0`, float math — rendered by "
             "scanray at default threads; `povray:` marks a reference that only POV-Ray can "
             "render yet. PSNR = 20·log10(255/RMSE) over all channels by `sr_psnr`. "
             "Raw numbers: `%s/results.csv`." % (c["conv_grid"], c["conv_grid"], c["conv_blur"],
                                                 os.path.relpath(b.out, os.getcwd())))
    L.append("")
    L.extend(table([r for r in b.rows if r["section"] == "sweep"]))
    notes = [(r["knob"], r["value"], r["note"]) for r in b.rows if r["note"]]
    if notes:
        L.append("")
        L.append("Notes: " + "; ".join("%s=%s: %s" % n for n in notes) + ".")
    L.append("")
    L.append("### BVH: many_spheres.pov and subsets (%dx%d)" % b.cfg["bvh_size"])
    L.append("")
    L.append("Subsets keep N of the 528 spheres evenly spread through the list (sphere i is "
             "kept when i·N mod 528 < N), plus the floor.")
    L.append("")
    L.append("| spheres | scanray wall s | scanray render s | primary | shadow | POV-Ray wall s | POV-Ray trace s | scanray vs POV-Ray dB |")
    L.append("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in b.rows:
        if r["section"] == "bvh":
            L.append("| %d | %s | %s | %s | %s | %s | %s | %s |" % (
                r["value"], spread(r["sr_wall_med"], r["sr_wall_min"], r["sr_wall_max"]),
                secs(r["sr_render_med"]), f(r["primary_rays"]), f(r["shadow_rays"]),
                spread(r["pov_wall_med"], r["pov_wall_min"], r["pov_wall_max"]),
                secs(r["pov_trace_med"]), f(r["sr_vs_pov_psnr"])))
    L.append("")
    L.extend(cortex_m_section(s.get("cortex_m", {}), os.path.relpath(b.out, os.getcwd())))
    L.append("## Cross-checks")
    L.append("")
    x = s.get("psnr_crosscheck", {})
    if x:
        L.append("- sr_psnr vs ImageMagick `compare -metric PSNR` on %s: sr_psnr %s dB, "
                 "ImageMagick %s dB%s." % (x["pair"], f(x.get("sr_psnr"), 4),
                                            f(x.get("imagemagick"), 4),
                                            " (%s)" % x["imagemagick_version"]
                                            if x.get("imagemagick_version") else
                                            " (ImageMagick not installed)"))
    rc = s.get("ref_crosscheck", {})
    L.append("- The scanray reference (soft, %dx%d grid) vs POV-Ray's render of the same converged "
             "scene: %s dB (RMSE %s)%s." % (c["conv_grid"], c["conv_grid"], f(rc.get("psnr")),
                                            f(rc.get("rmse"), 3),
                                            ", POV-Ray render from the cache" if rc.get("pov_note") == "cached" else ""))
    ai = b.refs.get("soft_ai", {})
    if ai.get("by") == "povray":
        L.append("- The area_illumination reference is POV-Ray's (scanray: %s)." % ai.get("sr_note", NA))
    L.append("")
    L.append("## Method")
    L.append("")
    L.append("- Variants are sed/awk rewrites of copies of `scenes/*.pov` in `%s/variants/`; "
             "images in `img/`. scanray and POV-Ray runs alternate (scanray, POV-Ray, scanray, …) "
             "so both see the same background load; %d scanray and %d POV-Ray runs per row, %d each "
             "for the speed headline. Identical renders (e.g. grid 16 and math float) are measured "
             "once and shared by their rows." % (os.path.relpath(b.out, os.getcwd()),
                                                 c["runs_sr"], c["runs_pov"], c["headline_runs"]))
    L.append("- POV-Ray: `povray -D -A [+WT1] +Wn +Hn +FP +Oout.ppm scene.pov`; its converged "
             "references are cached in `povray-cache/` by scene text, options and version. "
             "POV-Ray's start-up is about 0.7 s of every wall time, which dominates its small renders.")
    L.append("- Focal blur: the sweep sets `variance 0` so both renderers take exactly N samples "
             "per pixel. At the scenes' own settings (`blur_samples 24`, default confidence and "
             "variance) POV-Ray stops early where the samples agree (about 11 rays/pixel on "
             "dof_near) while scanray always takes all 24, so there POV-Ray does less work.")
    L.append("- Time to first scanline: `tests/bench/first_line.py` starts `scanray -o -`, and "
             "records the seconds until the PPM header and one full row have arrived on the pipe "
             "(and until the end of the stream).")
    L.append("")
    with open(path, "w") as fh:
        fh.write("\n".join(L))
    return path


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""budget.py - the bench's budget section: accuracy as a function of the ray budget.

    python3 tests/bench/budget.py [--quick] SCANRAY PSNR OUTDIR REPORT_DIR   (run.sh calls it)

For each seed scene, renders it under --budget-rays B for B from 1e5 to 1e9
rays a frame (half decades; 320x240, the quick run 80x60 from 1e4 to 1e7) and
measures PSNR against the scene converged, by sr_psnr; beside each point, the
best fixed setting of the same worst case: every setting of a family (the
grid n x n, blur samples x grid, reflection depth; none above the scene's own,
which is what a budget can reach) rendered once, and the most accurate whose
worst case fits B. Writes OUTDIR/budget.csv, appends a "Budget" section to
REPORT_DIR/REPORT.md (after report.py wrote it) and draws
REPORT_DIR/budget_vs_psnr.png with budget.gp (gnuplot, when installed).
Checks (exit 1 when one fails; never a timing threshold): every budget that
renders has worst case <= B and counted rays <= worst case; the PSNR never
lowers a knob as the budget grows; a budget >= the scene's worst case renders the
same image as no budget. Standard library only.
"""
import argparse
import csv
import hashlib
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(ROOT, "scenes")

MODES = {
    "full": dict(size=(320, 240), budgets=[10 ** (e / 2) for e in range(10, 19)], conv_grid=64, conv_blur=512,
                 grids=[1, 2, 3, 4, 5, 6, 8, 9, 12, 16], blur=[1, 2, 3, 6, 12, 24], blur_grids=[1, 2, 4]),
    "quick": dict(size=(80, 60), budgets=[10 ** e for e in range(4, 8)], conv_grid=32, conv_blur=128,
                  grids=[1, 2, 4, 16], blur=[1, 6, 24], blur_grids=[1, 4]),
}
FIELDS = ["scene", "kind", "setting", "budget", "width", "height", "worst_rays", "rays", "primary_rays",
          "shadow_rays", "reflection_rays", "budget_grid", "budget_blur", "budget_depth", "seconds", "psnr",
          "best_fixed", "best_fixed_psnr", "best_fixed_worst", "note"]


def log(msg):
    print("bench: budget: " + msg, flush=True)


def rewrite(text, pattern, repl, what):
    new, n = re.subn(pattern, repl, text, flags=re.M)
    if n == 0:
        raise RuntimeError("budget: the rewrite for %s did not take" % what)
    return new


def with_grid(text, n):
    return rewrite(text, r"(area_light[^,\n]*,[^,\n]*,)\s*\d+\s*,\s*\d+", r"\g<1> %d, %d" % (n, n), "grid %d" % n)


def with_blur(text, n, variance0=False):
    return rewrite(text, r"blur_samples\s+\d+", "blur_samples %d%s" % (n, " variance 0" if variance0 else ""),
                   "blur %d" % n)


def with_depth(text, n):
    return rewrite(text, r"max_trace_level\s+\d+", "max_trace_level %d" % n, "depth %d" % n)


class Budget:
    def __init__(self, a):
        self.c = MODES["quick" if a.quick else "full"]
        self.quick = a.quick
        self.scanray, self.psnr = a.scanray, a.psnr
        self.out = os.path.abspath(a.outdir)
        self.rdir = a.report_dir
        self.dir = os.path.join(self.out, "budget")
        os.makedirs(self.dir, exist_ok=True)
        self.rows, self.failures = [], []

    def scene(self, name, text):
        path = os.path.join(self.dir, name + ".pov")
        with open(path, "w") as f:
            f.write(text)
        return path

    def render(self, scene, img, extra=()):
        w, h = self.c["size"]
        t0 = time.perf_counter()
        p = subprocess.run([self.scanray, "-q", "--stats", "-W", str(w), "-H", str(h), "-o", img] + list(extra)
                           + [scene], capture_output=True, text=True, errors="replace")
        st = dict(re.findall(r"^([a-z_0-9]+)=(\S+)$", p.stderr, re.M))
        st["wall"] = time.perf_counter() - t0
        if p.returncode != 0:
            st["error"] = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
        return st

    def compare(self, a, b):
        p = subprocess.run([self.psnr, a, b], capture_output=True, text=True)
        m = re.search(r"psnr=(\S+)", p.stdout)
        if p.returncode != 0 or not m:
            raise RuntimeError("sr_psnr %s %s: %s" % (a, b, p.stderr.strip()))
        return float(m.group(1))

    def row(self, scene, kind, setting, budget, st, img, ref):
        w, h = self.c["size"]
        r = dict(scene=scene, kind=kind, setting=setting, budget=budget, width=w, height=h,
                 note=st.get("error", ""))
        if "error" not in st:
            for k in ("worst_rays", "primary_rays", "shadow_rays", "reflection_rays", "budget_blur", "budget_depth"):
                r[k] = int(st[k])
            r["budget_grid"] = st["budget_grid"]
            r["rays"] = r["primary_rays"] + r["shadow_rays"] + r["reflection_rays"]
            r["seconds"] = float(st["seconds"])
            r["psnr"] = self.compare(img, ref)
        self.rows.append(r)
        return r

    def seed(self, name, src, ref_text, fixed):
        """ref_text: the scene converged; fixed: [(label, text)] of the family."""
        log("%s: reference" % name)
        ref = os.path.join(self.dir, name + "_ref.ppm")
        st = self.render(self.scene(name + "_ref", ref_text), ref)
        if "error" in st:
            raise RuntimeError("budget: %s reference: %s" % (name, st["error"]))
        scene = os.path.join(SCENES, src + ".pov")
        own = os.path.join(self.dir, name + "_own.ppm")
        own_row = self.row(name, "own", "scene's own", "", self.render(scene, own), own, ref)
        log("%s: %d fixed settings" % (name, len(fixed)))
        fixed_rows = []
        for label, text in fixed:
            img = os.path.join(self.dir, "%s_fixed_%s.ppm" % (name, re.sub(r"\W+", "_", label)))
            fixed_rows.append(self.row(name, "fixed", label, "", self.render(self.scene(
                "%s_fixed_%s" % (name, re.sub(r"\W+", "_", label)), text), img), img, ref))
        log("%s: %d budgets" % (name, len(self.c["budgets"])))
        last = None
        for b in self.c["budgets"]:
            b = int(round(b))
            img = os.path.join(self.dir, "%s_budget_%d.ppm" % (name, b))
            st = self.render(scene, img, ["--budget-rays", str(b)])
            r = self.row(name, "budget", "", b, st, img, ref)
            fits = [f for f in fixed_rows if f.get("psnr") is not None and f["worst_rays"] <= b]
            if fits:
                best = max(fits, key=lambda f: (f["psnr"], -f["worst_rays"]))
                r.update(best_fixed=best["setting"], best_fixed_psnr=best["psnr"], best_fixed_worst=best["worst_rays"])
            if "error" in st:
                if "at its least settings" not in st["error"]:
                    self.failures.append("%s budget %d: %s" % (name, b, st["error"]))
                continue
            if r["worst_rays"] > b or r["rays"] > r["worst_rays"]:
                self.failures.append("%s budget %d: worst %d, counted %d" % (name, b, r["worst_rays"], r["rays"]))
            # the plan's steps do not depend on the budget: a larger one stops
            # earlier on the same path, so no knob is lower than at a smaller one
            knobs = (r["budget_blur"], r["budget_depth"]) + tuple(int(x) for x in r["budget_grid"].split("x"))
            if last is not None and any(k < l for k, l in zip(knobs, last)):
                self.failures.append("%s budget %d: settings %s below those of a smaller budget %s" % (
                    name, b, knobs, last))
            last = knobs
            if b >= own_row["worst_rays"] and open(img, "rb").read() != open(own, "rb").read():
                self.failures.append("%s budget %d >= worst %d: not the scene's own image" % (name, b,
                                                                                           own_row["worst_rays"]))

    def run(self):
        c = self.c
        soft = open(os.path.join(SCENES, "soft_16x16.pov")).read()
        self.seed("soft_16x16", "soft_16x16", with_grid(soft, c["conv_grid"]),
                  [("grid %dx%d" % (n, n), with_grid(soft, n)) for n in c["grids"]])
        dof = open(os.path.join(SCENES, "dof_near.pov")).read()
        self.seed("dof_near", "dof_near", with_blur(dof, c["conv_blur"], variance0=True),
                  [("grid %dx%d, blur %d" % (g, g, n), with_grid(with_blur(dof, n), g))
                   for g in c["blur_grids"] for n in c["blur"]])
        if not self.quick:
            refl = open(os.path.join(SCENES, "reflect.pov")).read()
            self.seed("reflect", "reflect", with_depth(refl, 16), [("max_trace_level %d" % n, with_depth(refl, n)) for n in (1, 2, 3, 4)])

    def write(self):
        path = os.path.join(self.out, "budget.csv")
        with open(path, "w", newline="") as f:
            wr = csv.DictWriter(f, FIELDS)
            wr.writeheader()
            for r in self.rows:
                wr.writerow({k: ("%.2f" % v if isinstance(v, float) and k.endswith("psnr") else v)
                             for k, v in r.items()})
        return path


SECTION_HEAD = "## Budget: accuracy as a function of the ray budget"


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def fmt_count(v):
    return "{:,}".format(v) if v not in ("", None) else ""


def section(b, png_ok):
    w, h = b.c["size"]
    out = ["", SECTION_HEAD, "",
           "Generated by `tests/bench/budget.py` on %s UTC with scanray sha256 %s… (raw numbers: "
           "`budget.csv`). Each seed scene rendered with "
           "`--budget-rays B` at %dx%d: the plan (src/plan.c) reduces area-light grids, blur samples and "
           "reflection depth in the order of the fewest dB per halving of the frame's worst case "
           "(README, \"Budgets\") until it fits. PSNR is against the scene converged (soft_16x16: %dx%d grid; "
           "dof_near: blur_samples %d variance 0; reflect: max_trace_level 16), by `sr_psnr`. \"Best fixed\": "
           "of a family of settings (none above the scene's own) each rendered once, the most accurate whose "
           "worst case fits B. Rays are counted by `--stats`; the worst case is the plan's." % (
               time.strftime("%Y-%m-%d %H:%M", time.gmtime()), sha256(b.scanray)[:12], w, h, b.c["conv_grid"], b.c["conv_grid"], b.c["conv_blur"]), ""]
    if png_ok:
        out += ["![PSNR vs ray budget](budget_vs_psnr.png)", ""]
    out += ["| scene | budget B | settings the plan chose | worst case | rays counted | render s | PSNR dB | "
            "best fixed setting within B | its PSNR dB |", "|---|---:|---|---:|---:|---:|---:|---|---:|"]
    for r in b.rows:
        if r["kind"] == "fixed":
            continue
        if r["kind"] == "own":
            chosen = "the scene's own (no budget)"
        elif r.get("note"):
            chosen = "refused: below the least (%s)" % r["note"].split("needs at least ")[-1].split(" rays")[0]
        else:
            chosen = "grid %s, blur %d, max_trace_level %d" % (r["budget_grid"], r["budget_blur"], r["budget_depth"])
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], fmt_count(r["budget"]) if r["budget"] != "" else "—", chosen, fmt_count(r.get("worst_rays")),
            fmt_count(r.get("rays")), "%.3f" % r["seconds"] if r.get("seconds") is not None else "",
            "%.2f" % r["psnr"] if r.get("psnr") is not None else "", r.get("best_fixed", ""),
            "%.2f" % r["best_fixed_psnr"] if r.get("best_fixed_psnr") is not None else ""))
    out += ["", "The fixed settings behind the last column:", "",
            "| scene | setting | worst case | rays counted | PSNR dB |", "|---|---|---:|---:|---:|"]
    for r in b.rows:
        if r["kind"] == "fixed":
            out.append("| %s | %s | %s | %s | %s |" % (r["scene"], r["setting"], fmt_count(r.get("worst_rays")),
                                                      fmt_count(r.get("rays")),
                                                      "%.2f" % r["psnr"] if r.get("psnr") is not None else r["note"]))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("scanray")
    ap.add_argument("psnr")
    ap.add_argument("outdir")
    ap.add_argument("report_dir")
    a = ap.parse_args()
    b = Budget(a)
    b.run()
    csv_path = b.write()
    png_ok = False
    if shutil.which("gnuplot"):
        png = os.path.join(a.report_dir, "budget_vs_psnr.png")
        p = subprocess.run(["gnuplot", "-e", "csv='%s'; png='%s'" % (csv_path, png), os.path.join(HERE, "budget.gp")],
                           capture_output=True, text=True)
        png_ok = p.returncode == 0 and os.path.exists(png)
        if not png_ok:
            b.failures.append("gnuplot budget.gp: %s" % p.stderr.strip()[-300:])
    report = os.path.join(a.report_dir, "REPORT.md")
    if os.path.exists(report):
        with open(report) as f:
            text = f.read()
        cut = text.find(SECTION_HEAD)          # a rerun replaces its own section
        text = text if cut < 0 else text[:cut].rstrip("\n") + "\n"
        with open(report + ".tmp", "w") as f:
            f.write(text + section(b, png_ok))
        os.replace(report + ".tmp", report)
        log("appended the budget section to %s" % report)
    for msg in b.failures:
        print("bench: budget: FAIL: " + msg)
    n = sum(1 for r in b.rows if r["kind"] == "budget")
    log("%d budget points, %d fixed settings, %d failures" % (n, sum(1 for r in b.rows if r["kind"] == "fixed"),
                                                               len(b.failures)))
    return 1 if b.failures else 0


if __name__ == "__main__":
    sys.exit(main())

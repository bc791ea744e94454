#!/usr/bin/env python3
"""measure.py - the bench's measurements: OUTDIR/results.csv and meta.json.

    python3 tests/bench/measure.py [--quick] [--no-povray] SCANRAY PSNR OUTDIR   (run.sh calls it)

Renders variants of the bundled scenes (sed/awk rewrites in OUTDIR/variants/)
with scanray -j 1 and POV-Ray 3.7 +WT1, runs interleaved, and measures each
image's error against the same scene converged, by sr_psnr. Standard library.
"""
import argparse
import csv
import hashlib
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(ROOT, "scenes")

# "full" is `make bench`, "quick" is `make bench-quick` (CI). The speed
# headline is the "size" row at the largest size (timed with size_runs).
MODES = {
    "full": dict(size=(320, 240), adaptive_size=(160, 120), blur_size=(160, 120),
                 runs_sr=5, runs_pov=3, size_runs=5,
                 grid=[1, 2, 4, 8, 16, 32], adaptive=[17, 33], blur=[1, 4, 16, 64, 256],
                 sizes=[(80, 60), (160, 120), (320, 240), (640, 480)], ai_grid=16,
                 bvh=[8, 32, 128, 528], bvh_size=(640, 480),
                 ttfl_size=(640, 480), ttfl_runs=5, conv_grid=64, conv_blur=1024,
                 dof_size=(640, 480), dof_runs=5),
    "quick": dict(size=(80, 60), adaptive_size=(80, 60), blur_size=(80, 60),
                  runs_sr=3, runs_pov=3, size_runs=3,
                  grid=[1, 4, 16], adaptive=[17], blur=[1, 4, 16],
                  sizes=[(40, 30), (80, 60)], ai_grid=4,
                  bvh=[8, 528], bvh_size=(160, 120),
                  ttfl_size=(160, 120), ttfl_runs=3, conv_grid=64, conv_blur=512,
                  dof_size=(160, 120), dof_runs=3),
}

FIELDS = ["section", "knob", "value", "scene", "width", "height", "threads", "ref",
          "sr_runs", "sr_wall_med", "sr_wall_min", "sr_wall_max", "sr_render_med",
          "primary_rays", "shadow_rays", "reflection_rays", "objects", "sr_rmse", "sr_psnr",
          "pov_runs", "pov_wall_med", "pov_wall_min", "pov_wall_max", "pov_trace_med",
          "pov_shadow_tests", "pov_rmse", "pov_psnr", "sr_vs_pov_psnr",
          "first_row_med", "first_row_min", "first_row_max", "other_cores",
          "sr_times", "pov_times", "pov_rays", "pixels", "note"]


def run(cmd):
    """The finished command, with its wall time in .seconds."""
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, errors="replace")
    p.seconds = time.perf_counter() - t0
    return p


def last_line(p):
    return (p.stderr.strip().splitlines() or ["exit status %d" % p.returncode])[-1]


def cpu_now():
    """(wall, busy CPU seconds of the whole machine, CPU seconds of ours)."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:9]]
    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return (time.time(), (sum(v) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK"),
            a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime)


def other_cores(t0):
    """Cores busy with OTHER work since cpu_now() gave T0 (0 = quiet machine)."""
    t1 = cpu_now()
    return max(0.0, (t1[1] - t0[1] - (t1[2] - t0[2])) / max(t1[0] - t0[0], 1e-9))


# ---- P6 images, for the image-size knob -------------------------------------

_WS = rb"(?:\s|#[^\n]*\n)+"          # whitespace and '#' comments (POV-Ray writes some)
P6_HEADER = re.compile(rb"P6" + _WS + rb"(\d+)" + _WS + rb"(\d+)" + _WS + rb"255\s")

def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    m = P6_HEADER.match(data)
    w, h = int(m.group(1)), int(m.group(2))
    return w, h, data[m.end():m.end() + 3 * w * h]


def write_ppm(path, w, h, rgb):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + bytes(rgb))


def upscale(path, k):
    """PATH replicated k x k per pixel (what a k times larger display shows)."""
    if k == 1:
        return path
    w, h, rgb = read_ppm(path)
    rows = [b"".join(rgb[i:i + 3] * k for i in range(3 * w * y, 3 * w * (y + 1), 3)) * k
            for y in range(h)]
    out = path[:-4] + ".up.ppm"
    write_ppm(out, w * k, h * k, b"".join(rows))
    return out


def halve(src, dst):
    """DST = SRC averaged over 2 x 2 blocks, rounded (a 2x2-supersampled image)."""
    w, h, rgb = read_ppm(src)
    out = bytearray()
    for y in range(0, h - 1, 2):
        a, b = 3 * w * y, 3 * w * (y + 1)
        for x in range(0, 3 * (w - 1), 6):
            for c in range(3):
                s = rgb[a + x + c] + rgb[a + x + 3 + c] + rgb[b + x + c] + rgb[b + x + 3 + c]
                out.append((s + 2) // 4)
    write_ppm(dst, w // 2, h // 2, out)


def first_row(cmd):
    """(seconds to the PPM header and one full row on the pipe, seconds to the end)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    data, first, m = bytearray(), None, None
    while True:
        chunk = os.read(p.stdout.fileno(), 1 << 16)
        if not chunk:
            break
        data += chunk
        if first is None:
            m = P6_HEADER.match(data)
            if m and len(data) >= m.end() + 3 * int(m.group(1)):
                first = time.perf_counter() - t0
    total = time.perf_counter() - t0
    p.stdout.close()
    if p.wait() != 0 or first is None or \
            len(data) != m.end() + 3 * int(m.group(1)) * int(m.group(2)):
        raise RuntimeError("%s: exit %d, %d bytes, not one whole P6" % (cmd, p.returncode, len(data)))
    return first, total


class Bench:
    def __init__(self, a):
        self.c = MODES["quick" if a.quick else "full"]
        self.out = os.path.abspath(a.outdir)
        self.scanray, self.psnr = a.scanray, a.psnr
        self.vdir, self.idir = os.path.join(self.out, "variants"), os.path.join(self.out, "img")
        for d in (self.vdir, self.idir):
            os.makedirs(d, exist_ok=True)
        self.pov = None
        if not a.no_povray:
            v = run(["povray", "--version"])
            m = re.search(r"POV-Ray\s+[0-9]\S*", v.stdout + v.stderr)
            self.pov = m.group(0) if m else "unknown"
        self.rows, self.pov_failures, self.refs = [], [], {}

    # -- scene variants ----------------------------------------------------------

    def variant(self, name, src, sed=(), awk=None, expect=None):
        src = os.path.join(SCENES, src + ".pov")
        cmd = ["awk"] + awk + [src] if awk else ["sed"] + [a for e in sed for a in ("-e", e)] + [src]
        text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        if expect and not re.search(expect, text, re.M):
            raise RuntimeError("variant %s: the rewrite of %s did not take (%s)" % (name, src, expect))
        path = os.path.join(self.vdir, name + ".pov")
        with open(path, "w") as f:
            f.write(text)
        return path

    def grid(self, n, src="soft_16x16", adaptive=None, ai=False):
        sed = [r"s/\(area_light[^,]*,[^,]*,\)[[:space:]]*[0-9][0-9]*[[:space:]]*,"
               r"[[:space:]]*[0-9][0-9]*/\1 %d, %d/" % (n, n), r"/^[[:space:]]*adaptive[[:space:]]/d"]
        expect, name = r"area_light .*, %d, %d" % (n, n), "%s_g%d" % (src, n)
        if adaptive:
            sed.append(r"/area_light/s/$/ adaptive %d/" % adaptive)
            expect, name = expect + " adaptive %d" % adaptive, name + "_a%d" % adaptive
        if ai:
            sed.append(r"/area_light/s/$/ area_illumination on/")
            expect, name = expect + ".* area_illumination on", name + "_ai"
        return self.variant(name, src, sed, expect=expect)

    def blur(self, n):
        return self.variant("dof_near_b%d" % n, "dof_near",
                            [r"s/blur_samples[[:space:]][[:space:]]*[0-9][0-9]*/"
                             r"blur_samples %d variance 0/" % n], expect="blur_samples %d variance 0" % n)

    def spheres(self, n):
        # n of the 528 spheres, evenly spread: the scene's Keep knob draws
        # sphere i when (i * n) mod 528 < n
        return self.variant("many_spheres_%d" % n, "many_spheres",
                            [r"s/^#declare Keep = [0-9][0-9]*;/#declare Keep = %d;/" % n],
                            expect=r"^#declare Keep = %d;" % n)

    # -- renders -----------------------------------------------------------------

    def sr_cmd(self, scene, w, h, out, threads=1, extra=()):
        return [self.scanray, "-q", "--stats"] + (["-j", str(threads)] if threads else []) + \
            list(extra) + ["-W", str(w), "-H", str(h), "-o", out, scene]

    @staticmethod
    def pov_cmd(scene, w, h, out, threads=1):
        return ["povray", "-D", "-A"] + (["+WT%d" % threads] if threads else []) + \
            ["+W%d" % w, "+H%d" % h, "+FP", "+O" + out, scene]

    def compare(self, a, b):
        """(psnr, rmse) of two P6 files, or (None, None) when one is missing."""
        if not (a and b and os.path.exists(a) and os.path.exists(b)):
            return None, None
        p = run([self.psnr, a, b])
        m = re.search(r"psnr=(\S+) rmse=(\S+)", p.stdout)
        if p.returncode != 0 or not m:
            raise RuntimeError("sr_psnr %s %s: %s" % (a, b, p.stderr.strip()))
        return float(m.group(1)), float(m.group(2))

    def sr_ref(self, name, scene, w, h):
        """A converged reference by scanray (default threads: same bytes for any -j)."""
        out = os.path.join(self.idir, "ref_%s.sr.ppm" % name)
        p = run(self.sr_cmd(scene, w, h, out, None))
        self.refs[name] = dict(by="scanray", ok=p.returncode == 0,
                               note="" if p.returncode == 0 else last_line(p))
        return out if p.returncode == 0 else None

    def pov_ref(self, name, scene, w, h):
        """A converged POV-Ray render (default threads), for one cross-check."""
        out = os.path.join(self.idir, "ref_%s.pov.ppm" % name)
        p = run(self.pov_cmd(scene, w, h, out, None))
        ok = p.returncode == 0 and os.path.exists(out)
        self.refs[name] = dict(by="povray", ok=ok, note="" if ok else last_line(p))
        return out if ok else None

    def measure(self, section, items, ref=None, ref_label="", runs_sr=None, runs_pov=None):
        """Time ITEMS (dicts: knob, value, scene, w, h; optional threads, extra,
        pov, note, via) in interleaved rounds - every value once with scanray,
        then once with POV-Ray - so all of them see the same background load;
        then one row each, with errors against REF (via(img) maps an image to
        one comparable with REF first)."""
        runs_sr = runs_sr or self.c["runs_sr"]
        runs_pov = runs_pov if runs_pov is not None else self.c["runs_pov"]
        log("%s: %s" % (section, ", ".join("%s=%s" % (i["knob"], i["value"]) for i in items)))
        t0 = cpu_now()
        for it in items:
            base = os.path.join(self.idir, "%s_%s_%s" % (section, it["knob"], it["value"]))
            it.update(sr_img=base + ".sr.ppm", pov_img=base + ".pov.ppm", sr=[], render=[],
                      trace=[], povt=[], stats={}, sr_err="", pov_err="")
            it.setdefault("threads", 1)
            it["pov"] = it.get("pov", True) and self.pov is not None
        for r in range(max(runs_sr, runs_pov)):
            for it in items:
                if r < runs_sr and not it["sr_err"]:
                    p = run(self.sr_cmd(it["scene"], it["w"], it["h"], it["sr_img"],
                                              it["threads"], it.get("extra", ())))
                    if p.returncode != 0:
                        it["sr_err"] = last_line(p)
                        continue
                    it["stats"] = dict(re.findall(r"^([a-z_]+)=(\S+)$", p.stderr, re.M))
                    it["sr"].append(p.seconds)
                    it["render"].append(float(it["stats"].get("seconds", "nan")))
                if r < runs_pov and it["pov"] and not it["pov_err"]:
                    p = run(self.pov_cmd(it["scene"], it["w"], it["h"], it["pov_img"],
                                               it["threads"]))
                    tr = re.search(r"Trace Time:.*\(([0-9.]+) seconds\)", p.stderr)
                    if p.returncode != 0 or not tr or not os.path.exists(it["pov_img"]):
                        it["pov_err"] = last_line(p)
                        self.pov_failures.append("%s %s: %s" % (it["knob"], it["value"], it["pov_err"]))
                        continue
                    it["povt"].append(p.seconds)
                    it["trace"].append(float(tr.group(1)))
                    sh = re.search(r"Shadow Ray Tests:\s+([0-9]+)", p.stderr)
                    it["pov_shadow"] = sh and int(sh.group(1))
                    rays = re.search(r"^Rays:\s+([0-9]+)", p.stderr, re.M)
                    it["pov_rays"] = rays and int(rays.group(1))
        busy = other_cores(t0)
        for it in items:
            self.row(section, it, ref, ref_label, busy)
        return items

    def row(self, section, it, ref, ref_label, busy):
        via = it.get("via") or (lambda img: img)
        sr_ok, pov_ok = it["sr"] and os.path.exists(it["sr_img"]), bool(it["povt"])
        sr_e = self.compare(via(it["sr_img"]), ref) if sr_ok and ref else (None, None)
        pov_e = self.compare(via(it["pov_img"]), ref) if pov_ok and ref else (None, None)
        st = it["stats"]
        r = dict(section=section, knob=it["knob"], value=it["value"],
                 scene=os.path.basename(it["scene"])[:-4], width=it["w"], height=it["h"],
                 threads=it["threads"] or "default", ref=ref_label if ref else "",
                 sr_runs=len(it["sr"]), sr_rmse=sr_e[1], sr_psnr=sr_e[0],
                 pov_runs=len(it["povt"]), pov_rmse=pov_e[1], pov_psnr=pov_e[0],
                 pov_shadow_tests=it.get("pov_shadow"), pov_rays=it.get("pov_rays"), other_cores=busy,
                 sr_vs_pov_psnr=self.compare(it["sr_img"], it["pov_img"])[0] if sr_ok and pov_ok else None,
                 sr_times=" ".join("%.5f" % t for t in it["sr"]),
                 pov_times=" ".join("%.5f" % t for t in it["povt"]),
                 note="; ".join(x for x in (it.get("note", ""), it["sr_err"] and "scanray: " + it["sr_err"],
                                            it["pov_err"] and "povray: " + it["pov_err"]) if x))
        for k in ("primary_rays", "shadow_rays", "reflection_rays", "objects", "pixels"):
            r[k] = int(st[k]) if k in st else None
        for who, ts in (("sr", it["sr"]), ("pov", it["povt"])):
            if ts:
                r.update({who + "_wall_med": statistics.median(ts), who + "_wall_min": min(ts),
                          who + "_wall_max": max(ts)})
        r["sr_render_med"] = statistics.median(it["render"]) if it["render"] else None
        r["pov_trace_med"] = statistics.median(it["trace"]) if it["trace"] else None
        self.rows.append(r)
        return r

    # -- the sweep ---------------------------------------------------------------

    def run_all(self):
        c = self.c
        g, (w, h) = c["conv_grid"], c["size"]
        soft = os.path.join(SCENES, "soft_16x16.pov")
        log("references: %dx%d grid, %d blur samples, float" % (g, g, c["conv_blur"]))
        ref_soft = self.sr_ref("soft", self.grid(g), w, h)
        ref_soft_pov = self.pov_ref("soft_pov", self.grid(g), w, h) if self.pov else None
        ref_adapt = self.sr_ref("adaptive", self.grid(g, "adaptive_17"), *c["adaptive_size"])
        ref_dof = self.sr_ref("dof", self.blur(c["conv_blur"]), *c["blur_size"])
        ref_ai = self.sr_ref("soft_ai", self.grid(g, ai=True), w, h)
        tw, th = c["sizes"][-1]
        ref_size = None
        if self.sr_ref("size", soft, 2 * tw, 2 * th):
            ref_size = os.path.join(self.idir, "ref_size_half.sr.ppm")
            halve(os.path.join(self.idir, "ref_size.sr.ppm"), ref_size)

        self.measure("sweep", [dict(knob="grid", value=n, scene=self.grid(n), w=w, h=h)
                               for n in c["grid"]], ref_soft, "soft g%d" % g)
        aw, ah = c["adaptive_size"]
        self.measure("sweep", [dict(knob=k, value=n, scene=self.grid(n, "adaptive_17", a), w=aw, h=ah)
                               for k, a in (("full_grid", None), ("adaptive", 1)) for n in c["adaptive"]],
                     ref_adapt, "adaptive_17 full g%d" % g)
        bw, bh = c["blur_size"]
        self.measure("sweep", [dict(knob="blur_samples", value=n, scene=self.blur(n), w=bw, h=bh,
                                    note="variance 0: exactly N samples per pixel")
                               for n in c["blur"]], ref_dof, "dof_near b%d" % c["conv_blur"])
        self.measure("sweep", [dict(knob="size", value="%dx%d" % s, scene=soft, w=s[0], h=s[1],
                                    via=lambda img, k=tw // s[0]: upscale(img, k),
                                    note="upscaled x%d to %dx%d" % (tw // s[0], tw, th))
                               for s in c["sizes"]], ref_size, "soft_16x16 %dx%d/2" % (2 * tw, 2 * th),
                     c["size_runs"], c["size_runs"])
        n = c["ai_grid"]
        self.measure("sweep", [dict(knob="area_illumination", value=v, scene=self.grid(n, ai=v == "on"),
                                    w=w, h=h, note="grid %dx%d" % (n, n)) for v in ("off", "on")],
                     ref_ai, "soft g%d ai" % g)
        self.measure("sweep", [dict(knob="math", value=m, scene=self.grid(16), w=w, h=h, pov=False,
                                    extra=("--math", m), note="POV-Ray has no fixed-point mode")
                               for m in ("float", "fixed")], ref_soft, "soft g%d" % g)
        # explicit -j 1 and -j 2 at the largest size (a small frame is start-up bound)
        self.measure("sweep", [dict(knob="threads", value=v, scene=self.grid(16), w=tw, h=th, threads=j, pov=False,
                                    note="PPM output")
                               for v, j in (("1", 1), ("2", 2))])
        sw, sh = c["bvh_size"]
        self.measure("bvh", [dict(knob="spheres", value=n, scene=self.spheres(n), w=sw, h=sh,
                                  note="%d of the 528 spheres" % n) for n in c["bvh"]])
        # the 17x17 adaptive light vs its full grid at the largest size: rays and error
        full, ad = self.measure("adaptive_hl", [
            dict(knob=k, value=17, scene=self.grid(17, "adaptive_17", a), w=tw, h=th, threads=None,
                 pov=False) for k, a in (("full_grid", None), ("adaptive", 1))], runs_sr=1)
        self.rows[-1]["sr_psnr"], self.rows[-1]["sr_rmse"] = self.compare(ad["sr_img"], full["sr_img"])
        self.rows[-1]["ref"] = "its full grid"
        # focal blur at the scenes' own settings (adaptive: confidence 0.9,
        # variance 1/10000): time and samples per pixel beside POV-Ray's
        dw, dh = c["dof_size"]
        self.measure("dof", [dict(knob="own_settings", value=sc, scene=os.path.join(SCENES, sc + ".pov"),
                                  w=dw, h=dh, note="blur_samples 24, adaptive stop")
                             for sc in ("dof_near", "dof_far")], runs_sr=c["dof_runs"], runs_pov=c["dof_runs"])
        self.first_rows()
        return dict(refs=self.refs, pov_failures=self.pov_failures,
                    imagemagick=self.imagemagick(ref_soft),
                    ref_vs_pov=self.compare(ref_soft, ref_soft_pov)[0])

    def first_rows(self):
        w, h = self.c["ttfl_size"]
        for j in (1, 2):
            log("time to first scanline, -j %d" % j)
            cmd = [self.scanray, "-q", "-j", str(j), "-W", str(w), "-H", str(h), "-o", "-",
                   os.path.join(SCENES, "soft_16x16.pov")]
            try:
                ts = [first_row(cmd) for _ in range(self.c["ttfl_runs"])]
                note = ""
            except (RuntimeError, OSError) as e:
                ts, note = [], str(e)
            f, t = [x[0] for x in ts], [x[1] for x in ts]
            self.rows.append(dict(section="first_line", knob="threads", value=j, scene="soft_16x16",
                                  width=w, height=h, threads=j, sr_runs=len(ts), note=note,
                                  sr_times=" ".join("%.5f" % x for x in t)))
            if ts:
                self.rows[-1].update(first_row_med=statistics.median(f), first_row_min=min(f),
                                     first_row_max=max(f), sr_wall_med=statistics.median(t),
                                     sr_wall_min=min(t), sr_wall_max=max(t))

    def imagemagick(self, ref):
        """sr_psnr and ImageMagick's `compare -metric PSNR` on one pair."""
        img = os.path.join(self.idir, "sweep_grid_4.sr.ppm")
        if not shutil.which("compare") or not ref or not os.path.exists(img):
            return None
        p = run(["compare", "-metric", "PSNR", img, ref, "null:"])
        m = re.search(r"([0-9.]+|inf)", p.stderr)
        return dict(pair="soft_16x16 grid 4 vs its reference", sr_psnr=self.compare(img, ref)[0],
                    imagemagick=float(m.group(1)) if m else None,
                    version=run(["compare", "-version"]).stdout.partition("\n")[0])


def log(msg):
    print("bench: " + msg, flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-povray", action="store_true")
    for name in ("scanray", "psnr", "outdir"):
        ap.add_argument(name)
    a = ap.parse_args()
    def loadavg():
        with open("/proc/loadavg") as f:
            return f.read().rsplit(" ", 2)[0]
    t0, load0, start = cpu_now(), loadavg(), time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    b = Bench(a)
    extra = b.run_all()
    with open(os.path.join(b.out, "results.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, FIELDS)
        wr.writeheader()
        for r in b.rows:
            wr.writerow({k: "n/a" if r.get(k) is None else "%.6g" % r[k] if isinstance(r[k], float)
                         else r[k] for k in FIELDS})
    with open("/proc/cpuinfo") as f:
        cpu = (re.findall(r"^model name\s*:\s*(.*)$", f.read(), re.M) or ["unknown"])[0]
    with open(a.scanray, "rb") as f:
        sha = hashlib.sha256(f.read()).hexdigest()[:12]
    head = run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]).stdout.strip()
    meta = dict(mode="quick" if a.quick else "full", config=b.c, start=start,
                minutes=(time.time() - t0[0]) / 60, tree=head, nproc=os.cpu_count(), cpu=cpu,
                load_start=load0, load_end=loadavg(), other_cores=other_cores(t0),
                scanray=(lambda v: (v.stdout + v.stderr).strip())(run([a.scanray, "--version"])), scanray_sha=sha,
                povray=b.pov, **extra)
    with open(os.path.join(b.out, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    log("wrote %s/results.csv and meta.json" % b.out)


if __name__ == "__main__":
    sys.exit(main())

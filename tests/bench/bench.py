#!/usr/bin/env python3
"""bench.py - what accuracy costs in time: the sweep behind tests/bench/run.sh.

    python3 tests/bench/bench.py [--quick] [--no-povray] [--report-dir DIR]
                                 [--cortex-m BUILD_ROOT | --cortex-m-skip WHY]
                                 SCANRAY PSNR OUTDIR

Run it through tests/bench/run.sh, which checks the tools first. For every
accuracy knob it renders variants of the bundled scenes (copies rewritten
with sed into OUTDIR/variants), times scanray (-j 1) and POV-Ray 3.7 (+WT1)
side by side, measures each render's error against a converged reference
with sr_psnr, and writes

    OUTDIR/results.csv          one row per (scene, knob, value)
    OUTDIR/summary.json         headline figures, machine, checks
    REPORT_DIR/REPORT.md        table + reading (tests/bench/ for the full run)
    REPORT_DIR/accuracy_vs_time.png   error vs time, log axes (gnuplot)
    OUTDIR/cortex_m.csv         with --cortex-m: flash, RAM, instructions per
                                pixel of the bare-metal images (cortex_m.py)

then runs sanity checks on the numbers (never on timing thresholds), prints
"N passed, M failed" and exits 1 if any failed. Python 3 standard library,
sed, awk and gnuplot; ImageMagick's `compare` is used once, if present, to
cross-check sr_psnr.
"""
import argparse
import csv
import datetime
import hashlib
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import first_line  # noqa: E402  (time to the first streamed row)
import cortex_m  # noqa: E402  (make PORT=cortex-m size / size-features / cycles)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(ROOT, "scenes")

# The two modes. "full" is `make bench` (about 10 minutes on 2 cores, cold
# POV-Ray cache), "quick" is `make bench-quick` (about a minute, for CI).
MODES = {
    "full": dict(
        size=(320, 240),             # grid, area_illumination, math, threads
        adaptive_size=(160, 120),    # adaptive_17: full 33x33 is 1089 shadow rays a point
        blur_size=(160, 120),        # blur sweep (256 samples x 16 shadow rays each)
        runs_sr=5, runs_pov=3,
        grid=[1, 2, 4, 8, 16, 32],
        adaptive=[17, 33],
        blur=[1, 4, 16, 64, 256],
        sizes=[(80, 60), (160, 120), (320, 240), (640, 480)],
        ai_grid=16,
        bvh=[8, 32, 128, 528], bvh_size=(640, 480),
        headline_size=(640, 480), headline_runs=5,
        ttfl_size=(640, 480), ttfl_runs=5,
        conv_grid=64, conv_blur=1024,
    ),
    "quick": dict(
        size=(80, 60),
        adaptive_size=(80, 60),
        blur_size=(80, 60),
        runs_sr=3, runs_pov=3,
        grid=[1, 4, 16],
        adaptive=[17],
        blur=[1, 4, 16],
        sizes=[(40, 30), (80, 60)],
        ai_grid=4,
        bvh=[8, 528], bvh_size=(160, 120),
        headline_size=(80, 60), headline_runs=3,
        ttfl_size=(160, 120), ttfl_runs=3,
        conv_grid=64, conv_blur=512,
    ),
}

CSV_FIELDS = [
    "section", "scene", "knob", "value", "width", "height", "threads",
    "sr_runs", "sr_wall_med", "sr_wall_min", "sr_wall_max", "sr_render_med",
    "primary_rays", "shadow_rays", "reflection_rays", "objects",
    "ref", "sr_rmse", "sr_psnr",
    "pov_runs", "pov_wall_med", "pov_wall_min", "pov_wall_max",
    "pov_trace_med", "pov_shadow_tests", "pov_rmse", "pov_psnr",
    "sr_vs_pov_psnr", "note", "nproc", "cpu",
]

NA = "n/a"


def log(msg):
    print("bench: " + msg, flush=True)


# ---- small helpers ----------------------------------------------------------

def last_error(p):
    """The last stderr line of a failed command, without 'scanray: FILE: '."""
    lines = p.stderr.strip().splitlines() or ["exit status %d" % p.returncode]
    msg = re.sub(r"^scanray: ", "", lines[-1])
    return re.sub(r"^\S+\.pov(:[0-9]+)*: ", "", msg)


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, errors="replace", **kw)


def machine_info():
    nproc = run(["nproc"]).stdout.strip() or str(os.cpu_count())
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return nproc, cpu


def loadavg():
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "unknown"


class CpuMeter:
    """How busy the machine was with OTHER work while we measured: CPU time
    of the whole machine (/proc/stat) minus our own and our children's,
    divided by wall time, in cores (0 = quiet, nproc = every core taken)."""

    def __init__(self):
        self.t0, self.busy0, self.ours0 = time.time(), self._busy(), self._ours()

    @staticmethod
    def _busy():
        try:
            with open("/proc/stat") as f:
                v = [int(x) for x in f.readline().split()[1:]]
        except (OSError, ValueError):
            return None
        idle = v[3] + (v[4] if len(v) > 4 else 0)
        return (sum(v[:8]) - idle) / os.sysconf("SC_CLK_TCK")

    @staticmethod
    def _ours():
        import resource
        a = resource.getrusage(resource.RUSAGE_SELF)
        b = resource.getrusage(resource.RUSAGE_CHILDREN)
        return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime

    def other_cores(self):
        busy = self._busy()
        dt = time.time() - self.t0
        if busy is None or self.busy0 is None or dt <= 0:
            return None
        return max(0.0, (busy - self.busy0 - (self._ours() - self.ours0)) / dt)


def fmt(x, digits=3):
    if x is None:
        return NA
    if isinstance(x, str):
        return x
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if isinstance(x, int):
        return str(x)
    return "%.*f" % (digits, x)


def med(xs):
    return statistics.median(xs) if xs else None


# ---- PPM images (for the image-size knob: upscale and box-filter) ----------

def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1] in b" \t\r\n\v\f":
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while data[end:end + 1] not in b" \t\r\n\v\f":
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError("%s: not an 8-bit P6" % path)
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos:pos + 3 * w * h]


def write_ppm(path, w, h, rgb):
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h))
        f.write(rgb)


def upscale(w, h, rgb, k):
    """Pixel replication by an integer factor k (what a k-times display shows)."""
    rows = []
    for y in range(h):
        src = rgb[3 * w * y:3 * w * (y + 1)]
        row = b"".join(src[3 * x:3 * x + 3] * k for x in range(w))
        rows.append(row * k)
    return w * k, h * k, b"".join(rows)


def box_down(w, h, rgb, k):
    """Average k x k blocks (rounded): a supersampled, antialiased image."""
    ow, oh = w // k, h // k
    out = bytearray(3 * ow * oh)
    n = k * k
    for oy in range(oh):
        acc = [0] * (3 * ow)
        for dy in range(k):
            base = 3 * w * (oy * k + dy)
            line = rgb[base:base + 3 * w]
            for ox in range(ow):
                for dx in range(k):
                    p = 3 * (ox * k + dx)
                    a = 3 * ox
                    acc[a] += line[p]
                    acc[a + 1] += line[p + 1]
                    acc[a + 2] += line[p + 2]
        o = 3 * ow * oy
        for i, s in enumerate(acc):
            out[o + i] = (2 * s + n) // (2 * n)
    return ow, oh, bytes(out)


# ---- the bench ----------------------------------------------------------------

class Bench:
    def __init__(self, args):
        self.quick = args.quick
        self.cfg = MODES["quick" if args.quick else "full"]
        self.out = os.path.abspath(args.outdir)
        # Measure one binary: others may rebuild build/host/ while the bench
        # runs, so both tools are copied first and the copies are used.
        bindir = os.path.join(self.out, "bin")
        os.makedirs(bindir, exist_ok=True)
        self.scanray = os.path.join(bindir, "scanray")
        self.psnr = os.path.join(bindir, "sr_psnr")
        shutil.copy2(args.scanray, self.scanray)
        shutil.copy2(args.psnr, self.psnr)
        with open(self.scanray, "rb") as fh:
            self.sr_sha = hashlib.sha256(fh.read()).hexdigest()[:12]
        self.report_dir = os.path.abspath(args.report_dir or
                                          (self.out if args.quick else HERE))
        self.use_pov = not args.no_povray
        self.cm_root = args.cortex_m
        self.cm_skip = args.cortex_m_skip
        self.vdir = os.path.join(self.out, "variants")
        self.idir = os.path.join(self.out, "img")
        self.cache = os.environ.get("BENCH_CACHE") or os.path.join(self.out, "povray-cache")
        for d in (self.out, self.vdir, self.idir, self.cache, self.report_dir):
            os.makedirs(d, exist_ok=True)
        self.nproc, self.cpu = machine_info()
        self.pov_version = NA
        if self.use_pov:
            v = run(["povray", "--version"])
            m = re.search(r"POV-Ray\s+[0-9][^\s]*", v.stdout + v.stderr)
            self.pov_version = m.group(0) if m else "unknown"
        v = run([self.scanray, "--version"])
        self.sr_version = (v.stdout + v.stderr).strip().splitlines()[0] if v.returncode == 0 else NA
        self.rows = []
        self.measured = {}       # memo: identical renders are measured once
        self.refs = {}           # name -> dict(path, by, seconds, note)
        self.checks = []
        self.summary = {}
        self.pov_failures = []
        self.t_start = time.time()
        self.load_start = loadavg()
        self.meter = CpuMeter()

    # -- scene variants (sed / awk rewrites of copies of the bundled scenes) --

    def variant(self, name, src, sed_exprs=(), expect=None, awk=None):
        """Write OUTDIR/variants/NAME.pov from scenes/SRC with sed (or awk) and
        check that the rewrite took (EXPECT: a regex the result must match)."""
        src_path = os.path.join(SCENES, src)
        dst = os.path.join(self.vdir, name + ".pov")
        if awk is not None:
            cmd = ["awk"] + awk + [src_path]
        else:
            cmd = ["sed"] + [a for e in sed_exprs for a in ("-e", e)] + [src_path]
        r = run(cmd)
        if r.returncode != 0:
            raise RuntimeError("%s failed: %s" % (cmd[0], r.stderr.strip()))
        if expect and not re.search(expect, r.stdout, re.M):
            raise RuntimeError("variant %s: rewrite of %s did not take (%s)" % (name, src, expect))
        with open(src_path) as f:
            if f.read() == r.stdout:
                return src_path      # the knob value is the scene's own: use the scene
        with open(dst, "w") as f:
            f.write(r.stdout)
        return dst

    def v_grid(self, n, src="soft_16x16.pov", adaptive=None, ai=False, tag=None):
        exprs = [r"s/\(area_light[^,]*,[^,]*,\)[[:space:]]*[0-9][0-9]*[[:space:]]*,"
                 r"[[:space:]]*[0-9][0-9]*/\1 %d, %d/" % (n, n)]
        exprs.append(r"/^[[:space:]]*adaptive[[:space:]]/d")
        expect = r"area_light .*, %d, %d" % (n, n)
        if adaptive is not None:
            exprs.append(r"/area_light/s/$/ adaptive %d/" % adaptive)
            expect += r" adaptive %d" % adaptive
        if ai:
            exprs.append(r"/area_light/s/$/ area_illumination on/")
            expect += r".* area_illumination on"
        name = tag or "%s_g%d%s%s" % (src[:-4], n, "_a%d" % adaptive if adaptive is not None else "",
                                       "_ai" if ai else "")
        return self.variant(name, src, exprs, expect)

    def v_blur(self, n, src="dof_near.pov"):
        exprs = [r"s/blur_samples[[:space:]][[:space:]]*[0-9][0-9]*/blur_samples %d variance 0/" % n]
        return self.variant("%s_b%d" % (src[:-4], n), src, exprs,
                            r"blur_samples %d variance 0" % n)

    def v_spheres(self, n, src="many_spheres.pov", total=528):
        # keep n of the 528 spheres, evenly spread through the list (sphere i is
        # kept when (i*n) mod total < n), so the subset still covers the floor
        prog = ('/^[[:space:]]*sphere[[:space:]]*\\{/ { if ((i * %d) %% %d < %d) print; i++; next } '
                '{ print }' % (n, total, n))
        path = self.variant("many_spheres_%d" % n, src, awk=["-v", "i=0", prog])
        with open(path) as f:
            got = sum(1 for line in f if re.match(r"\s*sphere\s*\{", line))
        if got != n:
            raise RuntimeError("many_spheres_%d has %d spheres" % (n, got))
        return path

    # -- renders --

    def sr_cmd(self, scene, w, h, out, threads=1, extra=()):
        cmd = [self.scanray, "-q", "--stats"]
        if threads is not None:
            cmd += ["-j", str(threads)]
        return cmd + list(extra) + ["-W", str(w), "-H", str(h), "-o", out, scene]

    def pov_cmd(self, scene, w, h, out, threads=1):
        cmd = ["povray", "-D", "-A"]
        if threads is not None:
            cmd.append("+WT%d" % threads)
        return cmd + ["+W%d" % w, "+H%d" % h, "+FP", "+O" + out, scene]

    @staticmethod
    def parse_stats(text):
        st = {}
        for line in text.splitlines():
            m = re.match(r"^([a-z_]+)=(\S+)$", line.strip())
            if m:
                st[m.group(1)] = m.group(2)
        return st

    @staticmethod
    def parse_pov(text):
        trace = re.search(r"Trace Time:.*\(([0-9.]+) seconds\)", text)
        shadow = re.search(r"Shadow Ray Tests:\s+([0-9]+)", text)
        return (float(trace.group(1)) if trace else None,
                int(shadow.group(1)) if shadow else None)

    def measure(self, key, scene, w, h, threads=1, extra=(), runs_sr=None, runs_pov=None,
                pov=True):
        """Time one render by scanray and POV-Ray (see measure_group)."""
        return self.measure_group([dict(key=key, scene=scene, w=w, h=h, threads=threads,
                                        extra=extra, pov=pov)], runs_sr, runs_pov)[0]

    def measure_group(self, items, runs_sr=None, runs_pov=None):
        """Time every render of a knob with the runs interleaved: in each round
        every value runs once with scanray, then once with POV-Ray, so all the
        values of a knob (and both renderers) see the same background load.
        ITEMS: dicts with key, scene, w, h, threads, extra, pov. Results are
        memoised by key: a render already measured is not run again."""
        runs_sr = self.cfg["runs_sr"] if runs_sr is None else runs_sr
        runs_pov = self.cfg["runs_pov"] if runs_pov is None else runs_pov
        todo = []
        for it in items:
            if it["key"] in self.measured:
                continue
            m = dict(sr_times=[], sr_render=[], stats={}, sr_img=None, sr_err=None,
                     pov_times=[], pov_trace=[], pov_shadow=None, pov_img=None, pov_err=None,
                     threads=it.get("threads", 1), sr_ok=True,
                     pov_ok=it.get("pov", True) and self.use_pov,
                     sr_out=os.path.join(self.idir, it["key"] + ".sr.ppm"),
                     pov_out=os.path.join(self.idir, it["key"] + ".pov.ppm"))
            for stale in (m["sr_out"], m["pov_out"]):
                if os.path.exists(stale):
                    os.remove(stale)
            self.measured[it["key"]] = m
            todo.append((it, m))
        for r in range(max(runs_sr, runs_pov)):
            for it, m in todo:
                if m["sr_ok"] and r < runs_sr:
                    self._run_sr(it, m)
                if m["pov_ok"] and r < runs_pov:
                    self._run_pov(it, m)
        return [self.measured[it["key"]] for it in items]

    def _run_sr(self, it, m):
        cmd = self.sr_cmd(it["scene"], it["w"], it["h"], m["sr_out"], m["threads"],
                          it.get("extra", ()))
        t0 = time.perf_counter()
        p = run(cmd)
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            m["sr_err"] = last_error(p)
            m["sr_ok"] = False
            return
        m["sr_times"].append(dt)
        m["stats"] = self.parse_stats(p.stderr)
        if "seconds" in m["stats"]:
            m["sr_render"].append(float(m["stats"]["seconds"]))
        m["sr_img"] = m["sr_out"]

    def _run_pov(self, it, m):
        cmd = self.pov_cmd(it["scene"], it["w"], it["h"], m["pov_out"], m["threads"])
        t0 = time.perf_counter()
        p = run(cmd)
        dt = time.perf_counter() - t0
        trace, shadow = self.parse_pov(p.stderr)
        if p.returncode != 0 or not os.path.exists(m["pov_out"]) or trace is None:
            m["pov_err"] = last_error(p)
            self.pov_failures.append("%s: %s" % (it["key"], m["pov_err"]))
            m["pov_ok"] = False
            return
        m["pov_times"].append(dt)
        m["pov_trace"].append(trace)
        m["pov_shadow"] = shadow
        m["pov_img"] = m["pov_out"]

    def compare(self, a, b):
        """(psnr, rmse) of two P6 files by sr_psnr; None when either is missing."""
        if not a or not b or not os.path.exists(a) or not os.path.exists(b):
            return None
        p = run([self.psnr, a, b])
        mm = re.search(r"psnr=(\S+) rmse=(\S+)", p.stdout)
        if p.returncode != 0 or not mm:
            raise RuntimeError("sr_psnr %s %s: %s" % (a, b, p.stderr.strip()))
        return float(mm.group(1)), float(mm.group(2))

    def sr_reference(self, name, scene, w, h, extra=()):
        """A converged reference rendered by scanray at its default thread
        count (same bytes for any -j; the reference's time is not a result)."""
        out = os.path.join(self.idir, "ref_" + name + ".sr.ppm")
        t0 = time.perf_counter()
        p = run(self.sr_cmd(scene, w, h, out, None, extra))
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            msg = last_error(p)
            return dict(path=None, by="scanray", seconds=None, note=msg)
        return dict(path=out, by="scanray", seconds=dt, note="")

    def pov_reference(self, name, scene, w, h):
        """A converged POV-Ray render (default threads), cached by the hash of
        the scene text, the command line and POV-Ray's version."""
        if not self.use_pov:
            return dict(path=None, by="povray", seconds=None, note="povray not installed")
        with open(scene, "rb") as f:
            text = f.read()
        args = " ".join(self.pov_cmd("SCENE", w, h, "OUT", None))
        key = hashlib.sha256(text + b"\n" + args.encode() + b"\n" +
                             self.pov_version.encode()).hexdigest()[:24]
        cached = os.path.join(self.cache, key + ".ppm")
        out = os.path.join(self.idir, "ref_" + name + ".pov.ppm")
        if os.path.exists(cached) and os.path.getsize(cached) > 0:
            shutil.copyfile(cached, out)
            return dict(path=out, by="povray", seconds=None, note="cached")
        t0 = time.perf_counter()
        tmp = cached[:-4] + ".tmp.ppm"     # POV-Ray adds .ppm to a name without it
        p = run(self.pov_cmd(scene, w, h, tmp, None))
        dt = time.perf_counter() - t0
        if p.returncode != 0 or not os.path.exists(tmp):
            msg = last_error(p)
            self.pov_failures.append("reference %s: %s" % (name, msg))
            return dict(path=None, by="povray", seconds=None, note=msg)
        os.replace(tmp, cached)
        shutil.copyfile(cached, out)
        return dict(path=out, by="povray", seconds=dt, note="")

    # -- rows --

    def add_row(self, section, scene, knob, value, w, h, m, ref_name=None, ref_path=None,
                note="", compare_via=None):
        """One result row from a measurement M; error of both renderers vs the
        reference REF_PATH (COMPARE_VIA(img) may map an image to a comparable
        file first, e.g. upscale it to the reference size)."""
        def err(img):
            if not img or not ref_path:
                return None
            if compare_via:
                img = compare_via(img)
            return self.compare(img, ref_path)
        st = m["stats"]
        sr_e = err(m["sr_img"])
        pov_e = err(m["pov_img"])
        both = self.compare(m["sr_img"], m["pov_img"])
        notes = [note] if note else []
        if m["sr_err"]:
            notes.append("scanray: " + m["sr_err"])
        if m["pov_err"]:
            notes.append("povray: " + m["pov_err"])
        threads = m["threads"]
        row = dict(
            section=section, scene=scene, knob=knob, value=value, width=w, height=h,
            threads="1" if threads == 1 else "default(%s)" % self.nproc,
            sr_runs=len(m["sr_times"]),
            sr_wall_med=med(m["sr_times"]),
            sr_wall_min=min(m["sr_times"]) if m["sr_times"] else None,
            sr_wall_max=max(m["sr_times"]) if m["sr_times"] else None,
            sr_render_med=med(m["sr_render"]),
            primary_rays=int(st["primary_rays"]) if "primary_rays" in st else None,
            shadow_rays=int(st["shadow_rays"]) if "shadow_rays" in st else None,
            reflection_rays=int(st["reflection_rays"]) if "reflection_rays" in st else None,
            objects=int(st["objects"]) if "objects" in st else None,
            ref=ref_name or "",
            sr_rmse=sr_e[1] if sr_e else None, sr_psnr=sr_e[0] if sr_e else None,
            pov_runs=len(m["pov_times"]),
            pov_wall_med=med(m["pov_times"]),
            pov_wall_min=min(m["pov_times"]) if m["pov_times"] else None,
            pov_wall_max=max(m["pov_times"]) if m["pov_times"] else None,
            pov_trace_med=med(m["pov_trace"]),
            pov_shadow_tests=m["pov_shadow"],
            pov_rmse=pov_e[1] if pov_e else None, pov_psnr=pov_e[0] if pov_e else None,
            sr_vs_pov_psnr=both[0] if both else None,
            note="; ".join(notes), nproc=self.nproc, cpu=self.cpu,
        )
        self.rows.append(row)
        return row

    # -- the sweep --

    def references(self):
        c = self.cfg
        w, h = c["size"]
        g = c["conv_grid"]
        log("references (converged: %dx%d grid, %d blur samples, float)" % (g, g, c["conv_blur"]))
        soft = self.v_grid(g, tag="ref_soft_g%d" % g)
        self.refs["soft"] = self.sr_reference("soft", soft, w, h)
        self.refs["soft_pov"] = self.pov_reference("soft", soft, w, h)
        adapt = self.v_grid(g, src="adaptive_17.pov", tag="ref_adaptive_g%d" % g)
        self.refs["adaptive"] = self.sr_reference("adaptive", adapt, *c["adaptive_size"])
        bw, bh = c["blur_size"]
        dof = self.v_blur(c["conv_blur"])
        self.refs["dof"] = self.sr_reference("dof", dof, bw, bh)
        # area_illumination on: scanray's own converged render once it can make
        # one, else POV-Ray's (named so in the ref column)
        ai = self.v_grid(g, ai=True, tag="ref_soft_g%d_ai" % g)
        r = self.sr_reference("soft_ai", ai, w, h)
        if r["path"] is None:
            log("scanray cannot render the area_illumination reference (%s); %s" % (
                r["note"], "using POV-Ray's" if self.use_pov else
                "no reference for that knob (povray not installed)"))
            r2 = self.pov_reference("soft_ai", ai, w, h)
            r2["sr_note"] = r["note"]
            r = r2
        self.refs["soft_ai"] = r
        # image size: the 16x16 scene at twice the largest size, box-filtered 2x2
        sw, sh = c["sizes"][-1]
        big = self.sr_reference("size_2x", os.path.join(SCENES, "soft_16x16.pov"), 2 * sw, 2 * sh)
        if big["path"]:
            bw2, bh2, rgb = read_ppm(big["path"])
            dw, dh, drgb = box_down(bw2, bh2, rgb, 2)
            path = os.path.join(self.idir, "ref_size.sr.ppm")
            write_ppm(path, dw, dh, drgb)
            big = dict(big, path=path)
        self.refs["size"] = big

    def ref_label(self, name):
        r = self.refs[name]
        if not r["path"]:
            return None, None
        label = {"soft": "soft g%d" % self.cfg["conv_grid"],
                 "adaptive": "adaptive_17 full g%d" % self.cfg["conv_grid"],
                 "dof": "dof_near b%d" % self.cfg["conv_blur"],
                 "soft_ai": "soft g%d ai" % self.cfg["conv_grid"],
                 "size": "soft_16x16 %dx%d/2" % tuple(2 * v for v in self.cfg["sizes"][-1])}[name]
        if r["by"] == "povray":
            label = "povray: " + label
        return label, r["path"]

    def headline(self):
        """scanray -j 1 vs POV-Ray +WT1 on soft_16x16, interleaved."""
        c = self.cfg
        w, h = c["headline_size"]
        log("headline: soft_16x16 %dx%d, %d interleaved runs each" % (w, h, c["headline_runs"]))
        meter = CpuMeter()
        m = self.measure("soft_g16_%dx%d" % (w, h), os.path.join(SCENES, "soft_16x16.pov"),
                         w, h, runs_sr=c["headline_runs"], runs_pov=c["headline_runs"])
        pairs = [p / s for s, p in zip(m["sr_times"], m["pov_times"])]
        hl = dict(width=w, height=h, runs=c["headline_runs"],
                  other_cores=meter.other_cores(),
                  sr_times=m["sr_times"], pov_times=m["pov_times"],
                  ratio_pairs_med=med(pairs), ratio_pairs_min=min(pairs, default=None),
                  ratio_pairs_max=max(pairs, default=None),
                  ratio_min=(min(m["pov_times"]) / min(m["sr_times"])
                             if m["sr_times"] and m["pov_times"] else None),
                  sr_wall=med(m["sr_times"]), sr_wall_min=min(m["sr_times"], default=None),
                  sr_wall_max=max(m["sr_times"], default=None),
                  sr_render=med(m["sr_render"]),
                  pov_wall=med(m["pov_times"]), pov_wall_min=min(m["pov_times"], default=None),
                  pov_wall_max=max(m["pov_times"], default=None),
                  pov_trace=med(m["pov_trace"]),
                  sr_shadow=int(m["stats"].get("shadow_rays", 0)) or None,
                  pov_shadow=m["pov_shadow"])
        if hl["sr_wall"] and hl["pov_wall"]:
            hl["ratio_wall"] = hl["pov_wall"] / hl["sr_wall"]
        if hl["sr_render"] and hl["pov_trace"]:
            hl["ratio_trace"] = hl["pov_trace"] / hl["sr_render"]
        both = self.compare(m["sr_img"], m["pov_img"])
        hl["sr_vs_pov_psnr"] = both[0] if both else None
        self.summary["speed"] = hl

    def sweep(self, knob, scene_name, ref_name, items, section="sweep"):
        """Measure a knob's values as one interleaved group and add their rows.
        ITEMS: (value, measure-item dict, row keyword arguments)."""
        log("%s: %s" % (knob, ", ".join(str(v) for v, _i, _k in items)))
        ref, rpath = self.ref_label(ref_name) if ref_name else (None, None)
        ms = self.measure_group([it for _v, it, _k in items])
        for (value, it, kw), m in zip(items, ms):
            self.add_row(section, scene_name, kw.pop("knob", knob), value, it["w"], it["h"], m,
                         ref, rpath, **kw)

    def sweep_grid(self):
        w, h = self.cfg["size"]
        self.sweep("grid", "soft_16x16", "soft", [
            (n, dict(key="soft_g%d_%dx%d" % (n, w, h), scene=self.v_grid(n), w=w, h=h), {})
            for n in self.cfg["grid"]])

    def sweep_adaptive(self):
        w, h = self.cfg["adaptive_size"]
        items = []
        for n in self.cfg["adaptive"]:
            for a in (None, 1):
                items.append((n, dict(key="adaptive_g%d%s_%dx%d" % (n, "_a1" if a else "", w, h),
                                      scene=self.v_grid(n, src="adaptive_17.pov", adaptive=a),
                                      w=w, h=h),
                              dict(knob="adaptive" if a else "full_grid")))
        self.sweep("adaptive", "adaptive_17", "adaptive", items)

    def sweep_blur(self):
        w, h = self.cfg["blur_size"]
        self.sweep("blur_samples", "dof_near", "dof", [
            (n, dict(key="dof_b%d_%dx%d" % (n, w, h), scene=self.v_blur(n), w=w, h=h),
             dict(note="variance 0: exactly N samples per pixel"))
            for n in self.cfg["blur"]])

    def sweep_size(self):
        c = self.cfg
        tw, th = c["sizes"][-1]
        scene = os.path.join(SCENES, "soft_16x16.pov")

        def upscaled(img):
            w, h, rgb = read_ppm(img)
            k = tw // w
            if k == 1:
                return img
            uw, uh, urgb = upscale(w, h, rgb, k)
            path = img[:-4] + ".up.ppm"
            write_ppm(path, uw, uh, urgb)
            return path

        items = []
        for (w, h) in c["sizes"]:
            # the headline's render is this knob's value at the headline size
            hl = (w, h) == tuple(c["headline_size"])
            key = ("soft_g16_%dx%d" if hl else "size_%dx%d") % (w, h)
            note = "upscaled x%d to %dx%d" % (tw // w, tw, th)
            if hl:
                note += "; timed with the speed headline (%d runs)" % c["headline_runs"]
            items.append(("%dx%d" % (w, h), dict(key=key, scene=scene, w=w, h=h),
                          dict(note=note, compare_via=upscaled)))
        self.sweep("size", "soft_16x16", "size", items)

    def sweep_ai(self):
        w, h = self.cfg["size"]
        n = self.cfg["ai_grid"]
        self.sweep("area_illumination", "soft_16x16", "soft_ai", [
            ("on" if on else "off",
             dict(key="ai_%s_g%d_%dx%d" % ("on" if on else "off", n, w, h),
                  scene=self.v_grid(n, ai=on), w=w, h=h),
             dict(note="grid %dx%d" % (n, n)))
            for on in (False, True)])

    def sweep_math(self):
        w, h = self.cfg["size"]
        scene = self.v_grid(16)
        # POV-Ray has no fixed-point mode (its float numbers: the grid 16 row)
        self.sweep("math", "soft_16x16", "soft", [
            (kind, dict(key="math_%s_%dx%d" % (kind, w, h), scene=scene, w=w, h=h,
                        extra=("--math", kind), pov=False),
             dict(note="POV-Ray has no fixed-point mode"))
            for kind in ("float", "fixed")])

    def sweep_threads(self):
        w, h = self.cfg["size"]
        scene = self.v_grid(16)
        meter = CpuMeter()
        self.sweep("threads", "soft_16x16", "soft", [
            ("1", dict(key="threads_1_%dx%d" % (w, h), scene=scene, w=w, h=h, threads=1),
             dict(note="scanray -j 1, POV-Ray +WT1")),
            ("default", dict(key="threads_def_%dx%d" % (w, h), scene=scene, w=w, h=h,
                             threads=None),
             dict(note="scanray without -j, POV-Ray without +WT1"))])
        self.summary["threads_other_cores"] = meter.other_cores()

    def sweep_bvh(self):
        w, h = self.cfg["bvh_size"]
        self.sweep("spheres", "many_spheres", None, [
            (n, dict(key="spheres_%d_%dx%d" % (n, w, h), scene=self.v_spheres(n), w=w, h=h),
             dict(note="%d of the 528 spheres" % n))
            for n in self.cfg["bvh"]], section="bvh")

    def adaptive_headline(self):
        """17x17 adaptive 1 vs its full grid at the headline size (one render
        each, default threads: ray counts and pixels do not depend on -j)."""
        w, h = self.cfg["headline_size"]
        out = {}
        for a in (None, 1):
            scene = self.v_grid(17, src="adaptive_17.pov", adaptive=a)
            img = os.path.join(self.idir, "adhl_%s.sr.ppm" % ("a1" if a else "full"))
            p = run(self.sr_cmd(scene, w, h, img, None))
            if p.returncode != 0:
                self.summary["adaptive"] = dict(error=p.stderr.strip())
                return
            out[a] = (int(self.parse_stats(p.stderr)["shadow_rays"]), img)
        psnr = self.compare(out[None][1], out[1][1])[0]
        self.summary["adaptive"] = dict(width=w, height=h, full_shadow=out[None][0],
                                        adaptive_shadow=out[1][0],
                                        ratio=out[None][0] / out[1][0], psnr=psnr)

    def ttfl(self):
        w, h = self.cfg["ttfl_size"]
        scene = os.path.join(SCENES, "soft_16x16.pov")
        res = {}
        for j in (1, 2):
            log("time to first scanline, -j %d" % j)
            cmd = [self.scanray, "-q", "-j", str(j), "-W", str(w), "-H", str(h), "-o", "-", scene]
            firsts, totals = [], []
            try:
                for _ in range(self.cfg["ttfl_runs"]):
                    f, t, _n = first_line.time_stream(cmd)
                    firsts.append(f)
                    totals.append(t)
            except (first_line.StreamError, OSError) as e:
                res[j] = dict(error=str(e))
                continue
            res[j] = dict(first_med=med(firsts), first_min=min(firsts), first_max=max(firsts),
                          total_med=med(totals), runs=len(firsts))
        self.summary["ttfl"] = dict(width=w, height=h, by_threads=res)

    def imagemagick_crosscheck(self):
        """sr_psnr vs ImageMagick `compare -metric PSNR` on one pair."""
        row = next((r for r in self.rows if r["knob"] == "grid" and r["value"] == 4), None)
        if not row:
            return
        a = os.path.join(self.idir, "soft_g4_%dx%d.sr.ppm" % self.cfg["size"])
        b = self.refs["soft"]["path"]
        ours = self.compare(a, b)
        res = dict(pair="soft_16x16 grid 4 vs the grid-%d reference" % self.cfg["conv_grid"],
                   sr_psnr=ours[0] if ours else None, imagemagick=None)
        if shutil.which("compare"):
            p = run(["compare", "-metric", "PSNR", a, b, "null:"])
            mm = re.search(r"([0-9.]+|inf)", p.stderr)
            if mm:
                res["imagemagick"] = float(mm.group(1))
            res["imagemagick_version"] = (run(["compare", "-version"]).stdout.splitlines() or [""])[0]
        self.summary["psnr_crosscheck"] = res

    def reference_crosscheck(self):
        a, b = self.refs["soft"]["path"], self.refs["soft_pov"]["path"]
        both = self.compare(a, b)
        self.summary["ref_crosscheck"] = dict(psnr=both[0] if both else None,
                                              rmse=both[1] if both else None,
                                              pov_note=self.refs["soft_pov"]["note"])

    # -- sanity checks (numbers, never timing thresholds) --

    def check(self, name, ok, detail=""):
        self.checks.append(dict(name=name, ok=bool(ok), detail=detail))
        print("check: %-34s %s%s" % (name, "PASS" if ok else "FAIL",
                                     "  (" + detail + ")" if detail else ""), flush=True)

    def sanity(self):
        rows = self.rows
        # every time we measured is positive, and min <= median <= max
        bad = []
        for r in rows:
            for p in ("sr", "pov"):
                mn, md, mx = r[p + "_wall_min"], r[p + "_wall_med"], r[p + "_wall_max"]
                if md is not None and not (0 < mn <= md <= mx):
                    bad.append("%s %s=%s %s" % (r["knob"], r["value"], p, md))
            if r["pov_trace_med"] is not None and not r["pov_trace_med"] > 0:
                bad.append("%s %s pov trace" % (r["knob"], r["value"]))
        self.check("times positive", not bad and any(r["sr_wall_med"] for r in rows),
                   ", ".join(bad[:3]))
        # a row that should have been rendered by scanray was
        missing = [("%s=%s" % (r["knob"], r["value"])) for r in rows
                   if r["sr_wall_med"] is None and r["knob"] not in ("area_illumination", "math")]
        self.check("scanray rendered every variant", not missing, ", ".join(missing))
        if self.use_pov:
            self.check("povray rendered every variant", not self.pov_failures,
                       "; ".join(self.pov_failures[:2]))

        grid = [r for r in rows if r["knob"] == "grid" and r["shadow_rays"] is not None]
        base = next((r for r in grid if r["value"] == 1), None)
        if base and len(grid) > 1:
            worst = max(abs(r["shadow_rays"] / (r["value"] ** 2 * base["shadow_rays"]) - 1)
                        for r in grid)
            self.check("grid: shadow_rays ~ n^2", worst < 0.10,
                       "largest deviation from n^2 x shadow_rays(n=1): %.2f%%" % (100 * worst))
        # primary rays: one per pixel, or N per pixel with blur_samples N variance 0
        bad = []
        for r in rows:
            if r["primary_rays"] is None:
                continue
            want = r["width"] * r["height"] * (r["value"] if r["knob"] == "blur_samples" else 1)
            if r["primary_rays"] != want:
                bad.append("%s=%s: %d != %d" % (r["knob"], r["value"], r["primary_rays"], want))
        self.check("primary_rays = pixels x samples", not bad, "; ".join(bad[:3]))
        bad = [("%s=%s" % (r["knob"], r["value"])) for r in rows
               if r["reflection_rays"] not in (None, 0)]
        self.check("reflection_rays = 0 (no mirrors)", not bad, ", ".join(bad))

        def increasing(knob, label, from_value=None):
            pts = sorted((r["value"], r["sr_psnr"]) for r in rows
                         if r["knob"] == knob and r["sr_psnr"] is not None
                         and (from_value is None or r["value"] >= from_value))
            ok = len(pts) >= 3 and all(b[1] > a[1] for a, b in zip(pts, pts[1:]))
            self.check(label, ok, " < ".join("%s:%.1f" % (v, p) for v, p in pts))
        increasing("grid", "grid: PSNR rises with n")
        increasing("blur_samples", "blur: PSNR rises with samples")

        for n in self.cfg["adaptive"]:
            full = next((r for r in rows if r["knob"] == "full_grid" and r["value"] == n), None)
            ad = next((r for r in rows if r["knob"] == "adaptive" and r["value"] == n), None)
            if full and ad and full["shadow_rays"] and ad["shadow_rays"]:
                self.check("adaptive %d: fewer shadow rays" % n,
                           ad["shadow_rays"] < full["shadow_rays"],
                           "%d vs %d" % (ad["shadow_rays"], full["shadow_rays"]))
        bvh = [r for r in rows if r["section"] == "bvh" and r["primary_rays"] is not None]
        if bvh:
            ok = len({r["primary_rays"] for r in bvh}) == 1 and \
                all(r["objects"] in (None, r["value"] + 1) for r in bvh)
            self.check("bvh: same primary rays, N+1 objects", ok,
                       ", ".join("%d:%s" % (r["value"], r["objects"]) for r in bvh))
        t = self.summary.get("ttfl", {}).get("by_threads", {})
        ok = bool(t) and all("first_med" in v and 0 < v["first_min"] and
                             v["first_med"] <= v["total_med"] for v in t.values())
        self.check("first scanline: 0 < t <= total", ok,
                   "; ".join("-j %d %s" % (j, v.get("error", "")) for j, v in t.items()
                             if "error" in v))
        x = self.summary.get("psnr_crosscheck", {})
        if x.get("imagemagick") is not None and x.get("sr_psnr") is not None:
            self.check("sr_psnr = ImageMagick PSNR", abs(x["sr_psnr"] - x["imagemagick"]) < 0.01,
                       "%.4f vs %.4f" % (x["sr_psnr"], x["imagemagick"]))
        for name in ("soft", "adaptive", "dof", "size"):
            self.check("reference %s rendered" % name, self.refs[name]["path"] is not None,
                       self.refs[name]["note"])
        if "targets" in self.summary["cortex_m"]:
            for name, ok, detail in cortex_m.checks(self.summary["cortex_m"]):
                self.check(name, ok, detail)

    # -- output --

    def write_csv(self):
        path = os.path.join(self.out, "results.csv")
        with open(path, "w", newline="") as f:
            wr = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
            wr.writeheader()
            for r in self.rows:
                out = {}
                for k in CSV_FIELDS:
                    v = r.get(k)
                    if v is None:
                        v = NA
                    elif isinstance(v, float):
                        v = fmt(v, 6 if k.endswith("_rmse") else 4)
                    out[k] = v
                wr.writerow(out)
        return path

    CURVES = [
        # (data file, title (%s: the image size), knobs, renderer, line type)
        ("grid_sr", "scanray: area_light n x n (soft_16x16 %s)", ("grid",), "sr", 1),
        ("grid_pov", "POV-Ray: area_light n x n", ("grid",), "pov", 1),
        ("blur_sr", "scanray: blur_samples N, variance 0 (dof_near %s)", ("blur_samples",), "sr", 2),
        ("blur_pov", "POV-Ray: blur_samples N", ("blur_samples",), "pov", 2),
        ("full_sr", "scanray: full grid n x n (adaptive_17 %s)", ("full_grid",), "sr", 3),
        ("full_pov", "POV-Ray: full grid n x n", ("full_grid",), "pov", 3),
        ("adapt_sr", "scanray: n x n adaptive 1 (adaptive_17 %s)", ("adaptive",), "sr", 4),
        ("adapt_pov", "POV-Ray: n x n adaptive 1", ("adaptive",), "pov", 4),
        ("size_sr", "scanray: image size (soft_16x16, seen at %s)", ("size",), "sr", 5),
        ("size_pov", "POV-Ray: image size", ("size",), "pov", 5),
        ("ai_sr", "scanray: area_illumination off/on (%s, vs ai reference)", ("area_illumination",), "sr", 6),
        ("ai_pov", "POV-Ray: area_illumination off/on", ("area_illumination",), "pov", 6),
        ("math_sr", "scanray: --math float/fixed (%s)", ("math",), "sr", 7),
    ]

    def plot(self):
        gp = shutil.which("gnuplot")
        png = os.path.join(self.report_dir, "accuracy_vs_time.png")
        if not gp:
            return None, "gnuplot not found (install the Debian package gnuplot-nox)"
        pdir = os.path.join(self.out, "plot")
        os.makedirs(pdir, exist_ok=True)
        terms = run([gp, "-e", "set terminal"]).stdout + run([gp, "-e", "set terminal"]).stderr
        term = "pngcairo size 1200,800 font 'Sans,10'" if "pngcairo" in terms else "png size 1200,800"
        size_label = "%dx%d" % self.cfg["sizes"][-1]
        plots = []
        all_e = []
        for name, title, knobs, who, lt in self.CURVES:
            pts = []
            for r in self.rows:
                if r["knob"] not in knobs:
                    continue
                t, e = r[who + "_wall_med"], r[who + "_rmse"]
                if t and e and e > 0:
                    pts.append((t, e, str(r["value"])))
            if not pts:
                continue
            all_e += [e for _t, e, _v in pts]
            path = os.path.join(pdir, name + ".dat")
            with open(path, "w") as f:
                for t, e, v in pts:
                    f.write("%.6f %.6f %s\n" % (t, e, v))
            first = next(r for r in self.rows if r["knob"] in knobs)
            if "%s" in title:
                t = title % (size_label if knobs == ("size",) else
                             "%dx%d" % (first["width"], first["height"]))
            else:
                t = title
            style = "lt %d lw 2 pt 7 ps 1.2" % lt if who == "sr" else "lt %d lw 1.5 dt 2 pt 6 ps 1.2" % lt
            plots.append("'%s' using 1:2 with linespoints %s title \"%s\"" % (path, style, t))
            if who == "sr":
                plots.append("'%s' using 1:2:3 with labels offset char 0.6,0.7 font ',8' "
                             "tc lt %d notitle" % (path, lt))
        if not plots:
            return None, "nothing to plot"
        ylo, yhi = min(all_e) / 1.5, max(all_e) * 1.5
        h = self.summary.get("machine", {})
        script = "\n".join([
            "set terminal %s" % term,
            "set output '%s'" % png,
            "set title \"What accuracy costs: error vs time (median wall time of the whole process, "
            "1 thread; %s, nproc %s)\\nsolid: scanray, dashed: POV-Ray 3.7 +WT1; "
            "labels: knob value\"" % (h.get("cpu", ""), h.get("nproc", "")),
            "set termoption noenhanced",
            "set logscale xy",
            "set xlabel 'wall time per render, seconds (log)'",
            "set ylabel 'RMSE vs converged reference, 8-bit levels (log)'",
            "set y2label 'PSNR'",
            "set yrange [%g:%g]" % (ylo, yhi),
            "set y2range [%g:%g]" % (ylo, yhi),
            "set logscale y2",
            "set y2tics (%s)" % ", ".join("'%d dB' %g" % (db, 255 / 10 ** (db / 20))
                                           for db in range(10, 100, 10)
                                           if ylo <= 255 / 10 ** (db / 20) <= yhi),
            "set ytics nomirror",
            "set grid xtics ytics mxtics mytics lc rgb '#dddddd'",
            "set key outside below maxrows 7 font ',9'",
            "plot " + ", \\\n     ".join(plots),
            "",
        ])
        gpath = os.path.join(pdir, "plot.gp")
        with open(gpath, "w") as f:
            f.write(script)
        p = run([gp, gpath])
        if p.returncode != 0 or not os.path.exists(png):
            return None, "gnuplot failed: " + p.stderr.strip()[-300:]
        return png, ""

    def cortex_m(self):
        """The bare-metal images: built and measured first, from the same tree as
        the host binary just copied (others may be editing src/)."""
        if self.cm_root:
            self.summary["cortex_m"] = cortex_m.run(self.cm_root, self.out, self.quick, log)
        else:
            self.summary["cortex_m"] = dict(skipped=self.cm_skip or "not requested")

    def run_all(self):
        self.summary["machine"] = dict(nproc=self.nproc, cpu=self.cpu, load_start=self.load_start)
        self.cortex_m()
        self.references()
        self.headline()
        self.sweep_grid()
        self.sweep_adaptive()
        self.sweep_blur()
        self.sweep_size()
        self.sweep_ai()
        self.sweep_math()
        self.sweep_threads()
        self.sweep_bvh()
        self.adaptive_headline()
        self.ttfl()
        self.imagemagick_crosscheck()
        self.reference_crosscheck()
        self.summary["machine"]["load_end"] = loadavg()
        self.summary["machine"]["other_cores"] = self.meter.other_cores()
        self.summary["elapsed_s"] = time.time() - self.t_start
        csv_path = self.write_csv()
        png, why = self.plot()
        self.summary["plot"] = png or ("not written: " + why)
        if not png:
            log("plot not written: " + why)
        import report  # noqa: E402 (tests/bench/report.py)
        md = report.write(self, os.path.join(self.report_dir, "REPORT.md"), png)
        self.sanity()
        self.check("plot written", png is not None or ("gnuplot not found" in why and self.quick
                                                        and os.environ.get("CI") != "true"), why)
        with open(os.path.join(self.out, "summary.json"), "w") as f:
            json.dump(dict(self.summary, refs=self.refs, checks=self.checks), f, indent=1,
                      default=str)
        log("wrote %s, %s%s" % (csv_path, md, ", " + png if png else ""))
        npass = sum(c["ok"] for c in self.checks)
        nfail = len(self.checks) - npass
        print("%d passed, %d failed" % (npass, nfail))
        return 1 if nfail else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-povray", action="store_true")
    ap.add_argument("--report-dir")
    ap.add_argument("--cortex-m", metavar="BUILD_ROOT",
                    help="run make PORT=cortex-m O=BUILD_ROOT size/size-features/cycles")
    ap.add_argument("--cortex-m-skip", metavar="WHY", help="why the Cortex-M section is skipped")
    ap.add_argument("scanray")
    ap.add_argument("psnr")
    ap.add_argument("outdir")
    args = ap.parse_args()
    return Bench(args).run_all()


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""cortex_m.py - the Cortex-M reading: flash, RAM and instructions per pixel
of the bare-metal images (port/cortex-m/README.md).

    python3 tests/bench/cortex_m.py [--quick] BUILD_ROOT OUTDIR

Runs `make PORT=cortex-m O=BUILD_ROOT size cycles size-features` (--quick: not
size-features) and writes what they print as OUTDIR/cortex_m.csv and .json;
a failing target is recorded there (check.py fails on it), not raised. The
SR_CM_* knobs come from the environment; make's own MAKEFLAGS are not passed.
"""
import csv
import json
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# image -> (name in `make cycles`, CPU, core)
IMAGES = {"scanray": ("fixed", "Cortex-M3 (mps2-an385)", "fixed point"),
          "scanray-m3-softfloat": ("softfloat", "Cortex-M3 (mps2-an385)", "float, soft-float"),
          "scanray-m4f": ("m4f", "Cortex-M4F (mps2-an386)", "float, FPv4-SP"),
          "scanray-compiled": ("compiled", "Cortex-M3 (mps2-an385)", "fixed point, no parser (compiled scene)")}
SIZE_COLS = ["flash", "data", "bss", "stack_hw", "stack", "ram", "block", "used", "worker"]
FIELDS = ["kind", "image", "cpu", "core", "compiled_out", "flash", "text", "data", "bss",
          "flash_delta", "stack_hw", "stack", "ram", "block", "used", "worker",
          "instructions_per_pixel", "pixels", "math_fixed"]


def image_name(path):
    return os.path.basename(path)[:-len(".elf")]


def parse(texts):
    """The rows of cortex_m.csv from the targets' output."""
    rows = {name: dict(kind="image", image=name, cpu=cpu, core=core)
            for name, (_c, cpu, core) in IMAGES.items()}
    for m in re.finditer(r"^(\S+\.elf)\s+((?:-?\d+\s+){8}-?\d+)\s*$", texts.get("size", ""), re.M):
        if image_name(m.group(1)) in rows:
            d = rows[image_name(m.group(1))]
            d.update(zip(SIZE_COLS, map(int, m.group(2).split())))
            d["text"] = d["flash"] - d["data"]
    by_cycles = {c: rows[name] for name, (c, _u, _o) in IMAGES.items()}
    for m in re.finditer(r"^([a-z0-9]+): timer=(.*)$", texts.get("cycles", ""), re.M):
        kv = dict(p.split("=", 1) for p in m.group(2).split() if "=" in p)
        if m.group(1) in by_cycles:
            by_cycles[m.group(1)].update({k: int(kv[k]) for k in
                                          ("instructions_per_pixel", "pixels", "math_fixed") if k in kv})
    out = list(rows.values())
    pat = r"^(\S+\.elf)\s+(\d+)\s+(\d+)\s+(\d+)\s+(\d+)\s+([-+]\d+)\s*$"
    for m in re.finditer(pat, texts.get("size-features", ""), re.M):
        f = re.match(r"scanray-no-(.+)$", image_name(m.group(1)))
        w = re.match(r"scanray-with-(.+)$", image_name(m.group(1)))
        # "with-": a table the board leaves out, put back (it grows the flash)
        what = ("SR_ENABLE_%s=1 (put back)" % w.group(1).upper()) if w else \
            "nothing" if not f else "all of the above" if f.group(1) == "all" \
            else "SR_ENABLE_%s=0" % f.group(1).upper()
        out.append(dict(zip(["text", "data", "bss", "flash", "flash_delta"], map(int, m.groups()[1:])),
                        kind="feature", image=image_name(m.group(1)), compiled_out=what))
    return out


def config(build):
    """Scene, size and compiler of the M3 image (from the flags port.mk keeps
    beside its objects), the compiler's and QEMU's versions."""
    text = ""
    for name in ("port.flags", "core.flags"):
        if os.path.exists(os.path.join(build, "m3", name)):
            with open(os.path.join(build, "m3", name)) as f:
                text += f.read() + "\n"
    cfg = {k: (re.findall(pat, text, re.M) or [None])[0] for k, pat in (
        ("width", r"-DSR_CM_WIDTH=(\d+)"), ("height", r"-DSR_CM_HEIGHT=(\d+)"),
        ("scene", r"(\S+\.pov)\s*$"), ("cc", r"^(\S+gcc)\b"), ("opt", r"\s(-O[0-9sgz]?)\s"))}
    for key, tool in (("cc", cfg["cc"] or "arm-none-eabi-gcc"),
                      ("qemu", os.environ.get("QEMU_SYSTEM_ARM", "qemu-system-arm"))):
        try:
            cfg[key] = subprocess.run([tool, "--version"], capture_output=True, text=True).stdout.partition("\n")[0]
        except OSError:
            cfg[key] = None
    return cfg


def main(argv):
    quick = "--quick" in argv
    args = [a for a in argv if a != "--quick"]
    if len(args) != 2:
        print("usage: cortex_m.py [--quick] BUILD_ROOT OUTDIR", file=sys.stderr)
        return 2
    build_root, out = os.path.abspath(args[0]), os.path.abspath(args[1])
    os.makedirs(os.path.join(out, "cortex-m"), exist_ok=True)
    env = {k: v for k, v in os.environ.items()
           if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "GNUMAKEFLAGS")}
    texts, targets = {}, {}
    for t in ["size", "cycles"] + ([] if quick else ["size-features"]):
        cmd = ["make", "--no-print-directory", "-j%d" % (os.cpu_count() or 1),
               "PORT=cortex-m", "O=" + build_root, t]
        print("bench: cortex-m: " + " ".join(cmd), flush=True)
        t0 = time.time()
        p = subprocess.run(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, errors="replace")
        texts[t] = p.stdout
        errors = [ln for ln in p.stdout.splitlines() if re.search(r"run failed|is not the fixed", ln)]
        if p.returncode != 0 and not errors:
            errors = [ln for ln in p.stdout.splitlines() if not re.match(r"^  [A-Z]+ ", ln)][-3:]
        targets[t] = dict(status=p.returncode, seconds=round(time.time() - t0, 1), errors=errors)
        with open(os.path.join(out, "cortex-m", t + ".log"), "w") as f:
            f.write("$ cd %s && %s\n%s(exit status %d)\n" % (ROOT, " ".join(cmd), p.stdout, p.returncode))
    with open(os.path.join(out, "cortex_m.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, FIELDS, restval="n/a")
        wr.writeheader()
        wr.writerows(parse(texts))
    with open(os.path.join(out, "cortex_m.json"), "w") as f:
        json.dump(dict(targets=targets, config=config(os.path.join(build_root, "cortex-m"))), f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

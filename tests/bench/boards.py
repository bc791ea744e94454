#!/usr/bin/env python3
"""boards.py - the board table: every bare-metal port's images, flash, RAM,
instructions per pixel and the frame time they give at the chip's clock.

    python3 tests/bench/boards.py BUILD_ROOT OUTDIR

Which ports: every port/NAME/port.mk that has both a `size:` and a `cycles:`
target (the convention of port/cortex-m and port/common/bm_*.sh), so a new
board joins the table by having them. For each it runs
`make PORT=NAME O=BUILD_ROOT size` and `... cycles` with the image size of
the table (SR_CM_W/SR_CM_H, SR_MB_*, SR_HF_* = 320x240: the knobs of the
ports that take one) and parses:
  size:   rows  `IMAGE.elf flash data bss stack_hw stack ram block used worker`
  cycles: lines `NAME: timer=... pixels=P math_fixed=M instructions_per_pixel=N
                 [image=ELF board=B cpu=C clock_hz=HZ]`
A cycles line finds its size row by image=, else by NAME = the image's name
(or scanray-NAME), else by order. A line without clock_hz= takes the clock
of CLOCKS below (its source is written in the table). Images whose name says
"compiled" are counted as "no parser" (SR_ENABLE_PARSER=0, a compiled scene).

Writes OUTDIR/boards.csv (one row per image) and boards.json (per port and
target: exit status, seconds, errors, or the tool that is missing); each
target's output in OUTDIR/boards/NAME-TARGET.log. A failing target is
recorded, not raised (check.py judges it).
"""
import csv
import glob
import json
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WIDTH, HEIGHT = 320, 240
# knobs of the ports that take an image size (others keep their own)
SIZE_KNOBS = {"SR_CM_W": WIDTH, "SR_CM_H": HEIGHT, "SR_MB_W": WIDTH, "SR_MB_H": HEIGHT,
              "SR_HF_W": WIDTH, "SR_HF_H": HEIGHT}
SIZE_COLS = ["flash", "data", "bss", "stack_hw", "stack", "ram", "block", "used", "worker"]
# (port, cycles name) or port -> (board, CPU, clock Hz, where the clock comes from), for images
# that do not report their chip. The MPS2 boards are FPGAs at 25 MHz; the clocks used are those
# of common parts with that core.
CLOCKS = {
    ("cortex-m", "fixed"): ("mps2-an385", "Cortex-M3", 72e6, "72 MHz: an STM32F103-class M3 (MPS2 FPGA: 25 MHz)"),
    ("cortex-m", "softfloat"): ("mps2-an385", "Cortex-M3", 72e6, "72 MHz: an STM32F103-class M3 (MPS2 FPGA: 25 MHz)"),
    ("cortex-m", "m4f"): ("mps2-an386", "Cortex-M4F", 168e6, "168 MHz: an STM32F407-class M4F (MPS2 FPGA: 25 MHz)"),
    "cortex-m": ("mps2-an385", "Cortex-M3", 72e6, "72 MHz: an STM32F103-class M3 (MPS2 FPGA: 25 MHz)"),
    "stm32vldiscovery": ("stm32vldiscovery", "Cortex-M3/STM32F100", 24e6, "24 MHz: the STM32F100's maximum"),
    "lm3s6965evb": ("lm3s6965evb", "Cortex-M3/LM3S6965", 50e6, "50 MHz: the LM3S6965's maximum"),
}
CYCLES_NAMES = {"fixed": "scanray", "softfloat": "scanray-m3-softfloat", "m4f": "scanray-m4f"}
# a tool a port's make may miss -> the Debian package that has it
PACKAGES = [(r"arm-none-eabi-", "gcc-arm-none-eabi"), (r"qemu-system-arm", "qemu-system-arm"),
            (r"riscv64-unknown-elf-", "gcc-riscv64-unknown-elf"), (r"qemu-system-riscv32", "qemu-system-misc"),
            (r"qemu-system-avr", "qemu-system-misc"), (r"avr-gcc", "gcc-avr"), (r"simavr", "simavr")]
FIELDS = ["port", "image", "board", "cpu", "math", "parser", "width", "height", "pixels", "flash", "data", "bss",
          "stack_hw", "stack", "ram", "block", "used", "worker", "instructions_per_pixel", "clock_hz",
          "clock_note", "frame_s_320x240"]


def ports():
    """Ports with both a size and a cycles target, sorted (cortex-m first)."""
    out = []
    for mk in sorted(glob.glob(os.path.join(ROOT, "port", "*", "port.mk"))):
        with open(mk, errors="replace") as f:
            text = f.read()
        if re.search(r"^size\s*:", text, re.M) and re.search(r"^cycles\s*:", text, re.M):
            out.append(os.path.basename(os.path.dirname(mk)))
    return sorted(out, key=lambda p: (p != "cortex-m", p))


def image_name(path):
    b = os.path.basename(path)
    return b[:-len(".elf")] if b.endswith(".elf") else b


def parse(port, size_text, cycles_text):
    """The rows of one port from its size table and cycles lines."""
    rows = []
    for m in re.finditer(r"^(\S+\.elf)\s+((?:-?\d+\s+){8}-?\d+)\s*$", size_text, re.M):
        d = dict(port=port, image=image_name(m.group(1)), path=m.group(1))
        d.update(zip(SIZE_COLS, map(int, m.group(2).split())))
        rows.append(d)
    lines = [(m.group(1), dict(p.split("=", 1) for p in m.group(2).split() if "=" in p))
             for m in re.finditer(r"^([A-Za-z0-9_.-]+): (timer=.*)$", cycles_text, re.M)]
    for i, (name, kv) in enumerate(lines):
        want = [image_name(kv["image"])] if "image" in kv else []
        want += [name, CYCLES_NAMES.get(name, ""), "scanray-" + name]
        hit = next((r for w in want for r in rows if r["image"] == w and "_cycles" not in r), None)
        # by order only for a port whose lines do not name their image (a line
        # naming an image without a size row, e.g. cortex-m's m0, is not a row)
        if hit is None and len(lines) == len(rows) and "image" not in kv:
            hit = rows[i]
        if hit is None:
            continue
        hit["_cycles"] = name
        for k in ("instructions_per_pixel", "pixels", "math_fixed", "clock_hz"):
            try:
                hit[k] = int(float(kv[k]))
            except (KeyError, ValueError):
                pass
        if kv.get("board", "?") != "?":
            hit["board"] = kv["board"]
        if kv.get("cpu", "?") != "?":
            hit["cpu"] = kv["cpu"]
    for r in rows:
        fb = CLOCKS.get((port, r.get("_cycles"))) or CLOCKS.get(port)
        if "clock_hz" in r:
            r["clock_note"] = "%g MHz: the %s's clock" % (r["clock_hz"] / 1e6,
                                                         r.get("cpu", "chip").rpartition("/")[2])
        elif fb:
            r["clock_hz"], r["clock_note"] = int(fb[2]), fb[3]
        if fb:
            r.setdefault("board", fb[0])
            r.setdefault("cpu", fb[1])
        r.setdefault("board", port)
        r["math"] = {1: "fixed", 0: "float"}.get(r.get("math_fixed"), "n/a")
        r["parser"] = "no (compiled scene)" if "compiled" in r["image"] else "yes"
        r["width"], r["height"] = WIDTH, HEIGHT
        if r.get("instructions_per_pixel") and r.get("clock_hz"):
            r["frame_s_320x240"] = round(r["instructions_per_pixel"] * WIDTH * HEIGHT / r["clock_hz"], 3)
        r.pop("_cycles", None)
        r.pop("math_fixed", None)
        r.pop("path", None)
    return rows


def missing_tool(text):
    """The Debian package of a tool the output says is missing, or None."""
    for ln in text.splitlines():
        if re.search(r"not found|No such file or directory", ln):
            for pat, pkg in PACKAGES:
                if re.search(pat, ln):
                    return pkg
    return None


def main(argv):
    if len(argv) != 2:
        print("usage: boards.py BUILD_ROOT OUTDIR", file=sys.stderr)
        return 2
    build_root, out = os.path.abspath(argv[0]), os.path.abspath(argv[1])
    os.makedirs(os.path.join(out, "boards"), exist_ok=True)
    env = {k: v for k, v in os.environ.items()
           if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "GNUMAKEFLAGS")}
    env.update({k: str(v) for k, v in SIZE_KNOBS.items()})
    rows, targets = [], {}
    for port in ports():
        texts = {}
        for t in ("size", "cycles"):
            cmd = ["make", "--no-print-directory", "-j%d" % (os.cpu_count() or 1),
                   "PORT=" + port, "O=" + build_root, t]
            print("bench: boards: " + " ".join(cmd), flush=True)
            t0 = time.time()
            p = subprocess.run(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, errors="replace")
            texts[t] = p.stdout
            errors = [ln for ln in p.stdout.splitlines() if re.search(r"run failed|is not the fixed", ln)]
            if p.returncode != 0 and not errors:
                errors = [ln for ln in p.stdout.splitlines() if not re.match(r"^  [A-Z]+ ", ln)][-3:]
            targets["%s %s" % (port, t)] = dict(port=port, target=t, status=p.returncode,
                                                seconds=round(time.time() - t0, 1), errors=errors,
                                                missing=missing_tool(p.stdout) if p.returncode else None)
            with open(os.path.join(out, "boards", "%s-%s.log" % (port, t)), "w") as f:
                f.write("$ cd %s && %s %s\n%s(exit status %d)\n" % (
                    ROOT, " ".join("%s=%s" % kv for kv in SIZE_KNOBS.items()), " ".join(cmd),
                    p.stdout, p.returncode))
        rows += parse(port, texts["size"], texts["cycles"])
    with open(os.path.join(out, "boards.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, FIELDS, restval="n/a", extrasaction="ignore")
        wr.writeheader()
        wr.writerows(rows)
    with open(os.path.join(out, "boards.json"), "w") as f:
        json.dump(dict(width=WIDTH, height=HEIGHT, ports=ports(), targets=targets), f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

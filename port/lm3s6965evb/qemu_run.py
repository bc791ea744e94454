#!/usr/bin/env python3
"""qemu_run.py [--screendump] MACHINE ELF DIR [QEMU ARGS...]

Boots one image on QEMU's lm3s6965evb with semihosting and its monitor on a
Unix socket, in DIR. The image's report (semihosting console) goes to
DIR/stderr.txt; it ends in "status=N" once the frame is on the panel, and
then the image idles. Then, through the monitor:
  --screendump   the panel's console -> DIR/panel.ppm (QEMU's PPM: the
                 SSD0323 model draws each pixel as a 4x4 block)
  always         the status LED's levels -> DIR/led.txt, one 0/1 a line,
                 from QEMU's pl061_set_output trace events of GPIO port F
and QEMU is told to quit. The trace names a GPIO port by its QOM path; the
board creates ports A..G in that order (hw/arm/stellaris.c), so port F is
the sixth pl061_luminary of `info qom-tree`.

Exit status: N from "status=N"; QEMU's own status if it ended first (an
image that faults reports and exits 3 through semihosting); 124 after
SR_LM_TIMEOUT seconds (default 600). Same arguments as port/cortex-m's
qemu.sh, so port/cortex-m's size.sh and cycles.sh run images with it.
"""
import os
import re
import socket
import subprocess
import sys
import time

LED_PORT_INDEX = 5      # A=0 .. F=5
LED_PIN = 0             # PF0


def monitor(sock_path, commands):
    """Run HMP commands; returns their outputs (escape sequences removed)."""
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.settimeout(60)
    s.connect(sock_path)

    def until_prompt():
        buf = b""
        while not buf.endswith(b"(qemu) "):
            chunk = s.recv(65536)
            if not chunk:
                break
            buf += chunk
        return re.sub(r"\x1b\[[0-9;]*[A-Za-z]", "", buf.decode("utf-8", "replace"))

    until_prompt()
    out = []
    for c in commands:
        s.sendall(c.encode() + b"\n")
        out.append(until_prompt())
    s.sendall(b"quit\n")
    try:
        s.recv(4096)
    except OSError:
        pass
    s.close()
    return out


def led_levels(trace_path, qom_tree):
    """The LED's levels, in order, from the GPIO trace."""
    gpios = sorted(int(m) for m in re.findall(r"/device\[(\d+)\] \(pl061_luminary\)", qom_tree))
    if len(gpios) <= LED_PORT_INDEX:
        return None
    port_f = "/machine/unattached/device[%d]" % gpios[LED_PORT_INDEX]
    levels = []
    pat = re.compile(r"pl061_set_output (\S+) setting output (\d+) to (\d+)")
    with open(trace_path, errors="replace") as f:
        for line in f:
            m = pat.search(line)
            if m and m.group(1) == port_f and int(m.group(2)) == LED_PIN:
                levels.append(m.group(3))
    return levels


def main(argv):
    shot = False
    if argv and argv[0] == "--screendump":
        shot = True
        argv = argv[1:]
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    machine, elf, d = argv[0], os.path.abspath(argv[1]), argv[2]
    extra = argv[3:]
    if machine != "lm3s6965evb":
        sys.stderr.write("qemu_run.py: unknown machine %s\n" % machine)
        return 2
    timeout = float(os.environ.get("SR_LM_TIMEOUT") or os.environ.get("SR_CM_TIMEOUT") or 600)
    os.makedirs(d, exist_ok=True)
    os.chdir(d)
    for f in ("stderr.txt", "panel.ppm", "led.txt", "gpio-trace.txt", "monitor.sock"):
        if os.path.exists(f):
            os.unlink(f)
    cmd = [os.environ.get("QEMU") or "qemu-system-arm", "-M", machine, "-display", "none",
           "-monitor", "unix:monitor.sock,server=on,wait=off", "-serial", "none",
           "-semihosting-config", "enable=on,target=native",
           "-trace", "enable=pl061_set_output,file=gpio-trace.txt"] + extra + ["-kernel", elf]
    err = open("stderr.txt", "wb")
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=err, stderr=err)
    deadline = time.monotonic() + timeout
    status = None
    while status is None:
        if p.poll() is not None:
            err.close()
            return p.returncode
        with open("stderr.txt", errors="replace") as f:
            m = re.search(r"^status=(\d+)$", f.read(), re.M)
        if m:
            status = int(m.group(1))
            break
        if time.monotonic() > deadline:
            p.kill()
            p.wait()
            return 124
        time.sleep(0.2)
    cmds = (["screendump panel.ppm"] if shot else []) + ["info qom-tree"]
    try:
        out = monitor("monitor.sock", cmds)
    except OSError as e:
        sys.stderr.write("qemu_run.py: monitor: %s\n" % e)
        p.kill()
        p.wait()
        return 125
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    err.close()
    levels = led_levels("gpio-trace.txt", out[-1])
    if levels is None:
        sys.stderr.write("qemu_run.py: no GPIO port F in info qom-tree\n")
        return 125
    with open("led.txt", "w") as f:
        f.write("".join(l + "\n" for l in levels))
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

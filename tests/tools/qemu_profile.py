#!/usr/bin/env python3
# tests/tools/qemu_profile.py [--px N] [--top K] [--machine M] [--cpu C] ELF
# - instructions per function of a bare-metal Arm image, under QEMU's
# `-d in_asm,exec,nochain` (every translation block's executions times its
# instructions, summed by the function its first instruction is in). The
# log is streamed through a FIFO, never written out (a 160x120 render logs
# ~1.5 GB). Includes parse and the timer calibration: the "per pixel"
# columns divide the whole run by N (default 19200 = 160x120).
# Each line: instructions/pixel, share, entries/pixel (calls, plus loop
# back-edges into a function's first block), instructions per entry, name.
import argparse, bisect, collections, os, re, subprocess, sys, tempfile, threading

ap = argparse.ArgumentParser()
ap.add_argument('elf')
ap.add_argument('--px', type=int, default=19200)
ap.add_argument('--top', type=int, default=40)
ap.add_argument('--machine', default='mps2-an385')
ap.add_argument('--cpu', default='cortex-m3')
ap.add_argument('--nm', default='arm-none-eabi-nm')
ap.add_argument('--qemu', default='qemu-system-arm')
a = ap.parse_args()
elf = os.path.abspath(a.elf)

syms = {}
for l in subprocess.run([a.nm, elf], capture_output=True, text=True).stdout.splitlines():
    p = l.split()
    if len(p) == 3 and p[1] in 'tTwW':
        syms[int(p[0], 16) & ~1] = p[2]
starts = sorted(syms)

tmp = tempfile.mkdtemp(prefix='scanray-prof.')
fifo = os.path.join(tmp, 'log')
os.mkfifo(fifo)
cmd = [a.qemu, '-M', a.machine, '-cpu', a.cpu, '-nographic', '-monitor', 'none',
       '-serial', 'none', '-semihosting-config', 'enable=on,target=native',
       '-d', 'in_asm,exec,nochain', '-D', fifo, '-kernel', elf]
proc = subprocess.Popen(cmd, cwd=tmp, stdin=subprocess.DEVNULL,
                        stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, 'stderr.txt'), 'w'))

ninsn = {}
tbc = collections.Counter()
cur = None
tre = re.compile(r'Trace \d+: \S+ \[[0-9a-f]+/([0-9a-f]+)/')
with open(fifo, errors='replace') as f:
    for line in f:
        c = line[0]
        if c == 'T':
            m = tre.match(line)
            if m:
                tbc[m.group(1)] += 1
        elif c == '0' and line.startswith('0x'):
            if cur is None:
                cur = '%08x' % int(line.split(':')[0], 16)
                ninsn[cur] = 0
            ninsn[cur] += 1
        else:
            cur = None
st = proc.wait()
ins = collections.Counter()
calls = collections.Counter()
for pcs, n in tbc.items():
    pc = int(pcs, 16)
    i = bisect.bisect_right(starts, pc) - 1
    s = syms[starts[i]] if i >= 0 else '?'
    ins[s] += n * ninsn.get(pcs, 1)
    if i >= 0 and starts[i] == pc:
        calls[s] += n
tot = sum(ins.values())
for s, c in ins.most_common(a.top):
    print(f'{c / a.px:9.1f} {100 * c / tot:5.1f}%  entries/px {calls[s] / a.px:7.2f}'
          f'  {c / max(calls[s], 1):8.1f}/entry  {s}')
print(f'{tot / a.px:9.1f} total (status {st})')
os.unlink(fifo)
sys.exit(0 if st == 0 else 1)

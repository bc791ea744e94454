#!/usr/bin/env python3
"""tests/cli/output_safety.py - process helpers for tests/cli/output_safety.sh.

    output_safety.py signal SIG OUT IGNORE CMD...
        run CMD with every signal at its default action (but IGNORE, a
        signal name or "-", set to ignored, as nohup does); wait until a
        temporary OUT.tmp.* exists, let it write a little, send SIG (a name
        such as USR1 or RTMIN+1), wait for the end; prints "RC" (the exit
        status, or -N when signal N ended it) or "notmp RC" when no
        temporary file appeared before CMD ended.
    output_safety.py tty RESULT [--stdout-tty] CMD...
        run CMD in a new session whose controlling terminal is a fresh
        pseudo-terminal (so /dev/tty opens it), stdin from /dev/null, stdout
        inherited (or the terminal with --stdout-tty); writes "RC BYTES" to
        RESULT, BYTES being what reached the terminal.
"""
import glob
import os
import select
import signal
import subprocess
import sys
import threading
import time


def sig_number(name):
    if name.startswith("RTMIN+"):
        return signal.SIGRTMIN + int(name[6:])
    return getattr(signal, "SIG" + name)


def defaults(ignore):
    def reset():
        for s in range(1, signal.NSIG):
            if s in (signal.SIGKILL, signal.SIGSTOP):
                continue
            try:
                signal.signal(s, signal.SIG_DFL)
            except (OSError, ValueError):
                pass
        if ignore is not None:
            signal.signal(ignore, signal.SIG_IGN)
    return reset


def cmd_signal(sig, out, ignore, cmd):
    ign = None if ignore == "-" else sig_number(ignore)
    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, preexec_fn=defaults(ign),
                         restore_signals=False)
    deadline = time.time() + 60
    while not glob.glob(glob.escape(out) + ".tmp.*"):
        if p.poll() is not None or time.time() > deadline:
            if p.poll() is None:
                p.kill()
            return "notmp %d" % p.wait()
        time.sleep(0.01)
    time.sleep(0.15)                 # some rows are in the temporary by now
    p.send_signal(sig_number(sig))
    try:
        return "%d" % p.wait(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        return "hang %d" % p.wait()


def cmd_tty(result, cmd):
    import fcntl
    import pty
    import termios
    stdout_tty = False
    if cmd and cmd[0] == "--stdout-tty":
        stdout_tty = True
        cmd = cmd[1:]
    master, slave = pty.openpty()

    def child():
        os.setsid()
        fcntl.ioctl(slave, termios.TIOCSCTTY, 0)
        os.close(slave)              # the terminal stays reachable as /dev/tty

    p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=slave if stdout_tty else None,
                         preexec_fn=child, pass_fds=(slave,))  # noqa: PLW1509
    os.close(slave)
    got = [0]

    def drain():                     # so a program writing to the tty never blocks
        while True:
            try:
                r, _, _ = select.select([master], [], [], 0.2)
                if not r:
                    if p.poll() is not None:
                        return
                    continue
                chunk = os.read(master, 65536)
            except OSError:          # EIO once the last slave fd is closed
                return
            if not chunk:
                return
            got[0] += len(chunk)

    t = threading.Thread(target=drain)
    t.start()
    rc = p.wait()
    t.join(10)
    os.close(master)
    with open(result, "w") as f:
        f.write("%d %d\n" % (rc, got[0]))
    return None


def main(argv):
    if len(argv) >= 5 and argv[1] == "signal":
        print(cmd_signal(argv[2], argv[3], argv[4], argv[5:]))
        return 0
    if len(argv) >= 4 and argv[1] == "tty":
        cmd_tty(argv[2], argv[3:])
        return 0
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))

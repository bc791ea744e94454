#!/bin/sh
# port/common/bm_qemu.sh ELF DIR [QEMU ARGS...] - run one bare-metal image
# under QEMU with semihosting, in DIR (where it writes scanray.ppm); its
# stderr (the name=value report) goes to DIR/stderr.txt. Exit status: the
# image's (semihosting SYS_EXIT_EXTENDED), or 124 after SR_BM_TIMEOUT s.
# SR_BM_QEMU: the QEMU binary and machine, e.g. "qemu-system-arm -M microbit"
# or "qemu-system-riscv32 -M sifive_e" (split on spaces).
set -u
elf=$1 dir=$2
shift 2
[ -n "${SR_BM_QEMU:-}" ] || { echo "bm_qemu.sh: SR_BM_QEMU is not set" >&2; exit 2; }
case $elf in /*) ;; *) elf=$PWD/$elf ;; esac
mkdir -p "$dir" && cd "$dir" || exit 2
rm -f scanray.ppm stderr.txt
# shellcheck disable=SC2086
timeout "${SR_BM_TIMEOUT:-600}" $SR_BM_QEMU -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native "$@" -kernel "$elf" 2>stderr.txt </dev/null

#!/bin/sh
# port/cortex-m/qemu.sh MACHINE ELF DIR [QEMU ARGS...] - run one image under
# QEMU with semihosting, in DIR (where it writes scanray.ppm); its stderr
# (the name=value report) goes to DIR/stderr.txt. Exit status: the image's,
# or 124 when SR_CM_TIMEOUT seconds pass.
#   MACHINE: mps2-an385 (Cortex-M3) or mps2-an386 (Cortex-M4F)
set -u
machine=$1 elf=$2 dir=$3
shift 3
case $machine in
    mps2-an385) cpu=cortex-m3 ;;
    mps2-an386) cpu=cortex-m4 ;;
    *) echo "qemu.sh: unknown machine $machine" >&2; exit 2 ;;
esac
case $elf in /*) ;; *) elf=$PWD/$elf ;; esac
mkdir -p "$dir" && cd "$dir" || exit 2
rm -f scanray.ppm stderr.txt
timeout "${SR_CM_TIMEOUT:-600}" "${QEMU:-qemu-system-arm}" -M "$machine" -cpu "$cpu" \
    -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native "$@" -kernel "$elf" 2>stderr.txt </dev/null

#!/bin/sh
# port/stm32vldiscovery/qemu.sh MACHINE ELF DIR [QEMU ARGS...] - run one image
# on QEMU's stm32vldiscovery with semihosting, in DIR (where it writes
# scanray.ppm); its stderr (the name=value report) goes to DIR/stderr.txt.
# Exit status: the image's, or 124 when SR_CM_TIMEOUT seconds pass. The
# arguments are port/cortex-m/qemu.sh's, so port/cortex-m's size.sh runs it
# (SR_CM_RUNNER); MACHINE must be stm32vldiscovery.
set -u
machine=$1 elf=$2 dir=$3
shift 3
[ "$machine" = stm32vldiscovery ] || { echo "qemu.sh: this port runs on stm32vldiscovery, not $machine" >&2; exit 2; }
case $elf in /*) ;; *) elf=$PWD/$elf ;; esac
mkdir -p "$dir" && cd "$dir" || exit 2
rm -f scanray.ppm stderr.txt
timeout "${SR_CM_TIMEOUT:-600}" "${QEMU:-qemu-system-arm}" -M stm32vldiscovery \
    -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native "$@" -kernel "$elf" 2>stderr.txt </dev/null

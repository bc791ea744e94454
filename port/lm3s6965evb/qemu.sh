#!/bin/sh
# port/lm3s6965evb/qemu.sh [--screendump] MACHINE ELF DIR [QEMU ARGS...] -
# run one image on QEMU's lm3s6965evb in DIR (qemu_run.py says what it
# captures); port/cortex-m's size.sh and cycles.sh call it as SR_CM_RUNNER.
exec "${PYTHON:-python3}" "$(dirname "$0")/qemu_run.py" "$@"

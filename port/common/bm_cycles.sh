#!/bin/sh
# port/common/bm_cycles.sh ELF... - instructions per pixel of sr_render for
# each bare-metal image, under QEMU with -icount shift=0 (one instruction =
# 1 ns of virtual time).
#
# Each image times sr_render with its own counter (SysTick on a Cortex-M,
# minstret on RISC-V) and measures the counter against a loop of a known
# number of instructions (calib_insns took calib_ticks ticks), so
#   instructions = render_ticks * calib_insns / calib_ticks.
# QEMU counts every instruction as one cycle: a real core spends more on
# loads, taken branches, multiplies and divides, so these are instruction
# counts, a lower bound on cycles.
#
# One line per image, for tests/bench/boards.py:
#   NAME: timer=... render_ticks=... insns_per_tick=... pixels=... math_fixed=...
#         instructions_per_pixel=N image=ELF board=B cpu=C clock_hz=HZ
# Environment: as bm_lib.sh, plus SR_BM_BOARD, SR_BM_CPU and SR_BM_CLOCK_HZ
# (the real chip's clock, for the frame-time estimate).
set -u
. "$(dirname "$0")/bm_lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-bm.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
status=0

for elf; do
    name=$(basename "$elf" .elf)
    sr_bm_run "$elf" "$tmp/$name" -icount shift=0
    st=$?
    r=$tmp/$name/stderr.txt
    if [ $st -ne 0 ]; then
        echo "$elf: run failed (status $st): $(grep -v = "$r" | head -n 2)" >&2
        status=1
        continue
    fi
    ipp=$(awk -v t="$(sr_bm_kv "$r" render_ticks)" -v ci="$(sr_bm_kv "$r" calib_insns)" \
              -v ct="$(sr_bm_kv "$r" calib_ticks)" -v px="$(sr_bm_kv "$r" pixels)" \
              'BEGIN { if (ct > 0 && px > 0) printf "%.0f", t * ci / ct / px; else print "n/a" }')
    [ "$ipp" = n/a ] && status=1
    echo "$name: timer=$(sr_bm_kv "$r" timer) render_ticks=$(sr_bm_kv "$r" render_ticks)" \
         "insns_per_tick=$(awk -v ci="$(sr_bm_kv "$r" calib_insns)" -v ct="$(sr_bm_kv "$r" calib_ticks)" 'BEGIN { if (ct > 0) printf "%g", ci / ct; else print "n/a" }')" \
         "pixels=$(sr_bm_kv "$r" pixels) math_fixed=$(sr_bm_kv "$r" math_fixed) instructions_per_pixel=$ipp" \
         "image=$elf board=${SR_BM_BOARD:-?} cpu=${SR_BM_CPU:-?} clock_hz=${SR_BM_CLOCK_HZ:-?}"
done
exit $status

#!/bin/sh
# port/cortex-m/cycles.sh FIXED_ELF SOFTFLOAT_ELF [M4F_ELF [M0_ELF]] - instructions
# per pixel of sr_render, under QEMU with -icount shift=0; with SR_CM_COMPILED
# set (the image without the parser, loading the compiled scene), that image
# too, as "compiled:". Each line names its image (image=ELF).
#
# QEMU models no DWT cycle counter (its registers read as zero), so the
# images time sr_render with SysTick on the processor clock. With -icount
# shift=0 every instruction advances virtual time by 1 ns and SysTick runs
# at the board's 25 MHz of it; each image measures that ratio itself
# (calib_insns instructions took calib_ticks ticks: 40 instructions a tick),
# so  instructions = render_ticks * calib_insns / calib_ticks.
# QEMU's icount is one instruction = one "cycle": a real Cortex-M3 spends
# more cycles (loads, branches, divides take 2-12), so these are instruction
# counts, a lower bound on real cycles.
set -u
. "$(dirname "$0")/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-cm.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
out= status=0

# per_pixel NAME ELF - sets $cpp
per_pixel() {
    cpp=
    sr_cm_run "$(sr_cm_machine "$2")" "$2" "$tmp/$1" -icount shift=0
    st=$?
    r=$tmp/$1/stderr.txt
    if [ $st -ne 0 ]; then
        echo "$2: run failed (status $st): $(grep -v = "$r" | head -n 2)" >&2
        status=1
        return
    fi
    cpp=$(awk -v t="$(sr_cm_kv "$r" render_ticks)" -v ci="$(sr_cm_kv "$r" calib_insns)" \
              -v ct="$(sr_cm_kv "$r" calib_ticks)" -v px="$(sr_cm_kv "$r" pixels)" \
              'BEGIN { printf "%.0f", t * ci / ct / px }')
    echo "$1: timer=$(sr_cm_kv "$r" timer) render_ticks=$(sr_cm_kv "$r" render_ticks)" \
         "insns_per_tick=$(awk -v ci="$(sr_cm_kv "$r" calib_insns)" -v ct="$(sr_cm_kv "$r" calib_ticks)" 'BEGIN { printf "%g", ci / ct }')" \
         "pixels=$(sr_cm_kv "$r" pixels) math_fixed=$(sr_cm_kv "$r" math_fixed) instructions_per_pixel=$cpp" \
         "image=$2"
    if [ "$1" = fixed ] && [ "$(sr_cm_kv "$r" math_fixed)" != 1 ]; then
        echo "$2 is not the fixed-point build (src/real_fixed.c missing?)" >&2
        cpp=n/a
        status=1
    fi
}

per_pixel fixed "$1"; out="cycles_per_pixel_fixed=$cpp"
if [ $# -ge 2 ]; then per_pixel softfloat "$2"; out="$out cycles_per_pixel_softfloat=$cpp"; fi
if [ $# -ge 3 ]; then per_pixel m4f "$3"; out="$out cycles_per_pixel_m4f=$cpp"; fi
# the Cortex-M0 (ARMv6-M) build of the fixed core, on the M3 model
if [ $# -ge 4 ]; then per_pixel m0 "$4"; out="$out cycles_per_pixel_m0_fixed=$cpp"; fi
# the M3 fixed image without the parser: the same render code as FIXED_ELF
if [ -n "${SR_CM_COMPILED:-}" ]; then
    per_pixel compiled "$SR_CM_COMPILED"; out="$out cycles_per_pixel_compiled=$cpp"
fi
# the same trimmed to the scene's features (scanray --compile --features)
if [ -n "${SR_CM_COMPILED_TRIMMED:-}" ]; then
    per_pixel compiled-trimmed "$SR_CM_COMPILED_TRIMMED"; out="$out cycles_per_pixel_compiled_trimmed=$cpp"
fi
echo "$out"
exit $status

#!/bin/sh
# port/common/bm_check.sh BOARD HOST_CLI SR_PSNR FIXED_ELF [FAULT_ELF [OVERFLOW_ELF]] - a
# bare-metal board's `make check`:
#   the image has no undefined symbols and links no soft-float helpers
#   (it is the fixed-point core);
#   it runs under QEMU, exits 0 and writes scanray.ppm with the P6 header of
#   SR_BM_W x SR_BM_H, equal byte for byte to `scanray --math fixed`;
#   its stack high-water mark stays under the reserved stack;
#   FAULT_ELF (faults on purpose) reports the fault and exits 3;
#   OVERFLOW_ELF (FIXED_ELF with too small a stack) says the stack
#   overflowed and exits 3 (not a hang, not a wrong image).
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Without the QEMU of SR_BM_QEMU: a failure when CI=true, else skipped with
# a message naming the Debian package SR_BM_QEMU_PKG.
# Environment: SR_BM_W, SR_BM_H, SR_BM_SCENE, SR_BM_QEMU_PKG, and bm_lib.sh's.
set -u
. "$(dirname "$0")/bm_lib.sh"
board=$1 cli=$2 psnr=$3 elf=$4 fault=${5:-} overflow=${6:-}
W=${SR_BM_W:-320} H=${SR_BM_H:-240} scene=${SR_BM_SCENE:-scenes/soft_2x2.pov}
pass=0 fail=0
ok()  { echo "$board: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "$board: FAIL: $*"; fail=$((fail + 1)); }
# no QEMU: a failure under CI, else skipped with the package to install
qemu=${SR_BM_QEMU%% *}
if ! command -v "$qemu" >/dev/null 2>&1; then
    if [ "${CI:-}" = true ]; then
        bad "$qemu not found: install the Debian package ${SR_BM_QEMU_PKG:-qemu-system}"
        echo "$pass passed, $fail failed"
        exit 1
    fi
    echo "$board: SKIPPED: $qemu not found: install the Debian package ${SR_BM_QEMU_PKG:-qemu-system}"
    exit 0
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-bm.XXXXXX") || exit 2

u=$("${NM:-nm}" -u "$elf")
if [ -z "$u" ]; then ok "nm -u $elf is empty"
else bad "$elf has undefined symbols: $(echo $u)"; fi
# soft-float helpers: ARM EABI names and the generic libgcc ones
fp=$("${NM:-nm}" "$elf" | awk '{print $NF}' |
     grep -E '^(__aeabi_(f|d|[iu]2[fd]|l2[fd]|ul2[fd])|__(add|sub|mul|div)[sd]f3|__(fix|float)(uns)?[sd][if]|__(eq|ne|lt|le|gt|ge|un)[sd]f2|__extendsfdf2|__truncdfsf2)' |
     tr '\n' ' ')
if [ -z "$fp" ]; then ok "$elf links no soft-float helpers"
else bad "$elf (fixed point) links soft-float helpers: $fp"; fi

if ! "$cli" --math fixed -W "$W" -H "$H" -q -o "$tmp/ref-fixed.ppm" "$scene" 2>"$tmp/ref.err"; then
    bad "host CLI --math fixed render failed: $(cat "$tmp/ref.err")"
fi

sr_bm_run "$elf" "$tmp/run"
st=$?
r=$tmp/run/stderr.txt
hdr=$(printf 'P6\n%d %d\n255' "$W" "$H")
if [ $st -eq 124 ]; then
    bad "QEMU timed out after ${SR_BM_TIMEOUT:-600}s"
elif [ $st -ne 0 ]; then
    bad "exit status $st: $(grep -v = "$r" | head -n 3)"
elif [ "$(head -c $((${#hdr} + 1)) "$tmp/run/scanray.ppm" 2>/dev/null)" != "$hdr" ]; then
    bad "scanray.ppm missing or without the P6 ${W}x$H header"
else
    ok "runs under $SR_BM_QEMU, exit 0, scanray.ppm written (${W}x$H)"
    if cmp -s "$tmp/ref-fixed.ppm" "$tmp/run/scanray.ppm"; then
        ok "the image equals host --math fixed byte for byte (${W}x$H, $(basename "$scene"))"
    else
        bad "the image differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/run/scanray.ppm" 2>&1)"
    fi
    if [ "$(sr_bm_kv "$r" math_fixed)" = 1 ]; then ok "the image reports math_fixed=1"
    else bad "the image reports math_fixed=$(sr_bm_kv "$r" math_fixed), want 1"; fi
    hw=$(sr_bm_kv "$r" stack_high_water) sz=$(sr_bm_kv "$r" stack_size)
    if [ -n "$hw" ] && [ -n "$sz" ] && [ "$hw" -lt "$sz" ]; then
        ok "stack high-water $hw < reserved $sz"
    else bad "stack high-water '$hw' not under the reserved '$sz'"; fi
fi

if [ -n "$fault" ]; then
    sr_bm_run "$fault" "$tmp/fault"
    st=$?
    if [ $st -eq 3 ] && grep -q '^scanray: fault: ' "$tmp/fault/stderr.txt"; then
        ok "a fault reports through semihosting and exits 3: $(head -n 1 "$tmp/fault/stderr.txt")"
    else
        bad "fault image: status $st (want 3), stderr: $(head -n 2 "$tmp/fault/stderr.txt")"
    fi
fi

if [ -n "$overflow" ]; then
    sr_bm_run "$overflow" "$tmp/overflow"
    st=$?
    if [ $st -eq 3 ] && grep -q 'the stack overflowed' "$tmp/overflow/stderr.txt"; then
        ok "too small a stack ($(sr_bm_sections "$overflow" | awk '{print $4}') bytes) is reported and exits 3: $(grep -v = "$tmp/overflow/stderr.txt" | tr '\n' ' ')"
    else
        bad "overflow image: status $st (want 3 and 'the stack overflowed'), stderr: $(grep -v = "$tmp/overflow/stderr.txt" | head -n 2)"
    fi
fi

# figures (not tests)
if [ -f "$r" ]; then
    set -- $(sr_bm_sections "$elf")
    echo "$board: flash=$(($1 + $2)) (text=$1 data=$2) ram=$(($2 + $3 + $(sr_bm_kv "$r" stack_high_water || echo 0)))" \
         "(bss=$3 stack_high_water=$(sr_bm_kv "$r" stack_high_water) of $4) memory_used=$(sr_bm_kv "$r" memory_used)" \
         "sizeof_sr_worker=$(sr_bm_kv "$r" sizeof_sr_worker)"
fi

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "$board: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

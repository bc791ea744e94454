#!/bin/sh
# port/stm32vldiscovery/check.sh ELF HOST_CLI SR_PSNR [SMALL_BLOCK_ELF]
#
# Runs the image on QEMU's stm32vldiscovery (in a temporary directory) and
# checks:
#   no undefined symbols and no soft-float helpers in the image;
#   it exits 0 and writes scanray.ppm with the P6 WxH header;
#   scanray.ppm equals the host CLI's `--math fixed` render byte for byte;
#   data + bss + the stack's high-water mark fit the board's 8 KB (8192
#   bytes) and the stack kept some of its reserve (the meter saw paint);
#   the image built with a block too small for the scene exits 1 with
#   SR_ERR_NOMEM's message, naming the bytes given and at least the bytes
#   needed (more than given, at most what the real image's memory_used says).
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Environment (from port.mk): QEMU, SR_CM_TIMEOUT, NM, SIZE, SR_VL_W,
# SR_VL_H, SR_VL_SCENE.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../cortex-m/lib.sh"
elf=$1 cli=$2 psnr=$3 small=${4:-}
W=${SR_VL_W:-320} H=${SR_VL_H:-240} scene=${SR_VL_SCENE:-scenes/soft_2x2.pov}
ram_size=8192
pass=0 fail=0
ok()  { echo "stm32vldiscovery: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "stm32vldiscovery: FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-vl.XXXXXX") || exit 2

u=$("${NM:-arm-none-eabi-nm}" -u "$elf")
if [ -z "$u" ]; then ok "nm -u $elf is empty"
else bad "$elf has undefined symbols: $(echo $u)"; fi
fp=$("${NM:-arm-none-eabi-nm}" "$elf" | awk '{print $NF}' | grep -E '^__aeabi_(f|d|[iu]2[fd]|l2[fd]|ul2[fd])' | tr '\n' ' ')
if [ -z "$fp" ]; then ok "$elf links no soft-float helpers"
else bad "$elf (fixed point) links soft-float helpers: $fp"; fi

"$here/qemu.sh" stm32vldiscovery "$elf" "$tmp/run"
st=$?
r=$tmp/run/stderr.txt
ran=0
if [ $st -eq 124 ]; then
    bad "QEMU timed out after ${SR_CM_TIMEOUT:-600}s"
elif [ $st -ne 0 ]; then
    bad "exit status $st: $(grep -v = "$r" | head -n 3)"
else
    hdr=$(printf 'P6\n%d %d\n255' "$W" "$H")
    if [ "$(head -c $((${#hdr} + 1)) "$tmp/run/scanray.ppm" 2>/dev/null)" != "$hdr" ]; then
        bad "scanray.ppm missing or without the P6 ${W}x$H header"
    else
        ok "runs on stm32vldiscovery, exit 0, scanray.ppm written"
        ran=1
    fi
fi

if [ $ran -eq 1 ]; then
    if ! "$cli" --math fixed -W "$W" -H "$H" -q -o "$tmp/ref-fixed.ppm" "$scene" 2>"$tmp/ref.err"; then
        bad "the host CLI cannot render --math fixed: $(cat "$tmp/ref.err")"
    elif cmp -s "$tmp/ref-fixed.ppm" "$tmp/run/scanray.ppm"; then
        ok "${W}x$H image equals host --math fixed byte for byte"
    else
        bad "image differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/run/scanray.ppm" 2>&1)"
    fi
    set -- $(sr_cm_sections "$elf")
    data=$2 bss=$3 stack=$4
    hw=$(sr_cm_kv "$r" stack_high_water)
    ram=$((data + bss + hw))
    if [ -n "$hw" ] && [ "$ram" -le $ram_size ]; then
        ok "ram = data $data + bss $bss + stack high-water $hw = $ram <= $ram_size bytes"
    else
        bad "ram = data $data + bss $bss + stack high-water ${hw:-?} = $ram > $ram_size bytes"
    fi
    if [ -n "$hw" ] && [ "$hw" -lt "$stack" ]; then
        ok "stack high-water $hw of the $stack reserved (memory_used=$(sr_cm_kv "$r" memory_used) of block_size=$(sr_cm_kv "$r" block_size))"
    else
        bad "the stack's paint is gone: high-water ${hw:-?} of $stack (raise SR_VL_STACK)"
    fi
fi

if [ -n "$small" ] && [ $ran -eq 1 ]; then
    "$here/qemu.sh" stm32vldiscovery "$small" "$tmp/small"
    st=$?
    msg=$(grep '^scanray: ' "$tmp/small/stderr.txt" | head -n 1)
    given=$(echo "$msg" | sed -n 's/.*: \([0-9]*\) bytes given, at least \([0-9]*\) needed.*/\1/p')
    need=$(echo "$msg" | sed -n 's/.*: \([0-9]*\) bytes given, at least \([0-9]*\) needed.*/\2/p')
    used=$(sr_cm_kv "$r" memory_used)
    if [ $st -eq 1 ] && [ -n "$need" ] && [ "$need" -gt "$given" ] && [ "$need" -le "$used" ] &&
       grep -q 'raise SR_VL_BLOCK' "$tmp/small/stderr.txt"; then
        ok "a $given-byte block fails cleanly: $msg"
    else
        bad "small-block image: status $st (want 1), message: ${msg:-none} (memory_used=$used)"
    fi
fi

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "stm32vldiscovery: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

#!/bin/sh
# port/lm3s6965evb/check.sh ELF BAD_SCENE_ELF HOST_CLI
#
# Boots the image on QEMU's lm3s6965evb, captures the OLED with the monitor's
# screendump once the image reports status=0, and checks:
#   - the capture decodes exactly (panel.py: 4x4 blocks of one grey n*17) and
#     equals `scanray --math fixed --format gray4` at the same size, pixel for
#     pixel, outside the image the panel is black
#   - every row was sent (rows_sent = H)
#   - the status LED (PF0, from QEMU's GPIO trace) went through exactly the
#     busy/done sequence main.c's rule gives for H rows: on at boot, the
#     heartbeat toggling every led_every rows, busy off, done on
#   - an image whose scene does not parse reports file:line:col, exits 1
#     and leaves the LED off after busy (error)
#   - no undefined symbols and no soft-float helpers in the image
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Environment (from port.mk): QEMU, SR_LM_TIMEOUT, PYTHON, NM, SIZE, SR_LM_W,
# SR_LM_H, SR_LM_SCENE.
set -u
here=$(cd "$(dirname "$0")" && pwd)
elf=$1 bad=$2 cli=$3
W=${SR_LM_W:-128} H=${SR_LM_H:-64} scene=${SR_LM_SCENE:-scenes/soft_2x2.pov}
py=${PYTHON:-python3}
pass=0 fail=0
ok()  { echo "lm3s6965evb: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "lm3s6965evb: FAIL: $*"; fail=$((fail + 1)); }
kv()  { sed -n "s/^$2=//p" "$1" | head -n 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-lm3s.XXXXXX") || exit 2

if ! command -v "${QEMU:-qemu-system-arm}" >/dev/null 2>&1; then
    echo "lm3s6965evb: FAIL: ${QEMU:-qemu-system-arm} not found (Debian package qemu-system-arm)"
    echo "0 passed, 1 failed"
    exit 1
fi

u=$("${NM:-arm-none-eabi-nm}" -u "$elf")
if [ -z "$u" ]; then ok "nm -u $elf is empty"; else bad "$elf has undefined symbols: $(echo $u)"; fi
fp=$("${NM:-arm-none-eabi-nm}" "$elf" | awk '{print $NF}' | grep -E '^__aeabi_(f|d|[iu]2[fd]|l2[fd]|ul2[fd])' | tr '\n' ' ')
if [ -z "$fp" ]; then ok "$elf (fixed point) links no soft-float helpers"
else bad "$elf (fixed point) links soft-float helpers: $fp"; fi

# the reference: the host's fixed-point render, converted as the board does
if ! "$cli" --math fixed --format gray4 -W "$W" -H "$H" -q -o "$tmp/ref.gray4" "$scene" 2>"$tmp/ref.err"; then
    bad "host CLI --math fixed --format gray4 failed: $(cat "$tmp/ref.err")"
fi

"$here/qemu.sh" --screendump lm3s6965evb "$elf" "$tmp/run"
st=$?
r=$tmp/run/stderr.txt
if [ $st -eq 124 ]; then
    bad "QEMU timed out after ${SR_LM_TIMEOUT:-600}s"
elif [ $st -ne 0 ]; then
    bad "the image ended with status $st: $(grep -v = "$r" | head -n 3)"
else
    ok "runs on lm3s6965evb, status=0 (frame on the panel)"
    res=$("$py" "$here/panel.py" decode "$tmp/run/panel.ppm" "$W" "$H" "$tmp/panel.gray4" 2>&1)
    case $res in
        ok*)
            ok "the screendump decodes exactly: 4x4 blocks of grey n*17, ${res#ok } levels"
            if cmp -s "$tmp/ref.gray4" "$tmp/panel.gray4"; then
                ok "the panel equals host --math fixed --format gray4 (${W}x$H) pixel for pixel"
            else
                bad "the panel differs from host --math fixed --format gray4: $(cmp "$tmp/ref.gray4" "$tmp/panel.gray4" 2>&1 | head -n 1)"
            fi
            if [ "${res#ok }" -ge 4 ]; then ok "the panel shows ${res#ok } grey levels (not blank)"
            else bad "the panel shows only ${res#ok } grey levels"; fi ;;
        *) bad "screendump: $res" ;;
    esac
    sent=$(kv "$r" rows_sent)
    if [ "$sent" = "$H" ]; then ok "rows_sent=$sent"; else bad "rows_sent=$sent, want $H"; fi

    # The LED sequence main.c's rule gives, as level changes from the reset
    # level 0 (the trace logs changes): busy on at boot; after row n,
    # on while (n / every) is even; busy off; done on.
    every=$(kv "$r" led_every)
    want=$(awk -v h="$H" -v e="${every:-0}" 'BEGIN {
        if (e < 1) exit; lv = 0
        n = split("1", seq); 
        for (i = 1; i <= h; i++) seq[++n] = (int(i / e) % 2 == 0) ? 1 : 0
        seq[++n] = 0; seq[++n] = 1
        for (i = 1; i <= n; i++) if (seq[i] != lv) { printf "%d ", seq[i]; lv = seq[i] }
    }')
    got=$(tr '\n' ' ' <"$tmp/run/led.txt" 2>/dev/null)
    if [ -n "$want" ] && [ "$got" = "$want" ]; then
        ok "LED PF0: busy, heartbeat every $every rows, done: $got"
    else
        bad "LED PF0 went $got, want $want (led_every=$every)"
    fi
fi

# error: a scene that does not parse
"$here/qemu.sh" lm3s6965evb "$bad" "$tmp/bad"
st=$?
msg=$(grep '^scanray: bad_scene.pov:[0-9]*:[0-9]*: ' "$tmp/bad/stderr.txt" | head -n 1)
if [ $st -eq 1 ] && [ -n "$msg" ]; then ok "a bad scene: status 1, $msg"
else bad "bad scene image: status $st (want 1), report: $(grep -v = "$tmp/bad/stderr.txt" | head -n 2)"; fi
got=$(tr '\n' ' ' <"$tmp/bad/led.txt" 2>/dev/null)
if [ "$got" = "1 0 " ]; then ok "LED PF0 on a bad scene: busy, then off (error): $got"
else bad "LED PF0 on a bad scene went '$got', want '1 0 ' (busy, then error)"; fi

# figures (not tests)
if [ -f "$r" ]; then
    set -- $("${SIZE:-arm-none-eabi-size}" -A "$elf" | awk '
        $1 == ".text" || $1 == ".ARM.exidx" { text += $2 }
        $1 == ".data" { data += $2 } $1 == ".bss" { bss += $2 } $1 == ".stack" { stack += $2 }
        END { printf "%d %d %d %d\n", text, data, bss, stack }')
    hw=$(kv "$r" stack_high_water)
    echo "lm3s6965evb: flash=$(($1 + $2)) (text=$1 data=$2) ram=$(($2 + $3 + ${hw:-0})) (data=$2 bss=$3" \
         "stack_high_water=${hw:-?} of $4) memory_used=$(kv "$r" memory_used) sizeof_sr_worker=$(kv "$r" sizeof_sr_worker)"
fi

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "lm3s6965evb: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

#!/bin/sh
# port/arduino-uno/check.sh BIG_ELF BIG_MCU HOST_CLI UNO_ELF UNO_MCU
#
# Runs BIG_ELF (the port built for BIG_MCU, an AVR with room for it) under
# simavr and checks:
#   the fixed-point core is the one used (math_fixed=1) and the image links
#   none of avr-libc's float routines (__addsf3, __mulsf3, __fixsfsi, ...);
#   (names with 'sf', libm's sqrt, sin, pow, ...);
#   it ends with status=0 and streamed W x H grey pixels over the UART;
#   those bytes equal `scanray --math fixed --format gray8` at W x H exactly;
#   data + bss + the stack's high-water mark fit BIG_MCU's RAM;
#   the scene's memory_used fits the block the ATmega328P image (UNO_ELF)
#   is built with.
# Then it says (a note, not a test) by how many bytes UNO_ELF is over the
# ATmega328P's flash and RAM: it does not fit the chip (README.md).
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Environment (from port.mk): SIMAVR, SR_UNO_TIMEOUT, SIZE, NM, SR_UNO_W,
# SR_UNO_H, SR_UNO_SCENE.
set -u
here=$(cd "$(dirname "$0")" && pwd)
big=$1 big_mcu=$2 cli=$3 uno=$4 uno_mcu=$5
W=${SR_UNO_W:-128} H=${SR_UNO_H:-64} scene=${SR_UNO_SCENE:-scenes/soft_2x2.pov}
pass=0 fail=0
ok()  { echo "arduino-uno: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "arduino-uno: FAIL: $*"; fail=$((fail + 1)); }
kv()  { sed -n "s/^$2=//p" "$1" | head -n 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-uno.XXXXXX") || exit 2

for t in "${SIMAVR:-simavr}" "${NM:-avr-nm}"; do
    if ! command -v "$t" >/dev/null 2>&1; then
        if [ "${CI:-}" = true ]; then bad "$t not found (Debian packages simavr, binutils-avr)"
        else echo "arduino-uno: SKIP: $t not found (apt-get install simavr gcc-avr avr-libc)"; echo "0 passed, 0 failed"; exit 0; fi
    fi
done

fp=$("${NM:-avr-nm}" "$big" | awk '{print $NF}' | grep -E '^__.*sf|^(sqrt|sin|cos|tan|pow|floor|ceil|exp|log|fabs|ldexp|frexp|modf|atan2?)$' | tr '\n' ' ')
if [ -z "$fp" ]; then ok "$big links no float routines"
else bad "$big (fixed point) links float routines: $fp"; fi

"$here/simavr.sh" "$big_mcu" "$big" "$tmp/run"
st=$?
u=$tmp/run/uart.txt
ran=0
if [ $st -eq 124 ]; then
    bad "simavr timed out after ${SR_UNO_TIMEOUT:-1200}s"
elif [ $st -ne 0 ]; then
    bad "$big on $big_mcu: exit status $st: $(grep -v '^px ' "$u" | grep -v = | head -n 3)"
elif [ "$(kv "$u" math_fixed)" != 1 ]; then
    bad "$big reports math_fixed=$(kv "$u" math_fixed), want 1"
else
    ok "runs on simavr -m $big_mcu: status=0, math_fixed=1"
    ran=1
fi

if [ $ran -eq 1 ]; then
    got=$(wc -c <"$tmp/run/scanray.hex")
    if [ "$got" -eq $((W * H * 2)) ] && [ "$(kv "$u" pixels)" = $((W * H)) ]; then
        ok "the UART carried ${W}x$H grey pixels ($((got / 2)) bytes, pixels=$(kv "$u" pixels))"
    else
        bad "the UART carried $((got / 2)) bytes and pixels=$(kv "$u" pixels), want $((W * H))"
    fi
    if ! "$cli" --math fixed --format gray8 -W "$W" -H "$H" -q -o "$tmp/ref.gray" "$scene" 2>"$tmp/ref.err"; then
        bad "the host CLI cannot render --format gray8: $(cat "$tmp/ref.err")"
    else
        od -An -v -tx1 "$tmp/ref.gray" | tr -d ' \n' >"$tmp/ref.hex"
        if cmp -s "$tmp/ref.hex" "$tmp/run/scanray.hex"; then
            ok "${W}x$H grey image equals host --math fixed --format gray8 byte for byte"
        else
            fold -w 2 "$tmp/run/scanray.hex" >"$tmp/got.l"
            fold -w 2 "$tmp/ref.hex" >"$tmp/ref.l"
            n=$(paste "$tmp/got.l" "$tmp/ref.l" | awk '$1 != $2' | wc -l)
            bad "the grey image differs from host --math fixed --format gray8 ($n of $((W * H)) pixels)"
        fi
    fi
    set -- $("$here/sections.sh" "$big")
    ram=$(($2 + $3 + $(kv "$u" stack_high_water)))
    set -- $("$here/sections.sh" --limits "$big_mcu")
    if [ "$ram" -le "$2" ]; then
        ok "data + bss + stack high-water = $ram <= the $big_mcu's $2 bytes (the stack never met .bss)"
    else
        bad "data + bss + stack high-water = $ram > the $big_mcu's $2 bytes: the stack ran into .bss"
    fi
    used=$(kv "$u" memory_used)
    blk=$(sed -n 's/.*-DSR_UNO_BLOCK_SIZE=\([0-9]*\).*/\1/p' "$(dirname "$uno")/uno/flags" 2>/dev/null)
    if [ -n "$used" ] && [ -n "$blk" ] && [ "$used" -le "$blk" ]; then
        ok "memory_used=$used fits the $uno_mcu image's block of $blk bytes"
    else
        bad "memory_used=${used:-?} does not fit the $uno_mcu image's block of ${blk:-?} bytes (raise SR_UNO_BLOCK)"
    fi
fi

# the note: the real chip's budget (size.sh prints the whole table)
if [ -f "$uno" ] && [ $ran -eq 1 ]; then
    set -- $("$here/sections.sh" "$uno")
    flash=$(($1 + $2)) ram=$(($2 + $3 + $(kv "$u" stack_high_water)))
    set -- $("$here/sections.sh" --limits "$uno_mcu")
    echo "arduino-uno: NOTE: $uno does not run on the $uno_mcu: flash $flash of $1 bytes ($((flash - $1)) over)," \
         "ram $ram of $2 bytes ($((ram - $2)) over, stack high-water measured on the $big_mcu)"
fi

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "arduino-uno: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

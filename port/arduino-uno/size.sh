#!/bin/sh
# port/arduino-uno/size.sh ELF:MCU:VARIANT:RUN_ELF:RUN_MCU... - flash and RAM of each image
# against its chip, port/cortex-m's table plus the chip's limits:
#
#   flash = text + data    (code, and the .data initialisers; on an AVR
#                           .data also holds every string and const table
#                           and the compiled scene: the core reads them
#                           through RAM pointers)
#   ram   = data + bss + stack high-water
#   over  = flash - chip flash, ram - chip ram (negative: bytes to spare)
#
# The stack high-water, block, used and worker come from running RUN_ELF
# under simavr on RUN_MCU (VARIANT: the build folder of ELF's flags; RUN_ELF is ELF itself when it fits; for the
# ATmega328P image it is the same program built for the ATmega1284P).
set -u
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-uno-size.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
kv() { sed -n "s/^$2=//p" "$1" | head -n 1; }
status=0
printf '%-36s %-11s %7s %5s %5s %8s %6s %6s %6s %6s %7s %7s %6s\n' \
    image chip flash data bss stack_hw ram block used worker flash_over ram_over run_on
for spec; do
    IFS=: read -r elf mcu variant run run_mcu <<EOF
$spec
EOF
    d=$tmp/$(echo "$run" | tr '/' '_')
    if [ ! -f "$d/uart.txt" ]; then
        if ! "$here/simavr.sh" "$run_mcu" "$run" "$d" >/dev/null 2>&1; then
            echo "$run: run on $run_mcu failed: $(grep -v '^px ' "$d/uart.txt" 2>/dev/null | grep -v = | head -n 2)"
            status=1
            continue
        fi
    fi
    u=$d/uart.txt
    set -- $("$here/sections.sh" "$elf")
    text=$1 data=$2 bss=$3
    set -- $("$here/sections.sh" --limits "$mcu")
    lim_flash=$1 lim_ram=$2
    hw=$(kv "$u" stack_high_water)
    flash=$((text + data)) ram=$((data + bss + hw))
    printf '%-36s %-11s %7d %5d %5d %8d %6d %6d %6d %6d %+7d %+7d %6s\n' "$elf" "$mcu" "$flash" "$data" "$bss" \
        "$hw" "$ram" "$(sed -n 's/.*-DSR_UNO_BLOCK_SIZE=\([0-9]*\).*/\1/p' "$(dirname "$elf")/$variant/flags")" \
        "$(kv "$u" memory_used)" "$(kv "$u" sizeof_sr_worker)" \
        $((flash - lim_flash)) $((ram - lim_ram)) "$run_mcu"
done
echo "(bytes; flash = text+data, ram = data+bss+stack_hw; bss holds the core's block of"
echo " 'block' bytes, of which sr_memory_used() = 'used'; 'worker' = sizeof(sr_worker), on the stack;"
echo " flash_over/ram_over: past the chip's flash/RAM, + = does not fit; stack_hw, used: measured"
echo " under simavr on 'run_on' (the 328P image is too large to run: its 1284P build runs instead))"
exit $status

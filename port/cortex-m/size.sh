#!/bin/sh
# port/cortex-m/size.sh [--static] ELF... - flash and RAM of each image.
#
#   flash = text + data    (code, rodata, the .data initialisers)
#   ram   = data + bss + stack high-water, measured by running the image
#           under QEMU (the reset code paints the stack; main reports how
#           deep it was overwritten); the reserved stack is shown beside it
# --static: no run; text/data/bss only, and each image's flash against the
# first one's (size-features: the full image first, then one per feature
# compiled out).
set -u
. "$(dirname "$0")/lib.sh"
static=0
[ "${1:-}" = --static ] && { static=1; shift; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-cm.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
status=0

if [ $static -eq 1 ]; then
    printf '%-50s %8s %6s %6s %8s %8s\n' image text data bss flash delta
    base=
    for elf; do
        set -- $(sr_cm_sections "$elf")
        flash=$(($1 + $2))
        [ -z "$base" ] && base=$flash
        printf '%-50s %8d %6d %6d %8d %+8d\n' "$elf" "$1" "$2" "$3" "$flash" $((flash - base))
    done
    exit 0
fi

printf '%-42s %7s %5s %6s %7s %6s %6s %6s %7s %6s\n' \
    image flash data bss stack_hw stack ram block used worker
for elf; do
    set -- $(sr_cm_sections "$elf")
    text=$1 data=$2 bss=$3 stack=$4
    name=$(basename "$elf" .elf)
    sr_cm_run "$(sr_cm_machine "$elf")" "$elf" "$tmp/$name"
    st=$?
    r=$tmp/$name/stderr.txt
    hw=$(sr_cm_kv "$r" stack_high_water)
    if [ $st -ne 0 ] || [ -z "$hw" ]; then
        echo "$elf: run failed (status $st): $(grep -v = "$r" | head -n 2)"
        status=1
        continue
    fi
    printf '%-42s %7d %5d %6d %7d %6d %6d %6d %7d %6d\n' "$elf" $((text + data)) "$data" "$bss" \
        "$hw" "$stack" $((data + bss + hw)) "$(sr_cm_kv "$r" block_size)" \
        "$(sr_cm_kv "$r" memory_used)" "$(sr_cm_kv "$r" sizeof_sr_worker)"
done
echo "(bytes; flash = text+data, ram = data+bss+stack_hw; bss holds the core's block of"
echo " 'block' bytes, of which sr_memory_used() = 'used'; 'worker' = sizeof(sr_worker), on the stack)"
exit $status

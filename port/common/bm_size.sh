#!/bin/sh
# port/common/bm_size.sh ELF... - flash and RAM of each bare-metal image,
# the same table as `make PORT=cortex-m size`:
#
#   flash = text + data    (code, rodata, the .data initialisers)
#   ram   = data + bss + stack high-water, measured by running the image
#           under QEMU (the reset code paints the stack; main reports how
#           deep it was overwritten); the reserved stack is shown beside it
# Environment: as bm_lib.sh.
set -u
. "$(dirname "$0")/bm_lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-bm.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
status=0

printf '%-42s %7s %5s %6s %7s %6s %6s %6s %7s %6s\n' \
    image flash data bss stack_hw stack ram block used worker
for elf; do
    set -- $(sr_bm_sections "$elf")
    text=$1 data=$2 bss=$3 stack=$4
    name=$(basename "$elf" .elf)
    sr_bm_run "$elf" "$tmp/$name"
    st=$?
    r=$tmp/$name/stderr.txt
    hw=$(sr_bm_kv "$r" stack_high_water)
    if [ $st -ne 0 ] || [ -z "$hw" ]; then
        echo "$elf: run failed (status $st): $(grep -v = "$r" | head -n 2)"
        status=1
        continue
    fi
    printf '%-42s %7d %5d %6d %7d %6d %6d %6d %7d %6d\n' "$elf" $((text + data)) "$data" "$bss" \
        "$hw" "$stack" $((data + bss + hw)) "$(sr_bm_kv "$r" block_size)" \
        "$(sr_bm_kv "$r" memory_used)" "$(sr_bm_kv "$r" sizeof_sr_worker)"
done
echo "(bytes; flash = text+data, ram = data+bss+stack_hw; bss holds the core's block of"
echo " 'block' bytes, of which sr_memory_used() = 'used'; 'worker' = sizeof(sr_worker), on the stack)"
exit $status

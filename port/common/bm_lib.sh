# port/common/bm_lib.sh - shell helpers of the bare-metal board scripts
# (bm_check.sh, bm_size.sh, bm_cycles.sh; sourced, not run).
# Environment: SR_BM_QEMU (the QEMU command and its machine options, e.g.
# "qemu-system-arm -M microbit"), SR_BM_TIMEOUT (seconds per run), SIZE, NM.

sr_bm_dir=$(cd "$(dirname "$0")" && pwd)

# sr_bm_run ELF DIR [QEMU ARGS] - run an image in DIR (where it writes
# scanray.ppm through semihosting), its stderr to DIR/stderr.txt; status in
# $?: the image's, or 124 after SR_BM_TIMEOUT seconds
sr_bm_run() {
    "$sr_bm_dir/bm_qemu.sh" "$@"
}

# sr_bm_kv FILE NAME - the value of a name=value line of a report
sr_bm_kv() {
    sed -n "s/^$2=//p" "$1" | head -n 1
}

# sr_bm_sections ELF - "text data bss stack" in bytes: text is everything
# loaded into flash besides .data, stack the reserved .stack region
sr_bm_sections() {
    "${SIZE:-size}" -A "$1" | awk '
        $1 == ".text" || $1 == ".ARM.exidx" || $1 == ".rodata" || $1 == ".srodata" { text += $2 }
        $1 == ".data"  { data += $2 }
        $1 == ".bss"   { bss += $2 }
        $1 == ".stack" { stack += $2 }
        END { printf "%d %d %d %d\n", text, data, bss, stack }'
}

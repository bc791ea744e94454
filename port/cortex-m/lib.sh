# port/cortex-m/lib.sh - shell helpers shared by check.sh, size.sh and
# cycles.sh (sourced, not run).

# sr_cm_dir: this script's directory, to find qemu.sh
sr_cm_dir=$(cd "$(dirname "$0")" && pwd)

# sr_cm_run MACHINE ELF DIR [QEMU ARGS] - run an image, status in $?
# (SR_CM_RUNNER: another board's runner with the same arguments)
sr_cm_run() {
    "${SR_CM_RUNNER:-$sr_cm_dir/qemu.sh}" "$@"
}

# sr_cm_kv FILE NAME - the value of a name=value line of a report
sr_cm_kv() {
    sed -n "s/^$2=//p" "$1" | head -n 1
}

# sr_cm_sections ELF - "text data bss stack" in bytes: text is everything
# loaded into flash besides .data (code, rodata, exidx), stack the reserved
# .stack region (not counted in bss)
sr_cm_sections() {
    "${SIZE:-arm-none-eabi-size}" -A "$1" | awk '
        $1 == ".text" || $1 == ".ARM.exidx" { text += $2 }
        $1 == ".data"  { data += $2 }
        $1 == ".bss"   { bss += $2 }
        $1 == ".stack" { stack += $2 }
        END { printf "%d %d %d %d\n", text, data, bss, stack }'
}

# sr_cm_machine ELF - the QEMU board an image is for
sr_cm_machine() {
    [ -n "${SR_CM_MACHINE:-}" ] && { echo "$SR_CM_MACHINE"; return; }
    case $1 in *m4f*) echo mps2-an386 ;; *) echo mps2-an385 ;; esac
}

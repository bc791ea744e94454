#!/bin/sh
# port/cortex-m/check.sh M3 M3_SOFTFLOAT M4F HOST_CLI SR_PSNR [FAULT_ELF [M0_ELF]]
# (and $SR_CM_COMPILED, the parser-less image loading the compiled scene;
# $SR_CM_COMPILED_TRIMMED, the same with only the scene's features;
# $SR_CM_COMPILED_REFUSE, one without area lights, which must refuse it)
#
# Runs the images under QEMU (in a temporary directory) and compares each
# scanray.ppm with the host CLI's render of the same scene:
#   M3 (fixed point)  byte for byte with `scanray --math fixed`
#   M3 compiled scene (SR_ENABLE_PARSER=0)  the same, and no parser linked
#   M3 soft-float, M4F (float)  within SR_CM_MAXDIFF levels of `scanray`
# plus: no undefined symbols in any image, no floating point in the fixed
# image, and a deliberate fault ends with a report and status 3.
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Environment (from port.mk): QEMU, SR_CM_TIMEOUT, NM, SIZE, SR_CM_W,
# SR_CM_H, SR_CM_SCENE, SR_CM_M3_KIND (fixed|float).
set -u
. "$(dirname "$0")/lib.sh"
m3=$1 soft=$2 m4f=$3 cli=$4 psnr=$5 fault=${6:-} m0=${7:-}
W=${SR_CM_W:-160} H=${SR_CM_H:-120} scene=${SR_CM_SCENE:-scenes/soft_2x2.pov}
maxdiff_ok=${SR_CM_MAXDIFF:-2}
pass=0 fail=0
ok()  { echo "cortex-m: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "cortex-m: FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-cm.XXXXXX") || exit 2

for elf in "$m3" "$soft" "$m4f"; do
    u=$("${NM:-arm-none-eabi-nm}" -u "$elf")
    if [ -z "$u" ]; then ok "nm -u $elf is empty"
    else bad "$elf has undefined symbols: $(echo $u)"; fi
done

if [ "${SR_CM_M3_KIND:-}" = fixed ]; then
    fp=$("${NM:-arm-none-eabi-nm}" "$m3" | awk '{print $NF}' | grep -E '^__aeabi_(f|d|[iu]2[fd]|l2[fd]|ul2[fd])' | tr '\n' ' ')
    if [ -z "$fp" ]; then ok "$m3 links no soft-float helpers"
    else bad "$m3 (fixed point) links soft-float helpers: $fp"; fi
fi

# run_image NAME ELF - runs it into $tmp/NAME, checks status and output
run_image() {
    sr_cm_run "$(sr_cm_machine "$2")" "$2" "$tmp/$1"
    st=$?
    if [ $st -eq 124 ]; then bad "$1: QEMU timed out after ${SR_CM_TIMEOUT:-600}s"; return 1; fi
    if [ $st -ne 0 ]; then
        bad "$1: exit status $st: $(grep -v = "$tmp/$1/stderr.txt" | head -n 3)"; return 1
    fi
    hdr=$(printf 'P6\n%d %d\n255' "$W" "$H")
    if [ "$(head -c $((${#hdr} + 1)) "$tmp/$1/scanray.ppm" 2>/dev/null)" != "$hdr" ]; then
        bad "$1: scanray.ppm missing or without the P6 ${W}x$H header"; return 1
    fi
    ok "$1 runs on $(sr_cm_machine "$2"), exit 0, scanray.ppm written"
}

# host references
"$cli" -W "$W" -H "$H" -q -o "$tmp/ref-float.ppm" "$scene" 2>"$tmp/ref-float.err" \
    || bad "host CLI float render failed: $(cat "$tmp/ref-float.err")"
have_fixed_ref=1
if ! "$cli" --math fixed -W "$W" -H "$H" -q -o "$tmp/ref-fixed.ppm" "$scene" 2>"$tmp/ref-fixed.err"; then
    have_fixed_ref=0
    bad "the host CLI cannot render --math fixed, so the M3 fixed image cannot be checked: $(cat "$tmp/ref-fixed.err")"
fi

# within NAME REF - maxdiff of $tmp/NAME/scanray.ppm against REF
within() {
    line=$("$psnr" "$2" "$tmp/$1/scanray.ppm" 2>&1)
    md=$(echo "$line" | sed -n 's/.*maxdiff=\([0-9]*\).*/\1/p')
    if [ -n "$md" ] && [ "$md" -le "$maxdiff_ok" ]; then ok "$1 vs host float: $line"
    else bad "$1 differs from the host float render by more than $maxdiff_ok levels: $line"; fi
}

if run_image m3 "$m3"; then
    if [ "${SR_CM_M3_KIND:-}" != fixed ]; then
        bad "m3: the image uses the float core (src/real_fixed.c missing), not the fixed-point core"
    elif [ $have_fixed_ref -eq 1 ]; then
        if cmp -s "$tmp/ref-fixed.ppm" "$tmp/m3/scanray.ppm"; then
            ok "m3 (fixed) equals host --math fixed byte for byte"
        else
            bad "m3 (fixed) differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/m3/scanray.ppm" 2>&1)"
        fi
    fi
fi
# the Cortex-M0 build of the fixed core (ARMv6-M: its own multiply and
# divide paths), byte for byte like the M3's
if [ -n "$m0" ] && run_image m0 "$m0" && [ $have_fixed_ref -eq 1 ]; then
    if cmp -s "$tmp/ref-fixed.ppm" "$tmp/m0/scanray.ppm"; then
        ok "m0 (fixed) equals host --math fixed byte for byte"
    else
        bad "m0 (fixed) differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/m0/scanray.ppm" 2>&1)"
    fi
fi
run_image m3-softfloat "$soft" && within m3-softfloat "$tmp/ref-float.ppm"

# the compiled-scene image: no parser in it, the same bytes as the text
compiled=${SR_CM_COMPILED:-}
if [ -n "$compiled" ]; then
    u=$("${NM:-arm-none-eabi-nm}" -u "$compiled")
    if [ -z "$u" ]; then ok "nm -u $compiled is empty"
    else bad "$compiled has undefined symbols: $(echo $u)"; fi
    p=$("${NM:-arm-none-eabi-nm}" "$compiled" | awk '{print $NF}' | grep -E '^sr_(parse_|lex_)' | head -n 3 | tr '\n' ' ')
    if [ -z "$p" ]; then ok "$compiled links no parser (no sr_parse_*, sr_lex_*)"
    else bad "$compiled links parser code: $p"; fi
    if run_image compiled "$compiled" && [ $have_fixed_ref -eq 1 ]; then
        if cmp -s "$tmp/ref-fixed.ppm" "$tmp/compiled/scanray.ppm"; then
            ok "compiled (fixed, blob) equals host --math fixed of the text byte for byte"
        else
            bad "compiled differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/compiled/scanray.ppm" 2>&1)"
        fi
    fi
fi
# the compiled image trimmed to the scene's features (scanray --compile
# --features): the same bytes; and one built without a feature the scene
# needs (area lights) refuses its blob with a clean error, exit 1
trimmed=${SR_CM_COMPILED_TRIMMED:-}
if [ -n "$trimmed" ] && run_image compiled-trimmed "$trimmed" && [ $have_fixed_ref -eq 1 ]; then
    if cmp -s "$tmp/ref-fixed.ppm" "$tmp/compiled-trimmed/scanray.ppm"; then
        ok "compiled-trimmed (the scene's features only) equals host --math fixed byte for byte"
    else
        bad "compiled-trimmed differs from host --math fixed: $("$psnr" "$tmp/ref-fixed.ppm" "$tmp/compiled-trimmed/scanray.ppm" 2>&1)"
    fi
fi
refuse=${SR_CM_COMPILED_REFUSE:-}
if [ -n "$refuse" ]; then
    sr_cm_run mps2-an385 "$refuse" "$tmp/refuse"
    st=$?
    if [ $st -eq 1 ] && grep -q 'compiled scene, offset [0-9][0-9]*: unsupported feature' "$tmp/refuse/stderr.txt" \
            && ! grep -q '^render_ticks=' "$tmp/refuse/stderr.txt"; then
        ok "a core without area lights refuses the area-light scene's blob: $(grep 'compiled scene' "$tmp/refuse/stderr.txt" | head -n 1)"
    else
        bad "$refuse: status $st (want 1, 'compiled scene, offset N: unsupported feature'): $(grep -v = "$tmp/refuse/stderr.txt" | head -n 2)"
    fi
fi
run_image m4f "$m4f" && within m4f "$tmp/ref-float.ppm"

if [ -n "$fault" ]; then
    sr_cm_run mps2-an385 "$fault" "$tmp/fault"
    st=$?
    if [ $st -eq 3 ] && grep -q '^scanray: fault: exception 3 pc=' "$tmp/fault/stderr.txt"; then
        ok "a fault reports through semihosting and exits 3: $(head -n 1 "$tmp/fault/stderr.txt")"
    else
        bad "fault image: status $st (want 3), stderr: $(head -n 2 "$tmp/fault/stderr.txt")"
    fi
fi

# figures (not tests)
for n in m3 m3-softfloat m4f compiled compiled-trimmed; do
    r=$tmp/$n/stderr.txt
    [ -f "$r" ] || continue
    case $n in m3) elf=$m3 ;; m3-softfloat) elf=$soft ;; compiled) elf=$compiled ;; compiled-trimmed) elf=$trimmed ;;
        *) elf=$m4f ;; esac
    set -- $(sr_cm_sections "$elf")
    hw=$(sr_cm_kv "$r" stack_high_water)
    hw=${hw:-0}                  # an image that failed reports none
    echo "cortex-m: $n: flash=$(($1 + $2)) (text=$1 data=$2) ram=$(($2 + $3 + hw)) " \
         "(data=$2 bss=$3 stack_high_water=$(sr_cm_kv "$r" stack_high_water) of $4) memory_used=$(sr_cm_kv "$r" memory_used)" \
         "sizeof_sr_worker=$(sr_cm_kv "$r" sizeof_sr_worker)"
done

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "cortex-m: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

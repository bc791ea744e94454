# tests/vm/cases.sh - the checks check-vm runs inside the VM (busy box sh),
# sourced by /init with CHIP, SYSV (sysfs of the sim lines) and BASE (global
# GPIO number of line 0) set.
#
# Programs under test:
#   /bin/vm_pattern1, /bin/vm_pattern2  the ports alone (libgpiod v1 / v2
#                                       backends), a fixed pattern, no core
#   /bin/scanray                        the host CLI, when it was built
# Observers: vm_fbcheck (the screen against the PPM), the kernel's gpio
# tracepoint (every line value set, in order) and the sim's sysfs values.

PASS=0
FAIL=0
T=/sys/kernel/tracing
NAMES="busy=led-busy,done=led-done,error=led-error"   # lines 0, 1, 2 by name
OFFSETS="busy=3,done=4,error=5"                       # lines 3, 4, 5 by offset

pass() { PASS=$((PASS + 1)); echo "VMTEST PASS $*"; }
fail() { FAIL=$((FAIL + 1)); echo "VMTEST FAIL $*"; }
# check NAME CONDITION-STATUS WHY: pass or fail on the status of the last test
check() { if [ "$2" -eq 0 ]; then pass "$1"; else fail "$1: $3"; fi; }
oneline() { tr '\n' ' ' < "$1" | cut -c1-300; }

# --- framebuffer ------------------------------------------------------------

# fbmode NAME FIELDS...: set the vfb mode, log what the driver reports
fbmode() {
    name=$1
    shift
    if vm_fbset /dev/fb0 "$@" > /tmp/mode.txt 2>&1; then
        echo "VMTEST INFO $name: $(cat /tmp/mode.txt)"
        return 0
    fi
    fail "$name: vm_fbset $*: $(oneline /tmp/mode.txt)"
    return 1
}

# fbcheck NAME PPM: the screen holds exactly PPM in the fb's format
fbcheck() {
    vm_fbcheck /dev/fb0 "$2" "dump=/tmp/art/$1.screen.ppm" > /tmp/chk.txt 2>&1
    check "$1" $? "$(oneline /tmp/chk.txt)"
    echo "VMTEST INFO $1: $(oneline /tmp/chk.txt)"
}

# fb_case NAME W H FBSET-FIELDS...: pattern W x H to /dev/fb0 in that mode
fb_case() {
    name=$1 w=$2 h=$3
    shift 3
    fbmode "$name" "$@" || return
    if ! vm_pattern1 --fb /dev/fb0 -W "$w" -H "$h" -o "/tmp/$name.ppm" -q 2> /tmp/err.txt; then
        fail "$name: vm_pattern1: $(oneline /tmp/err.txt)"
        return
    fi
    fbcheck "$name" "/tmp/$name.ppm"
}

# fb_refused NAME DEV TEXT...: opening DEV fails and the message has each TEXT
fb_refused() {
    name=$1 dev=$2
    shift 2
    vm_pattern1 --fb "$dev" -W 16 -H 16 -q 2> /tmp/err.txt
    rc=$?
    [ $rc -ne 0 ] || { fail "$name: opening $dev succeeded"; return; }
    for t in "$@"; do
        grep -qF -- "$t" /tmp/err.txt || { fail "$name: message lacks '$t': $(oneline /tmp/err.txt)"; return; }
    done
    pass "$name ($(oneline /tmp/err.txt))"
}

fb_cases() {
    fbmode fb_boot_mode || return
    fb_refused fb_8bpp_refused /dev/fb0 "/dev/fb0" "8 bpp"
    fb_case fb_bgr565 64 48 bpp=16 xres=320 yres=240 vxres=320 vyres=240
    fb_case fb_abgr1555 64 48 bpp=16 transp=1
    fb_case fb_abgr8888 64 48 bpp=32 xres=320 yres=240 transp=8
    # wider virtual screen (line_length > xres * 2), panned, image larger
    # than the screen: cropped around its centre, odd sizes
    fb_case fb_pan_crop 201 151 bpp=16 transp=0 xres=160 yres=120 vxres=200 vyres=300 xoff=24 yoff=150
    fb_case fb_pan_centre32 33 17 bpp=32 xres=320 yres=240 vxres=320 vyres=480 yoff=240
    fbmode fb_24bpp bpp=24 xres=320 yres=240 vyres=240 && fb_refused fb_24bpp_refused /dev/fb0 "/dev/fb0" "24 bpp"
    fb_refused fb_no_device /dev/fb7 "/dev/fb7" "No such file"
    fb_refused fb_not_a_framebuffer /dev/null "/dev/null" "FBIOGET_FSCREENINFO"
}

# --- LEDs ---------------------------------------------------------------

trace_start() {
    echo 0 > $T/tracing_on
    echo > $T/trace
    echo 1 > $T/events/gpio/gpio_value/enable
    echo 1 > $T/tracing_on
}

# The LED changes the kernel saw, as "busy=1" lines. Lines 0..5 are the LEDs
# (offset mod 3: busy, done, error); a value equal to the last one is not a
# change (the initial 0 driven by the line request).
trace_leds() {
    echo 0 > $T/tracing_on
    awk -v base="$BASE" '
        BEGIN { role[0] = "busy"; role[1] = "done"; role[2] = "error" }
        / gpio_value: / {
            for (i = 1; i <= NF; i++) if ($i == "gpio_value:") { g = $(i + 1); op = $(i + 2); v = $(i + 3) }
            if (op != "set") next
            off = g - base
            if (off < 0 || off > 5) next
            r = role[off % 3]
            if (st[r] == v) next
            st[r] = v
            print r "=" v
        }' $T/trace
}

value() { cat "$SYSV/sim_gpio$1/value"; }

# seq_case NAME PROG SPEC-ITEMS ARGS EXPECTED: the LED changes on the chip
# (traced) equal those the sim backend logs for the same run, and EXPECTED
seq_case() {
    name=$1 prog=$2 items=$3 args=$4 want=$5
    trace_start
    # shellcheck disable=SC2086
    $prog --leds "$items" $args -q > /dev/null 2> /tmp/err.txt
    rc=$?
    trace_leds > /tmp/chip.seq
    sim_items="sim:/tmp/sim.seq,every=${items##*every=}"
    # shellcheck disable=SC2086
    $prog --leds "$sim_items" $args -q > /dev/null 2>> /tmp/err.txt
    got=$(oneline /tmp/chip.seq)
    if ! cmp -s /tmp/chip.seq /tmp/sim.seq; then
        fail "$name: chip saw '$got', sim logged '$(oneline /tmp/sim.seq)'"
    elif [ "$got" != "$want" ]; then
        fail "$name: sequence '$got', expected '$want' (rc $rc, $(oneline /tmp/err.txt))"
    else
        pass "$name (rc $rc: $got)"
    fi
    return $rc
}

# warn_case NAME PROG SPEC TEXT: LEDs unavailable -> warning with TEXT, the
# render still completes (exit 0, the same PPM as without LEDs)
warn_case() {
    name=$1 prog=$2 spec=$3 text=$4
    $prog -W 24 -H 16 -o /tmp/ref.ppm -q 2>/dev/null
    $prog --leds "$spec" -W 24 -H 16 -o /tmp/warn.ppm -q 2> /tmp/err.txt
    rc=$?
    if [ $rc -ne 0 ]; then
        fail "$name: exit $rc: $(oneline /tmp/err.txt)"
    elif ! grep -qi "warning" /tmp/err.txt || ! grep -qF -- "$text" /tmp/err.txt; then
        fail "$name: no warning with '$text': $(oneline /tmp/err.txt)"
    elif ! cmp -s /tmp/ref.ppm /tmp/warn.ppm; then
        fail "$name: the render differs"
    else
        pass "$name ($(oneline /tmp/err.txt))"
    fi
}

# hold_case NAME PROG: a line held by another process -> warning, render on
hold_case() {
    vm_gpiohold "/dev/$CHIP" 0 > /tmp/hold.out 2>&1 &
    holder=$!
    i=0
    while [ $i -lt 100 ] && ! grep -q held /tmp/hold.out; do usleep 20000; i=$((i + 1)); done
    warn_case "$1" "$2" "$CHIP:$NAMES" "in use by 'vm-hold'"
    kill $holder
    wait $holder 2>/dev/null
}

# live_case NAME PROG: watch the sim's line values while a slow render runs:
# busy on (done, error off) during it; busy off, done on after it, while
# the LEDs are still requested (gpio-sim resets a released line to its pull)
live_case() {
    name=$1 prog=$2
    $prog --leds "$CHIP:$NAMES,every=1000" -W 8 -H 25 --delay-ms 40 --hold-ms 3000 -q 2> /tmp/err.txt &
    pid=$!
    during= after= i=0
    # until the program ends (about 1 s of rows and 3 s of hold), at most ~60 s
    while [ $i -lt 6000 ] && kill -0 $pid 2>/dev/null; do
        s="$(value 0)$(value 1)$(value 2)"
        [ -z "$during" ] && [ "$s" = 100 ] && during=yes
        [ -n "$during" ] && [ "$s" = 010 ] && { after=yes; break; }
        usleep 10000
        i=$((i + 1))
    done
    wait $pid
    rc=$?
    if [ $rc -ne 0 ]; then fail "$name: exit $rc: $(oneline /tmp/err.txt)"
    elif [ -z "$during" ]; then fail "$name: never saw busy=1 done=0 error=0 during the render"
    elif [ -z "$after" ]; then fail "$name: never saw busy=0 done=1 error=0 after it"
    else pass "$name (sysfs: busy,done,error = 100 during, 010 after)"
    fi
}

led_cases() {
    p=$1 v=$2
    # every=4, 24 rows: busy off at 4, on at 8, ... on at 24; then done
    seq_case "leds_${v}_by_name" "$p" "$CHIP:$NAMES,every=4" "-W 16 -H 24" \
        "busy=1 busy=0 busy=1 busy=0 busy=1 busy=0 busy=1 busy=0 done=1 "
    seq_case "leds_${v}_by_offset_path" "$p" "/dev/$CHIP:$OFFSETS,every=8" "-W 16 -H 16" \
        "busy=1 busy=0 busy=1 busy=0 done=1 "
    seq_case "leds_${v}_failed_render" "$p" "$CHIP:$NAMES,every=4" "-W 16 -H 24 --fail-at 6" \
        "busy=1 busy=0 error=1 "
    [ $? -ne 0 ] || fail "leds_${v}_failed_render_exit: a failed render exited 0"
    live_case "leds_${v}_live_values" "$p"
    hold_case "leds_${v}_line_in_use" "$p"
    warn_case "leds_${v}_line_hogged" "$p" "$CHIP:busy=7" "in use by 'kernel-hog'"
    warn_case "leds_${v}_no_such_name" "$p" "$CHIP:busy=nosuch,done=led-done" "no line named 'nosuch'"
    warn_case "leds_${v}_no_such_offset" "$p" "$CHIP:busy=42" "has no line 42"
    warn_case "leds_${v}_same_line_twice" "$p" "$CHIP:busy=led-busy,done=0" "busy and done LEDs are both line 0"
    warn_case "leds_${v}_no_such_chip" "$p" "gpiochip9:busy=0" "cannot open GPIO chip /dev/gpiochip9"
}

leds_common_cases() {
    vm_pattern1 --leds "$CHIP:bsy=1" -W 8 -H 8 -q 2> /tmp/err.txt
    rc=$?
    [ $rc -eq 2 ] && grep -q "unknown key 'bsy'" /tmp/err.txt
    check leds_bad_spec_is_usage_error $? "exit $rc: $(oneline /tmp/err.txt)"
    vm_pattern1 --leds sim,every=100 -W 8 -H 8 -q 2> /tmp/err.txt
    [ "$(oneline /tmp/err.txt)" = "busy=1 busy=0 done=1 " ]
    check leds_sim_to_stderr $? "stderr: $(oneline /tmp/err.txt)"
}

# --- the CLI --------------------------------------------------------------

SCANRAY="scanray -q -W 96 -H 72"

cli_cases() {
    fbmode cli_mode16 bpp=16 transp=0 xres=320 yres=240 vxres=320 vyres=240 || return
    trace_start
    $SCANRAY --fb /dev/fb0 --leds "$CHIP:$NAMES,every=8" -o /tmp/cli16.ppm /scenes/good.pov 2> /tmp/err.txt
    rc=$?
    trace_leds > /tmp/chip.seq
    if [ $rc -ne 0 ]; then
        fail "cli_fb16: scanray exit $rc: $(oneline /tmp/err.txt)"
    else
        fbcheck cli_fb16 /tmp/cli16.ppm
        $SCANRAY --leds "sim:/tmp/sim.seq,every=8" -o /tmp/cli16b.ppm /scenes/good.pov 2>/dev/null
        cmp -s /tmp/cli16.ppm /tmp/cli16b.ppm
        check cli_same_image_without_fb $? "the PPM with --fb differs from the one without"
        seq=$(oneline /tmp/chip.seq)
        case "$seq" in
            "busy=1 "*"busy=0 done=1 ") cmp -s /tmp/chip.seq /tmp/sim.seq
                check cli_leds_sequence $? "chip saw '$seq', sim logged '$(oneline /tmp/sim.seq)'" ;;
            *) fail "cli_leds_sequence: '$seq' is not busy=1 ... busy=0 done=1" ;;
        esac
        case "$seq" in *error=1*) fail "cli_leds_no_error: error LED lit: $seq" ;; *) pass cli_leds_no_error ;; esac
    fi

    if fbmode cli_mode32 bpp=32 transp=8 xres=320 yres=240 vxres=320 vyres=480 yoff=240; then
        $SCANRAY --fb /dev/fb0 --leds "/dev/$CHIP:$OFFSETS" -o /tmp/cli32.ppm /scenes/good.pov 2> /tmp/err.txt
        rc=$?
        if [ $rc -eq 0 ]; then fbcheck cli_fb32_panned /tmp/cli32.ppm
        else fail "cli_fb32_panned: scanray exit $rc: $(oneline /tmp/err.txt)"; fi
        # interlaced order: every 8th row first (each standing for the rows
        # below it until they come); the finished screen and the file are the
        # top-down ones
        $SCANRAY --fb /dev/fb0 --order interlaced -o /tmp/clii.ppm /scenes/good.pov 2> /tmp/err.txt
        rc=$?
        if [ $rc -eq 0 ]; then
            fbcheck cli_fb32_interlaced /tmp/clii.ppm
            cmp -s /tmp/clii.ppm /tmp/cli32.ppm
            check cli_interlaced_same_file $? "--order interlaced wrote a different PPM"
        else fail "cli_fb32_interlaced: scanray exit $rc: $(oneline /tmp/err.txt)"; fi
    fi

    trace_start
    scanray -q -W 32 -H 24 --fb /dev/fb0 --leds "$CHIP:$NAMES" -o /tmp/bad.ppm /scenes/bad.pov 2> /tmp/err.txt
    rc=$?
    seq=$(trace_leds | tr '\n' ' ')
    [ $rc -ne 0 ]
    check cli_bad_scene_exit $? "exit 0 on a bad scene"
    case "$seq" in
        *"error=1 ") case "$seq" in *done=1*) fail "cli_bad_scene_leds: done lit: $seq" ;;
                     *) pass "cli_bad_scene_leds ($seq)" ;; esac ;;
        *) fail "cli_bad_scene_leds: '$seq' does not end with error=1 ($(oneline /tmp/err.txt))" ;;
    esac

    vm_gpiohold "/dev/$CHIP" 0 > /tmp/hold.out 2>&1 &
    holder=$!
    i=0
    while [ $i -lt 100 ] && ! grep -q held /tmp/hold.out; do usleep 20000; i=$((i + 1)); done
    $SCANRAY --fb /dev/fb0 --leds "$CHIP:$NAMES" -o /tmp/cliuse.ppm /scenes/good.pov 2> /tmp/err.txt
    rc=$?
    kill $holder
    wait $holder 2>/dev/null
    if [ $rc -ne 0 ]; then fail "cli_line_in_use: exit $rc: $(oneline /tmp/err.txt)"
    elif ! grep -qF "in use" /tmp/err.txt; then fail "cli_line_in_use: no warning: $(oneline /tmp/err.txt)"
    else pass "cli_line_in_use ($(oneline /tmp/err.txt))"; fbcheck cli_line_in_use_fb /tmp/cliuse.ppm
    fi

    $SCANRAY --leds "gpiochip9:busy=0" -o /tmp/cli9.ppm /scenes/good.pov 2> /tmp/err.txt
    rc=$?
    [ $rc -eq 0 ] && grep -qF gpiochip9 /tmp/err.txt && cmp -s /tmp/cli9.ppm /tmp/cli16.ppm
    check cli_missing_chip_warns $? "exit $rc: $(oneline /tmp/err.txt)"

    $SCANRAY --leds "$CHIP:bsy=1" -o /tmp/clibad.ppm /scenes/good.pov 2> /tmp/err.txt
    rc=$?
    [ $rc -ne 0 ]
    check cli_bad_led_spec_fails $? "exit 0 with --leds $CHIP:bsy=1"

    if fbmode cli_mode8 bpp=8 xres=320 yres=240 vyres=240; then
        $SCANRAY --fb /dev/fb0 -o /tmp/cli8.ppm /scenes/good.pov 2> /tmp/err.txt
        rc=$?
        [ $rc -ne 0 ] && grep -qF "8 bpp" /tmp/err.txt
        check cli_8bpp_refused $? "exit $rc: $(oneline /tmp/err.txt)"
    fi
}

run_cases() {
    fb_cases
    led_cases vm_pattern1 v1
    if [ -x /bin/vm_pattern2 ]; then
        led_cases vm_pattern2 v2
    else
        echo "VMTEST SKIP leds_v2: vm_pattern2 (libgpiod 2.x backend) not built"
    fi
    leds_common_cases
    if [ -x /bin/scanray ]; then
        cli_cases
    else
        echo "VMTEST SKIP cli: no scanray CLI in the initramfs"
    fi
}

#!/bin/busybox sh
# tests/vm/init.sh - /init of the check-vm initramfs (busybox sh, PID 1).
#
# Sets the stage: pseudo file systems, the modules (configfs, gpio-sim,
# vfb), a simulated GPIO chip with named LED lines, gpio tracing; then runs
# /cases.sh and prints the line run.sh reads (QEMU's exit code is always 0):
#   VMTEST RESULT passed=N failed=M
# Every check prints "VMTEST PASS name ..." or "VMTEST FAIL name: why".
# Files left in /tmp/art go to the host as a tar stream on the 2nd serial port.
/bin/busybox mkdir -p /proc /sys /dev /tmp /sbin /usr/bin /usr/sbin
/bin/busybox --install -s
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
mkdir -p /tmp/art
echo "VMTEST BOOT at $(cut -d' ' -f1 /proc/uptime)s, kernel $(uname -r)"

finish() {
    echo "VMTEST RESULT passed=$1 failed=$2"
    if [ -c /dev/ttyS1 ]; then
        stty -F /dev/ttyS1 raw -echo 2>/dev/null
        tar -C /tmp/art -cf /dev/ttyS1 . 2>/dev/null
    fi
    sync
    poweroff -f
    sleep 5
    exit 0          # init exiting panics the kernel; panic=-1 and -no-reboot end QEMU
}
setup_failed() {
    echo "VMTEST FAIL setup: $*"
    finish 0 1
}

# modules in dependency order, with their parameters (written by initramfs.sh)
while read -r mod args; do
    [ -n "$mod" ] || continue
    # shellcheck disable=SC2086
    insmod "/lib/modules/$mod.ko" $args 2>/tmp/insmod.err ||
        setup_failed "insmod $mod $args: $(cat /tmp/insmod.err)"
done < /lib/modules/load.list

# fbcon takes over vfb as the console of tty1 and blinks its cursor into the
# framebuffer (8x16 pixels at the top left): unbind it, as a kiosk would, so
# that the screen holds only what scanray writes
for v in /sys/class/vtconsole/vtcon*; do
    if grep -qi "frame buffer" "$v/name" 2>/dev/null; then
        echo 0 > "$v/bind" || setup_failed "cannot unbind fbcon ($v)"
        echo "VMTEST INFO unbound $(cat "$v/name") from the framebuffer"
    fi
done

mount -t configfs none /sys/kernel/config || setup_failed "mount configfs"
mount -t tracefs nodev /sys/kernel/tracing || setup_failed "mount tracefs"

# gpio-sim: one bank of 8 lines. 0..2 are named LED lines, 3..5 are used by
# offset, 6 is free, 7 is hogged by the kernel (a line in use by "kernel-hog").
G=/sys/kernel/config/gpio-sim/sr
mkdir "$G" "$G/bank0" || setup_failed "gpio-sim configfs (is gpio-sim loaded?)"
echo 8 > "$G/bank0/num_lines"
echo scanray-leds > "$G/bank0/label"
i=0
for n in led-busy led-done led-error; do
    mkdir "$G/bank0/line$i"
    echo "$n" > "$G/bank0/line$i/name"
    i=$((i + 1))
done
mkdir "$G/bank0/line7" "$G/bank0/line7/hog"
echo kernel-hog > "$G/bank0/line7/hog/name"
echo output-low > "$G/bank0/line7/hog/direction"
echo 1 > "$G/live" || setup_failed "gpio-sim: could not go live"

CHIP=$(cat "$G/bank0/chip_name")        # e.g. gpiochip0
SIMDEV=$(cat "$G/dev_name")             # e.g. gpio-sim.0
SYSV=/sys/devices/platform/$SIMDEV/$CHIP
BASE=
for d in /sys/class/gpio/gpiochip*; do
    [ "$(cat "$d/label" 2>/dev/null)" = scanray-leds ] && BASE=$(cat "$d/base")
done
[ -c "/dev/$CHIP" ] || setup_failed "/dev/$CHIP missing"
[ -n "$BASE" ] || setup_failed "no gpio base for the sim chip"
[ -c /dev/fb0 ] || setup_failed "/dev/fb0 missing (vfb not loaded with vfb_enable=1?)"
echo "VMTEST INFO gpio-sim $SIMDEV: /dev/$CHIP, gpio base $BASE, values in $SYSV/sim_gpioN/value"
export CHIP SIMDEV SYSV BASE

. /cases.sh
run_cases
finish "$PASS" "$FAIL"

#!/bin/sh
# tests/vm/run.sh BUILD_DIR - `make check-vm`: the framebuffer and LED ports
# on a real Linux kernel, under QEMU (TCG, no KVM needed).
#
# Boots Debian's own kernel with an initramfs holding vfb.ko (a virtual
# framebuffer), gpio-sim.ko (simulated GPIO chip, built here out of tree:
# gpio-sim.sh), static test programs and, if built, the CLI
# BUILD_DIR/host/scanray. /init (init.sh) runs cases.sh and prints one
# VMTEST line per check; this script collects them and ends with
#   check-vm: N passed, M failed[, K skipped]
# Exit status non-zero on any failure. Needs the packages tests/vm/deps.sh
# installs. With CI set, a missing tool is a failure; without, a skip that
# names the package. Cached in BUILD_DIR/vm: gpio-sim.ko, libgpiod 2.x.
#
# Environment: SR_VM_KVER (kernel to boot, default: newest installed with
# headers), SR_VM_TIMEOUT (seconds for QEMU, default 300), CC.
set -u

BUILD=${1:?usage: tests/vm/run.sh BUILD_DIR}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
mkdir -p "$BUILD/vm" || exit 1
BUILD=$(cd "$BUILD" && pwd)
VM=$BUILD/vm
CC=${CC:-cc}
CI=${CI:-}
FAILED=0
SKIPPED=0
T_START=$(date +%s)

say() { echo "check-vm: $*"; }
now() { date +%s; }

# host-side failure of a step: counted, reported, the run goes on if it can
host_fail() { FAILED=$((FAILED + 1)); say "FAIL $*"; }

# a tool is missing: in CI that fails the run; elsewhere it is skipped
missing() {
    if [ -n "$CI" ]; then
        host_fail "$1 not found: apt-get install -y $2 (tests/vm/deps.sh installs all)"
        say "0 passed, $FAILED failed"
        exit 1
    fi
    say "SKIP: $1 not found: apt-get install -y $2 (or run tests/vm/deps.sh as root)"
    say "0 passed, 0 failed, 1 skipped"
    exit 0
}

# --- tools --------------------------------------------------------------------
for t in qemu-system-x86_64:qemu-system-x86 "$CC":build-essential make:build-essential \
         cpio:cpio gzip:gzip xz:xz-utils modinfo:kmod tar:tar; do
    command -v "${t%%:*}" > /dev/null 2>&1 || missing "${t%%:*}" "${t#*:}"
done
if [ ! -x /bin/busybox ] || ldd /bin/busybox > /dev/null 2>&1; then
    missing "a static /bin/busybox" busybox-static
fi

KVER=${SR_VM_KVER:-}
if [ -z "$KVER" ]; then
    for k in $(ls /boot/vmlinuz-*-amd64 2>/dev/null | sed 's|^/boot/vmlinuz-||' | sort -rV); do
        if [ -d "/usr/src/linux-headers-$k" ] && modinfo -k "$k" vfb > /dev/null 2>&1; then
            KVER=$k
            break
        fi
    done
fi
[ -n "$KVER" ] && [ -r "/boot/vmlinuz-$KVER" ] ||
    missing "a Debian kernel with its headers (/boot/vmlinuz-*-amd64, /usr/src/linux-headers-*)" \
            "linux-image-amd64 linux-headers-amd64"
[ -f /usr/src/linux-source-6.1.tar.xz ] || missing /usr/src/linux-source-6.1.tar.xz linux-source-6.1
TRIPLET=$($CC -dumpmachine)
LIBGPIOD1=
for d in "/usr/lib/$TRIPLET" /usr/lib /usr/local/lib; do
    [ -f "$d/libgpiod.a" ] && LIBGPIOD1=$d/libgpiod.a && break
done
if [ -z "$LIBGPIOD1" ] || ! grep -q 'gpiod_chip_find_line' /usr/include/gpiod.h 2>/dev/null; then
    missing "libgpiod 1.x static library and headers" libgpiod-dev
fi
say "kernel $KVER ($(dpkg-query -W -f '${Version}' "linux-image-$KVER" 2>/dev/null || echo '?')), source $(dpkg-query -W -f '${Version}' linux-source-6.1 2>/dev/null || echo '?')"

# --- gpio-sim.ko ------------------------------------------------------------
t=$(now)
if sh "$HERE/gpio-sim.sh" "$KVER" "$VM/gpio-sim-$KVER" > "$VM/gpio-sim.log" 2>&1; then
    say "$(tail -n 1 "$VM/gpio-sim.log") in $(($(now) - t)) s"
else
    cat "$VM/gpio-sim.log"
    host_fail "gpio-sim.ko did not build (log: $VM/gpio-sim.log)"
    say "0 passed, $FAILED failed"
    exit 1
fi

# --- libgpiod 2.x (bookworm-backports, unpacked, not installed) ---------------
GPIOD2=
if sh "$HERE/gpiod2.sh" "$VM/gpiod2" > "$VM/gpiod2.log" 2>&1; then
    GPIOD2=$VM/gpiod2/root
    say "$(tail -n 1 "$VM/gpiod2.log")"
elif [ -n "$CI" ]; then
    cat "$VM/gpiod2.log"
    host_fail "libgpiod 2.x could not be fetched: the v2 backend goes untested"
else
    say "SKIP v2 backend: libgpiod 2.x not fetched ($(tail -n 1 "$VM/gpiod2.log"))"
    SKIPPED=$((SKIPPED + 1))
fi

# --- static test programs ---------------------------------------------------
BIN=$VM/bin
rm -rf "$BIN"
mkdir -p "$BIN"
FB="$ROOT/port/linux-fb"
LEDS="$ROOT/port/gpiod"
COMMON="$ROOT/port/common"   # pixel formats and the error formatter the ports share
FLAGS="-std=c99 -O2 -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -static -I$ROOT/include -I$COMMON -I$FB -I$LEDS"
LEDSRC="$LEDS/sr_leds.c $LEDS/sr_leds_spec.c $LEDS/sr_leds_sim.c $COMMON/sr_errf.c"
build() {
    out=$1
    shift
    # shellcheck disable=SC2086
    if ! $CC $FLAGS -o "$BIN/$out" "$@" > "$VM/build-$out.log" 2>&1; then
        cat "$VM/build-$out.log"
        host_fail "building $out"
        return 1
    fi
    [ -s "$VM/build-$out.log" ] && { cat "$VM/build-$out.log"; host_fail "$out: compiler warnings"; }
    return 0
}
# shellcheck disable=SC2086
build vm_fbset "$HERE/vm_fbset.c"
build vm_fbcheck "$HERE/vm_fbcheck.c" "$COMMON/sr_pixfmt.c"
build vm_gpiohold "$HERE/vm_gpiohold.c"
# shellcheck disable=SC2086
build vm_pattern1 "$HERE/vm_pattern.c" "$FB/sr_fb.c" "$COMMON/sr_pixfmt.c" $LEDSRC \
    "$LEDS/sr_leds_gpiod1.c" "$LIBGPIOD1"
if [ -n "$GPIOD2" ]; then
    # shellcheck disable=SC2086
    build vm_pattern2 -I"$GPIOD2/usr/include" "$HERE/vm_pattern.c" "$FB/sr_fb.c" \
        "$COMMON/sr_pixfmt.c" $LEDSRC "$LEDS/sr_leds_gpiod2.c" "$GPIOD2/usr/lib/$TRIPLET/libgpiod.a"
fi

# --- the CLI ------------------------------------------------------------------
CLI=$BUILD/host/scanray
if [ -x "$CLI" ]; then
    if ldd "$CLI" > /dev/null 2>&1; then
        say "note: $CLI is dynamically linked; its libraries go into the initramfs"
    fi
else
    if [ -n "$CI" ]; then
        host_fail "cli: $CLI not built (make builds it statically before check-vm)"
    else
        say "SKIP cli checks: $CLI not built"
        SKIPPED=$((SKIPPED + 1))
    fi
    CLI=
fi

# --- initramfs and boot -------------------------------------------------------
if ! sh "$HERE/initramfs.sh" "$KVER" "$VM/gpio-sim-$KVER/gpio-sim.ko" "$BIN" \
        "$VM/initramfs.cpio.gz" $CLI > "$VM/initramfs.log" 2>&1; then
    cat "$VM/initramfs.log"
    host_fail "initramfs"
    say "0 passed, $FAILED failed"
    exit 1
fi
say "$(tail -n 1 "$VM/initramfs.log")"

rm -f "$VM/console.log" "$VM/ttyS1.tar"
t=$(now)
say "booting $KVER under qemu-system-x86_64 (TCG)..."
timeout "${SR_VM_TIMEOUT:-300}" qemu-system-x86_64 -accel tcg -m 512 -nographic -no-reboot \
    -monitor none -nic none -serial stdio -serial "file:$VM/ttyS1.tar" \
    -kernel "/boot/vmlinuz-$KVER" -initrd "$VM/initramfs.cpio.gz" \
    -append "console=ttyS0 quiet panic=-1" < /dev/null > "$VM/console.log" 2>&1
qrc=$?
T_VM=$(($(now) - t))
# serial noise (terminal resets from the firmware) can precede a line's text
tr -d '\r' < "$VM/console.log" | sed 's/^.*\(VMTEST \)/\1/' > "$VM/console.txt"

grep -E '^VMTEST (PASS|FAIL|SKIP|INFO|BOOT)' "$VM/console.txt" | sed 's/^VMTEST /  /'
rm -rf "$VM/artifacts"
mkdir -p "$VM/artifacts"
tar -xf "$VM/ttyS1.tar" -C "$VM/artifacts" 2> /dev/null || true

RESULT=$(grep -E '^VMTEST RESULT ' "$VM/console.txt" | tail -n 1)
if [ -z "$RESULT" ]; then
    echo "--- last console lines ($VM/console.txt) ---"
    tail -n 40 "$VM/console.txt"
    host_fail "the VM gave no result (qemu exit $qrc after $T_VM s)"
    VPASS=0
    VFAIL=0
else
    VPASS=$(echo "$RESULT" | sed -n 's/.*passed=\([0-9]*\).*/\1/p')
    VFAIL=$(echo "$RESULT" | sed -n 's/.*failed=\([0-9]*\).*/\1/p')
    # the VM's own count must agree with its lines
    [ "$VPASS" = "$(grep -c '^VMTEST PASS' "$VM/console.txt")" ] ||
        host_fail "VMTEST RESULT disagrees with the PASS lines"
fi
VSKIP=$(grep -c '^VMTEST SKIP' "$VM/console.txt")
if [ -n "$CI" ] && [ "$VSKIP" -gt 0 ]; then
    host_fail "$VSKIP check group(s) skipped inside the VM"
fi
say "VM ran $T_VM s (boot to /init: $(sed -n 's/^VMTEST BOOT at \([0-9.]*\)s.*/\1/p' "$VM/console.txt") s of guest time); whole run $(($(now) - T_START)) s; screens in $VM/artifacts"

PASSED=${VPASS:-0}
FAILED=$((FAILED + ${VFAIL:-0}))
SKIPPED=$((SKIPPED + VSKIP))
if [ "$SKIPPED" -gt 0 ]; then
    say "$PASSED passed, $FAILED failed, $SKIPPED skipped"
else
    say "$PASSED passed, $FAILED failed"
fi
[ "$FAILED" -eq 0 ] && [ -n "$RESULT" ]

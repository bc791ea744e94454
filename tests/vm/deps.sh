#!/bin/sh
# tests/vm/deps.sh - install what `make check-vm` (tests/vm/run.sh) needs on
# Debian 12, as root: `sh tests/vm/deps.sh`. CI runs it on a fresh machine.
#
#   linux-image-<abi>-amd64    the kernel booted in QEMU, and its vfb.ko / configfs.ko
#   linux-headers-<abi>-amd64  to build gpio-sim.ko out of tree (same ABI)
#   linux-source-6.1           gpio-sim.c and irq_sim.c (Debian's build of 6.1)
#   busybox-static             the initramfs userland
#   qemu-system-x86            qemu-system-x86_64 (TCG: no KVM needed)
#   libgpiod-dev, gpiod        libgpiod 1.x (static lib for the test programs), tools
#   build-essential bc kmod cpio xz-utils pkg-config libcmocka-dev
#
# The ABI is the one linux-image-amd64 points at (`apt-cache depends`), so
# image and headers always match; linux-source-6.1 is taken at the image's
# version when the archive still has it. libgpiod 2.x is not installed
# (it would replace 1.6): run.sh unpacks it from bookworm-backports itself.
set -eu

export DEBIAN_FRONTEND=noninteractive
if [ "$(id -u)" != 0 ]; then
    echo "deps.sh: run as root (apt-get install)" >&2
    exit 1
fi

# apt-cache needs lists: refresh them if linux-image-amd64 is unknown
if ! apt-cache show linux-image-amd64 > /dev/null 2>&1; then
    apt-get update -q
fi
ABI_PKG=$(apt-cache depends linux-image-amd64 | awk '/Depends: linux-image-[0-9]/ { print $2; exit }')
[ -n "$ABI_PKG" ] || { echo "deps.sh: cannot tell which kernel linux-image-amd64 depends on" >&2; exit 1; }
ABI=${ABI_PKG#linux-image-}                               # e.g. 6.1.0-58-amd64
VER=$(apt-cache show "$ABI_PKG" | awk '/^Version:/ { print $2; exit }')   # e.g. 6.1.194-1

SRC=linux-source-6.1
if apt-cache madison linux-source-6.1 | awk '{ print $3 }' | grep -qx "$VER"; then
    SRC="linux-source-6.1=$VER"
else
    echo "deps.sh: linux-source-6.1 $VER is not in the archive; taking the newest 6.1 source" >&2
fi

echo "deps.sh: kernel $ABI ($VER), $SRC"
apt-get install -y -q --no-install-recommends \
    "$ABI_PKG" "linux-headers-$ABI" "$SRC" \
    busybox-static qemu-system-x86 libgpiod-dev gpiod \
    build-essential bc kmod cpio xz-utils pkg-config libcmocka-dev

# the kernel must be readable for QEMU's -kernel (it is 0644 on Debian)
[ -r "/boot/vmlinuz-$ABI" ] || { echo "deps.sh: /boot/vmlinuz-$ABI missing" >&2; exit 1; }
echo "deps.sh: ready for make check-vm"

#!/bin/sh
# tests/vm/gpiod2.sh OUTDIR - libgpiod 2.x headers and static library for
# building and testing port/gpiod/sr_leds_gpiod2.c on Debian 12.
#
# Debian 12 ships libgpiod 1.6; bookworm-backports has libgpiod-dev 2.1.x,
# but installing it would replace the 1.6 -dev package the normal build
# uses. So this only downloads the .deb with apt, through a private source
# list, lists directory and cache under OUTDIR (the machine's apt setup is
# untouched), and unpacks it into OUTDIR/root with dpkg-deb -x. Then:
#   cc -IOUTDIR/root/usr/include ... OUTDIR/root/usr/lib/<triplet>/libgpiod.a
# Cached: a second run with the library present does nothing.
set -eu

OUT=${1:?usage: gpiod2.sh OUTDIR}
SUITE=${SR_GPIOD2_SUITE:-bookworm-backports}
MIRROR=${SR_GPIOD2_MIRROR:-http://deb.debian.org/debian}
ARCH=$(dpkg --print-architecture)
TRIPLET=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
LIB=$OUT/root/usr/lib/$TRIPLET/libgpiod.a

if [ -f "$LIB" ] && [ -f "$OUT/root/usr/include/gpiod.h" ]; then
    echo "gpiod2: cached $(cat "$OUT/version" 2>/dev/null) in $OUT/root"
    exit 0
fi
mkdir -p "$OUT/apt/lists/partial" "$OUT/apt/cache/archives/partial" "$OUT/debs"
echo "deb $MIRROR $SUITE main" > "$OUT/apt/sources.list"
APT_OPTS="-o Dir::Etc::SourceList=$OUT/apt/sources.list -o Dir::Etc::SourceParts=/nonexistent
 -o Dir::State::Lists=$OUT/apt/lists -o Dir::Cache=$OUT/apt/cache
 -o Debug::NoLocking=1 -o APT::Sandbox::User=root -o APT::Architecture=$ARCH"
# shellcheck disable=SC2086
apt-get $APT_OPTS -q update > "$OUT/apt/update.log" 2>&1 ||
    { cat "$OUT/apt/update.log" >&2; echo "gpiod2: apt-get update of $SUITE failed" >&2; exit 1; }
# shellcheck disable=SC2086
VER=$(apt-cache $APT_OPTS show libgpiod-dev 2>/dev/null |
      awk '/^Version:/ { v = $2; if (v ~ /^2\./) { print v; exit } }')
[ -n "$VER" ] || { echo "gpiod2: no libgpiod-dev 2.x in $SUITE" >&2; exit 1; }
# shellcheck disable=SC2086
(cd "$OUT/debs" && apt-get $APT_OPTS -q download "libgpiod-dev=$VER") > "$OUT/apt/download.log" 2>&1 ||
    { cat "$OUT/apt/download.log" >&2; echo "gpiod2: download of libgpiod-dev=$VER failed" >&2; exit 1; }
rm -rf "$OUT/root"
for deb in "$OUT"/debs/libgpiod-dev_*.deb; do
    dpkg-deb -x "$deb" "$OUT/root"
done
[ -f "$LIB" ] || { echo "gpiod2: $LIB not in the package" >&2; exit 1; }
echo "libgpiod-dev $VER ($SUITE)" > "$OUT/version"
echo "gpiod2: unpacked libgpiod-dev $VER from $SUITE into $OUT/root"

#!/bin/sh
# tests/vm/initramfs.sh KVER GPIO_SIM_KO BINDIR OUT.cpio.gz [CLI]
#
# Packs check-vm's initramfs: static busybox as /bin/busybox, /init
# (init.sh), /cases.sh, /scenes, the test programs of BINDIR in /bin, the
# CLI as /bin/scanray (a dynamic one brings the libraries ldd names), and in
# /lib/modules: configfs.ko and vfb.ko from Debian's modules of KVER (with
# whatever they depend on), gpio-sim.ko, and load.list, the insmod order
# with parameters. vfb gets 4 MiB so 320x480 (virtual) at 32 bpp fits.
set -eu

KVER=${1:?usage: initramfs.sh KVER GPIO_SIM_KO BINDIR OUT [CLI]}
SIMKO=${2:?}
BINDIR=${3:?}
OUT=${4:?}
CLI=${5:-}
HERE=$(cd "$(dirname "$0")" && pwd)
STAGE=$OUT.d

rm -rf "$STAGE"
mkdir -p "$STAGE/bin" "$STAGE/lib/modules" "$STAGE/scenes" "$STAGE/proc" "$STAGE/sys" \
         "$STAGE/dev" "$STAGE/tmp"
cp /bin/busybox "$STAGE/bin/busybox"
cp "$HERE/init.sh" "$STAGE/init"
cp "$HERE/cases.sh" "$STAGE/cases.sh"
chmod 755 "$STAGE/init"
cp "$HERE"/scenes/*.pov "$STAGE/scenes/"
cp "$BINDIR"/* "$STAGE/bin/"

# a dynamically linked CLI: copy the loader and libraries it names
if [ -n "$CLI" ]; then
    cp "$CLI" "$STAGE/bin/scanray"
    if ldd "$CLI" > "$STAGE.ldd" 2>/dev/null; then
        for lib in $(awk '{ for (i = 1; i <= NF; i++) if ($i ~ /^\//) print $i }' "$STAGE.ldd"); do
            mkdir -p "$STAGE$(dirname "$lib")"
            cp -L "$lib" "$STAGE$lib"
        done
    fi
fi

# modules: NAME -> its file, dependencies first, each once, in load order
ORDER=$STAGE/lib/modules/order
: > "$ORDER"
add_module() {
    grep -qx "$1" "$ORDER" && return 0
    file=$(modinfo -k "$KVER" -F filename "$1")
    case "$file" in
        "(builtin)") return 0 ;;
        /*) ;;
        *) echo "initramfs: no module $1 for $KVER" >&2; exit 1 ;;
    esac
    for dep in $(modinfo -k "$KVER" -F depends "$1" | tr ',' ' '); do
        add_module "$dep"
    done
    case "$file" in
        *.ko.xz) xz -dc "$file" > "$STAGE/lib/modules/$1.ko" ;;
        *.ko.zst) zstd -dcq "$file" > "$STAGE/lib/modules/$1.ko" ;;
        *.ko.gz) gzip -dc "$file" > "$STAGE/lib/modules/$1.ko" ;;
        *) cp "$file" "$STAGE/lib/modules/$1.ko" ;;
    esac
    echo "$1" >> "$ORDER"
}
for dep in $(modinfo -F depends "$SIMKO" | tr ',' ' '); do add_module "$dep"; done
cp "$SIMKO" "$STAGE/lib/modules/gpio-sim.ko"
echo gpio-sim >> "$ORDER"
add_module vfb
# load.list: one "module parameters..." line each, for /init's insmod
sed 's/^vfb$/vfb vfb_enable=1 videomemorysize=4194304/' "$ORDER" > "$STAGE/lib/modules/load.list"
rm -f "$ORDER"

(cd "$STAGE" && find . | cpio -o -H newc --quiet) | gzip -1 > "$OUT"
echo "initramfs: $OUT ($(du -k "$OUT" | cut -f1) KiB): $(tr '\n' ' ' < "$STAGE/lib/modules/load.list")"

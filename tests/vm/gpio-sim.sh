#!/bin/sh
# tests/vm/gpio-sim.sh KVER OUTDIR - build gpio-sim.ko out of tree for
# Debian's kernel KVER (e.g. 6.1.0-58-amd64), into OUTDIR/gpio-sim.ko.
#
# No stock Debian kernel enables CONFIG_GPIO_SIM (nor CONFIG_IRQ_SIM, which
# it needs), so the driver is taken from Debian's linux-source-6.1 tarball
# and built against linux-headers-KVER:
#   - kernel/irq/irq_sim.c is compiled into the same module;
#   - irq_sim.c calls handle_simple_irq(irq_to_desc(irq)), and irq_to_desc
#     is not exported to modules: generic_handle_irq(irq) does the same
#     lookup inside the kernel, so that call is rewritten with sed.
# The result is unsigned; the kernel (MODULE_SIG without _FORCE) loads it and
# only marks itself tainted. Kernel source is extracted into OUTDIR at build
# time and never committed. A second run with the module present does nothing.
set -eu

KVER=${1:?usage: gpio-sim.sh KVER OUTDIR}
OUT=${2:?usage: gpio-sim.sh KVER OUTDIR}
HDRS=/usr/src/linux-headers-$KVER
TARBALL=/usr/src/linux-source-6.1.tar.xz
SRCDIR=linux-source-6.1

if [ -f "$OUT/gpio-sim.ko" ] && [ "$OUT/gpio-sim.ko" -nt "$0" ]; then
    echo "gpio-sim: cached $OUT/gpio-sim.ko"
    exit 0
fi
[ -d "$HDRS" ] || { echo "gpio-sim: $HDRS missing (apt-get install linux-headers-$KVER)" >&2; exit 1; }
[ -f "$TARBALL" ] || { echo "gpio-sim: $TARBALL missing (apt-get install linux-source-6.1)" >&2; exit 1; }

mkdir -p "$OUT/src"
# only the three files the module needs; xz still reads the whole tarball
tar -xJf "$TARBALL" -C "$OUT/src" \
    "$SRCDIR/drivers/gpio/gpio-sim.c" \
    "$SRCDIR/drivers/gpio/gpiolib.h" \
    "$SRCDIR/kernel/irq/irq_sim.c"

B=$OUT/build
rm -rf "$B"
mkdir -p "$B"
# gpio-sim.c is renamed: a module made of several objects may not share
# its name with one of them
cp "$OUT/src/$SRCDIR/drivers/gpio/gpio-sim.c" "$B/gpio-sim-main.c"
cp "$OUT/src/$SRCDIR/drivers/gpio/gpiolib.h" "$B/gpiolib.h"
sed 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' \
    "$OUT/src/$SRCDIR/kernel/irq/irq_sim.c" > "$B/irq_sim.c"
if ! grep -q 'generic_handle_irq(irqnum);' "$B/irq_sim.c" || grep -q 'irq_to_desc' "$B/irq_sim.c"; then
    echo "gpio-sim: irq_sim.c did not take the irq_to_desc patch (source changed?)" >&2
    exit 1
fi
cat > "$B/Kbuild" <<'EOF'
obj-m := gpio-sim.o
gpio-sim-y := gpio-sim-main.o irq_sim.o
EOF

make -C "$HDRS" M="$B" modules > "$B/make.log" 2>&1 || { cat "$B/make.log" >&2; exit 1; }
# modpost only warns about a symbol the kernel does not export: the module
# would then fail to load in the VM, so stop here instead
if grep -i 'undefined' "$B/make.log" >&2; then
    echo "gpio-sim: the module needs symbols the kernel does not export" >&2
    exit 1
fi
cp "$B/gpio-sim.ko" "$OUT/gpio-sim.ko"
echo "gpio-sim: built $OUT/gpio-sim.ko for $KVER ($(modinfo -F vermagic "$OUT/gpio-sim.ko"))"

#!/usr/bin/env bash
# tests/install/run.sh - make install / make uninstall into a temporary
# DESTDIR, and the README's embedding example built against that install.
#
# usage: tests/install/run.sh OUTDIR     (make check-install sets the rest)
#
# Environment (from the Makefile): MAKE, CC, RUN_TARGET (qemu-user prefix of
# a cross build), SR_EXTRA_CFLAGS (the -fsanitize flags of a SANITIZE=1
# build), and the install's PREFIX BINDIR INCLUDEDIR LIBDIR PKGCONFIGDIR
# MANDIR DATADIR.
#
# Asserts, one "install: NAME PASS|FAIL (detail)" line each:
#   layout        every file lands where the Makefile says (bin, headers,
#                 both archives, both .pc files, man page, every scene), and
#                 no installed file names the DESTDIR
#   pc            pkg-config reads both .pc files; prefix and libdir are the
#                 install's, and a second install with another PREFIX is
#                 substituted (PREFIX/lib, or PREFIX/lib/TRIPLET when cross)
#   cli           the installed scanray renders an installed scene
#   man           tests/install/man_options.sh on the installed page
#   embed_float   the ```c block under "## Embedding the core" in README.md,
#                 extracted verbatim, plus tests/install/embed_main.c (the
#                 two functions the README leaves to the user, and a main),
#                 compiled with -std=c99 -Wall -Wextra -Wpedantic -Werror and
#                 `pkg-config --cflags --libs scanray` alone
#                 (PKG_CONFIG_LIBDIR and PKG_CONFIG_SYSROOT_DIR at DESTDIR),
#                 run on the installed soft_2x2.pov: every row arrives in
#                 order and the rows equal the installed CLI's image at the
#                 example's size byte for byte
#   embed_fixed   the same against scanray-fixed, equal to --math fixed
#   uninstall     make uninstall leaves no file and no scanray directory
# Exit 0 if all passed, 1 if any failed, 2 on a usage error.
set -uo pipefail

(( $# == 1 )) || { echo "usage: tests/install/run.sh OUTDIR" >&2; exit 2; }
for v in MAKE CC PREFIX BINDIR INCLUDEDIR LIBDIR PKGCONFIGDIR MANDIR DATADIR; do
    [[ -n "${!v:-}" ]] || { echo "install: \$$v is not set (run make check-install)" >&2; exit 2; }
done
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
read -r -a run_target <<< "${RUN_TARGET:-}"   # word-split on purpose
read -r -a extra_cflags <<< "${SR_EXTRA_CFLAGS:-}"
rm -rf "$1" && mkdir -p "$1" || exit 2
out=$(cd "$1" && pwd)
dest=$out/destdir
pass=0
fail=0
report() {   # NAME STATUS DETAIL
    if (( $2 == 0 )); then
        pass=$((pass + 1)); echo "install: $1 PASS${3:+ ($3)}"
    else
        fail=$((fail + 1)); echo "install: $1 FAIL (${3:-failed})"
    fi
}
make_() {    # make with the caller's O=, CROSS_COMPILE= ... (MAKEFLAGS), quietly
    "$MAKE" --no-print-directory -C "$root" "$@"
}

# ---- install -------------------------------------------------------------------
if ! make_ install DESTDIR="$dest" >"$out/install.log" 2>&1; then
    report layout 1 "make install failed: $(tail -n 3 "$out/install.log" | tr '\n' ' ')"
    echo "$pass passed, $fail failed"
    exit 1
fi

layout() {
    local f missing=() leaked
    for f in "$BINDIR/scanray" "$LIBDIR/libscanray.a" "$LIBDIR/libscanray_fixed.a" \
             "$PKGCONFIGDIR/scanray.pc" "$PKGCONFIGDIR/scanray-fixed.pc" "$MANDIR/man1/scanray.1"; do
        [[ -f "$dest$f" ]] || missing+=("$f")
    done
    [[ -x "$dest$BINDIR/scanray" ]] || missing+=("$BINDIR/scanray (executable)")
    for f in "$root"/include/scanray/*.h; do
        cmp -s "$f" "$dest$INCLUDEDIR/scanray/$(basename "$f")" || missing+=("$INCLUDEDIR/scanray/$(basename "$f")")
    done
    for f in "$root"/scenes/*.pov; do
        cmp -s "$f" "$dest$DATADIR/scenes/$(basename "$f")" || missing+=("$DATADIR/scenes/$(basename "$f")")
    done
    if (( ${#missing[@]} )); then
        why="missing or different: ${missing[*]}"; return 1
    fi
    leaked=$(grep -rlF -- "$dest" "$dest" 2>/dev/null | sed "s#^$dest##" | tr '\n' ' ')
    [[ -z "$leaked" ]] || { why="files naming the DESTDIR: $leaked"; return 1; }
    why="$(find "$dest" -type f | wc -l) files under $PREFIX"
}
why=""; layout; report layout $? "$why"

# pkg-config as a cross or sysroot user runs it: only our .pc files, every
# -I/-L prefixed with the sysroot
pc() { PKG_CONFIG_LIBDIR="$dest$PKGCONFIGDIR" PKG_CONFIG_PATH= PKG_CONFIG_SYSROOT_DIR="$dest" pkg-config "$@"; }
# the variables as written (pkgconf prefixes them with the sysroot too)
pcvar() { PKG_CONFIG_LIBDIR="$dest$PKGCONFIGDIR" PKG_CONFIG_PATH= pkg-config --variable="$1" "$2"; }
pc_check() {
    local p l f
    command -v pkg-config >/dev/null || { why="pkg-config missing (apt-get install pkg-config)"; return 1; }
    for p in scanray scanray-fixed; do
        pc --exists "$p" || { why="pkg-config does not read $p.pc: $(pc --print-errors --exists "$p" 2>&1 | head -n 1)"; return 1; }
        [[ "$(pcvar prefix "$p")" == "$PREFIX" ]] || { why="$p: prefix $(pcvar prefix "$p"), expected $PREFIX"; return 1; }
        [[ "$(pcvar libdir "$p")" == "$LIBDIR" ]] || { why="$p: libdir $(pcvar libdir "$p"), expected $LIBDIR"; return 1; }
        [[ "$(pc --modversion "$p")" == "$("${run_target[@]}" "$dest$BINDIR/scanray" --version | sed -n 's/^scanray \([^ ]*\).*/\1/p')" ]] \
            || { why="$p: version $(pc --modversion "$p") is not the CLI's"; return 1; }
    done
    f=$(pc --cflags scanray-fixed)
    [[ " $f " == *" -DSR_FIXED=1 "* && " $f " == *" -I$dest$INCLUDEDIR "* ]] || { why="scanray-fixed --cflags: $f"; return 1; }
    # another PREFIX, into a second DESTDIR: substituted, and libdir follows it
    env -u BINDIR -u INCLUDEDIR -u LIBDIR -u PKGCONFIGDIR -u MANDIR -u DATADIR \
        "$MAKE" --no-print-directory -C "$root" install DESTDIR="$out/destdir2" PREFIX=/opt/sr-test \
        >"$out/install2.log" 2>&1 || { why="make install PREFIX=/opt/sr-test failed"; return 1; }
    l=$(find "$out/destdir2" -name scanray.pc)
    [[ -n "$l" ]] || { why="PREFIX=/opt/sr-test: no scanray.pc installed"; return 1; }
    l=${l#"$out/destdir2"}
    case "$l" in
        /opt/sr-test/lib/pkgconfig/scanray.pc | /opt/sr-test/lib/*-*/pkgconfig/scanray.pc) ;;
        *) why="PREFIX=/opt/sr-test put scanray.pc at $l"; return 1 ;;
    esac
    p=$(PKG_CONFIG_LIBDIR="$out/destdir2$(dirname "$l")" PKG_CONFIG_PATH= pkg-config --variable=libdir scanray)
    [[ "$p" == "$(dirname "$(dirname "$l")")" && -f "$out/destdir2$p/libscanray.a" ]] \
        || { why="PREFIX=/opt/sr-test: libdir '$p' does not hold libscanray.a"; return 1; }
    [[ "$(PKG_CONFIG_LIBDIR="$out/destdir2$(dirname "$l")" PKG_CONFIG_PATH= pkg-config --variable=prefix scanray)" == /opt/sr-test ]] \
        || { why="PREFIX=/opt/sr-test: prefix not substituted"; return 1; }
    why="prefix $PREFIX, libdir $LIBDIR; PREFIX=/opt/sr-test -> libdir $p"
}
why=""; pc_check; report pc $? "$why"

cli() {
    "${run_target[@]}" "$dest$BINDIR/scanray" -q -W 32 -H 24 -o "$out/cli.ppm" \
        "$dest$DATADIR/scenes/soft_2x2.pov" 2>"$out/cli.err" \
        || { why="exit $?: $(head -n 1 "$out/cli.err")"; return 1; }
    [[ $(head -c 2 "$out/cli.ppm") == P6 ]] || { why="no PPM written"; return 1; }
}
why=""; cli; report cli $? "$why"

"$here/man_options.sh" "$dest$BINDIR/scanray" "$dest$MANDIR/man1/scanray.1" >"$out/man.log" 2>&1
r=$?
sed 's/^/    /' "$out/man.log"
report man $r "$(grep -c PASS "$out/man.log") of $(grep -c '^man:' "$out/man.log") checks"

# ---- the README's embedding example ----------------------------------------------
# the first ```c block after the "## Embedding the core" heading, verbatim
awk '/^## Embedding the core/ { sec = 1; next }
     sec && /^## / { exit }
     sec && !inblk && /^```c$/ { inblk = 1; next }
     inblk && /^```$/ { exit }
     inblk { print }' "$root/README.md" > "$out/embed.c"
ex_w=$(sed -n 's/^ *cfg\.width = \([0-9]*\);.*/\1/p' "$out/embed.c")
ex_h=$(sed -n 's/^ *cfg\.height = \([0-9]*\);.*/\1/p' "$out/embed.c")

embed() {   # PKG MATH
    local pkg=$1 math=$2 flags bin=$out/embed-$1 n r
    [[ -s "$out/embed.c" ]] || { why="no \`\`\`c block under '## Embedding the core' in README.md"; return 1; }
    [[ -n "$ex_w" && -n "$ex_h" ]] || { why="the example sets no cfg.width/cfg.height"; return 1; }
    flags=$(pc --cflags --libs "$pkg") || { why="pkg-config --cflags --libs $pkg failed"; return 1; }
    # shellcheck disable=SC2086  # pkg-config's flags are words
    $CC -std=c99 -Wall -Wextra -Wpedantic -Werror "${extra_cflags[@]}" -o "$bin" \
        "$out/embed.c" "$here/embed_main.c" $flags >"$out/embed-$pkg.cc" 2>&1 \
        || { why="$CC ... \$(pkg-config --cflags --libs $pkg): $(grep -m1 -E 'error|undefined' "$out/embed-$pkg.cc")"; return 1; }
    r=$("${run_target[@]}" "$bin" "$ex_w" "$ex_h" "$dest$DATADIR/scenes/soft_2x2.pov" "$out/embed-$pkg.rgb" 2>"$out/embed-$pkg.err")
    n=$?
    (( n == 0 )) || { why="the example exited $n ($r): $(head -n 1 "$out/embed-$pkg.err")"; return 1; }
    "${run_target[@]}" "$dest$BINDIR/scanray" -q --math "$math" -W "$ex_w" -H "$ex_h" -o "$out/cli-$math.ppm" \
        "$dest$DATADIR/scenes/soft_2x2.pov" 2>"$out/cli-$math.err" || { why="scanray --math $math failed"; return 1; }
    tail -c $((ex_w * ex_h * 3)) "$out/cli-$math.ppm" > "$out/cli-$math.rgb"
    cmp -s "$out/embed-$pkg.rgb" "$out/cli-$math.rgb" \
        || { why="$r, but its rows differ from scanray --math $math: $(cmp "$out/embed-$pkg.rgb" "$out/cli-$math.rgb" 2>&1 | head -n 1)"; return 1; }
    why="$r of ${ex_w}x$ex_h, equal to scanray --math $math byte for byte"
}
why=""; embed scanray float; report embed_float $? "$why"
why=""; embed scanray-fixed fixed; report embed_fixed $? "$why"

# ---- uninstall -----------------------------------------------------------------
uninstall() {
    local left
    make_ uninstall DESTDIR="$dest" >"$out/uninstall.log" 2>&1 || { why="make uninstall failed"; return 1; }
    left=$(find "$dest" \( -type f -o -type l \) | sed "s#^$dest##" | head -n 5 | tr '\n' ' ')
    [[ -z "$left" ]] || { why="left behind: $left"; return 1; }
    for d in "$INCLUDEDIR/scanray" "$DATADIR"; do
        [[ ! -e "$dest$d" ]] || { why="directory left: $d"; return 1; }
    done
    why="no file left"
}
why=""; uninstall; report uninstall $? "$why"

echo "$pass passed, $fail failed"
(( fail == 0 ))

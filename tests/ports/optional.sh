#!/bin/sh
# tests/ports/optional.sh FULL_CLI NOFB_CLI NOLEDS_CLI OUTDIR - the CLI
# built without an optional device port (SR_PORTS=gpiod: no linux-fb;
# SR_PORTS=linux-fb: no gpiod):
#   it renders the same bytes as the full build,
#   the option of the missing port is refused with exit status 2 and a
#   message saying it was not built, and the output file is left alone,
#   the option of the port it has is still accepted (sim LEDs; --fb is
#   checked only for being refused, a device is not needed for that).
# Last line: "N passed, M failed".
set -u
full=$1 nofb=$2 noleds=$3 out=$4
scene=scenes/soft_2x2.pov
pass=0 fail=0
ok()  { echo "ports: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "ports: FAIL: $*"; fail=$((fail + 1)); }
rm -rf "$out" && mkdir -p "$out" || exit 2
run="${RUN_TARGET:-}"

# shellcheck disable=SC2086
$run "$full" -W 32 -H 24 -q -o "$out/full.ppm" "$scene" || bad "full build: render failed"
for b in nofb noleds; do
    eval cli=\$$b
    # shellcheck disable=SC2086
    if $run "$cli" -W 32 -H 24 -q -o "$out/$b.ppm" "$scene" && cmp -s "$out/full.ppm" "$out/$b.ppm"; then
        ok "$b build renders the full build's bytes"
    else
        bad "$b build: render failed or differs from the full build"
    fi
done

# refused NAME CLI OPTION ARG WANT - exit 2, WANT on stderr, output untouched
refused() {
    echo keep >"$out/$1.keep"
    # shellcheck disable=SC2086
    $run "$2" -W 8 -H 8 -q "$3" "$4" -o "$out/$1.keep" "$scene" 2>"$out/$1.err"
    st=$?
    if [ $st -eq 2 ] && grep -q "$5" "$out/$1.err" && [ "$(cat "$out/$1.keep")" = keep ]; then
        ok "$1: $3 refused: $(head -n 1 "$out/$1.err")"
    else
        bad "$1: $3: status $st (want 2), stderr: $(head -n 2 "$out/$1.err"), want '$5', output kept: $(cat "$out/$1.keep" | head -c 8)"
    fi
}
refused nofb "$nofb" --fb /dev/fb0 "^scanray: --fb: framebuffer support was not built into this scanray$"
refused noleds "$noleds" --leds sim "^scanray: --leds: LED support was not built into this scanray$"

# the port each one kept still works
# shellcheck disable=SC2086
if $run "$nofb" -W 8 -H 8 -q --leds "sim:$out/leds.log" -o "$out/nofb-leds.ppm" "$scene" &&
   grep -q '^done=1$' "$out/leds.log"; then
    ok "nofb build: --leds sim still logs done=1"
else
    bad "nofb build: --leds sim did not work: $(cat "$out/leds.log" 2>/dev/null | tr '\n' ' ')"
fi
# shellcheck disable=SC2086
$run "$noleds" -W 8 -H 8 -q --fb /nonexistent/fb -o "$out/noleds-fb.ppm" "$scene" 2>"$out/noleds-fb.err"
if grep -q '/nonexistent/fb' "$out/noleds-fb.err" && ! grep -q 'not built' "$out/noleds-fb.err"; then
    ok "noleds build: --fb still tries the device: $(head -n 1 "$out/noleds-fb.err")"
else
    bad "noleds build: --fb: $(head -n 2 "$out/noleds-fb.err")"
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

#!/bin/sh
# port/template/check.sh HOST_CLI IMAGE... - run each template image (on the
# host) and check what its "display" received:
#   the bytes equal `scanray --math fixed --format rgb565` at the same size
#   (the band height and the number of buffers change nothing), and
#   the display got ceil(H / band_rows) bands (a short last band included).
# Last line: "N passed, M failed"; exit status 1 if any failed.
# Environment (from port.mk): SR_TPL_W, SR_TPL_H, SR_TPL_SCENE.
set -u
cli=$1
shift
W=${SR_TPL_W:-160} H=${SR_TPL_H:-120} scene=${SR_TPL_SCENE:-scenes/soft_2x2.pov}
pass=0 fail=0
ok()  { echo "template: PASS: $*"; pass=$((pass + 1)); }
bad() { echo "template: FAIL: $*"; fail=$((fail + 1)); }
kv()  { sed -n "s/^$2=//p" "$1" | head -n 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-tpl.XXXXXX") || exit 2

if ! "$cli" --math fixed --format rgb565 -W "$W" -H "$H" -q -o "$tmp/ref.rgb565" "$scene" 2>"$tmp/ref.err"; then
    bad "host CLI render failed: $(cat "$tmp/ref.err")"
fi
want_bytes=$((W * H * 2))

for img; do
    name=$(basename "$img")
    "$img" >"$tmp/$name.rgb565" 2>"$tmp/$name.txt"
    st=$?
    if [ $st -ne 0 ]; then
        bad "$name: exit status $st: $(grep -v = "$tmp/$name.txt" | head -n 3)"
        continue
    fi
    got=$(wc -c <"$tmp/$name.rgb565")
    if [ "$got" -ne "$want_bytes" ]; then
        bad "$name: the display received $got bytes, want $want_bytes (${W}x$H RGB565)"
    elif cmp -s "$tmp/ref.rgb565" "$tmp/$name.rgb565"; then
        ok "$name (band_rows=$(kv "$tmp/$name.txt" band_rows) buffers=$(kv "$tmp/$name.txt" band_buffers)): display bytes equal host --math fixed --format rgb565"
    else
        bad "$name: display bytes differ from host --math fixed --format rgb565: $(cmp "$tmp/ref.rgb565" "$tmp/$name.rgb565" 2>&1 | head -n 1)"
    fi
    rows=$(kv "$tmp/$name.txt" band_rows) bands=$(kv "$tmp/$name.txt" bands)
    if [ -n "$rows" ] && [ "$rows" -gt 0 ] && [ "$bands" = $(((H + rows - 1) / rows)) ]; then
        ok "$name: $bands bands of $rows rows for $H rows"
    else
        bad "$name: bands=$bands for band_rows=$rows and $H rows (want ceil(H / band_rows))"
    fi
done

if [ $fail -eq 0 ]; then rm -rf "$tmp"; else echo "template: outputs kept in $tmp"; fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

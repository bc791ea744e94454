#!/bin/sh
# port/template/size.sh IMAGE - the image's sections and the memory it
# reports: text + data is what goes to flash on a board; bss holds the
# core's block (of which memory_used is used) and the band buffers. The
# stack is not measured on the host (a board paints and measures it, as
# port/cortex-m does).
set -u
img=$1
tmp=$(mktemp) || exit 2
trap 'rm -f "$tmp"' EXIT
"$img" >/dev/null 2>"$tmp" || { echo "$img: run failed: $(grep -v = "$tmp" | head -n 2)"; exit 1; }
kv() { sed -n "s/^$1=//p" "$tmp" | head -n 1; }
set -- $("${SIZE:-size}" "$img" | awk 'NR == 2 { print $1, $2, $3 }')
printf '%-34s %7s %6s %7s %7s %6s %6s %6s\n' image text data bss flash block used bands
printf '%-34s %7d %6d %7d %7d %6d %6d %6s\n' "$img" "$1" "$2" "$3" $(($1 + $2)) \
    "$(kv block_size)" "$(kv memory_used)" "$(kv band_buffers)x$(kv band_bytes)"
echo "(bytes; flash = text+data; bss holds the block and the band buffers; 'bands' = buffers x bytes each)"

#!/usr/bin/env bash
# render_previews.sh - render every scene in scenes/ with POV-Ray 3.7 at
# 320x240 (no antialiasing, default sRGB file gamma, one thread) and write
# scenes/NAME.png next to it. Prints POV-Ray's trace and wall time per scene and any
# warning lines POV-Ray printed.
#
# usage: tests/tools/render_previews.sh [SCENE.pov ...]   (default: all scenes)
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
command -v povray >/dev/null || { echo "render_previews: povray not found (apt-get install povray)" >&2; exit 2; }
command -v pnmtopng >/dev/null || { echo "render_previews: pnmtopng not found (apt-get install netpbm)" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if (( $# == 0 )); then set -- "$root"/scenes/*.pov; fi
for scene in "$@"; do
    name=$(basename "$scene" .pov)
    log="$tmp/$name.log"
    t0=$(date +%s.%N)
    if ! povray -D -A +W320 +H240 +FP +WT1 +O"$tmp/$name.ppm" "$scene" >"$log" 2>&1; then
        echo "render_previews: povray failed on $scene:" >&2
        tail -20 "$log" >&2
        exit 1
    fi
    wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    pnmtopng -compression 9 "$tmp/$name.ppm" > "$(dirname "$scene")/$name.png" 2>/dev/null
    t=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$log")
    printf '%-16s trace %6s s  wall %5s s  png %6d bytes\n' "$name" "$t" "$wall" "$(stat -c %s "$(dirname "$scene")/$name.png")"
    # POV-Ray's warnings ("Parse Warning", "Possible Parse Error"), not the banner
    grep -iE 'warning|possible parse error' "$log" | grep -v 'Stream to console' | sed 's/^/    /' || true
done

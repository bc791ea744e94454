#!/usr/bin/env bash
# gen_many_spheres.sh - write the literal expansion of scenes/many_spheres.pov:
# its header as it is, then the 24 x 22 = 528 spheres its #while loop makes,
# written out one per line. The numbers come from the scene's own generator
# (a Lehmer generator mod the prime 16381, multiplier 123, seed 2024, seven
# draws a sphere) and every coordinate is a multiple of 1/1024, printed as
# its exact decimal, so the expansion is the same scene to the last bit in
# float, Q16.16 and POV-Ray's doubles (tests/cli compares the renders).
#
# usage: tests/tools/gen_many_spheres.sh [OUTFILE]   (default: stdout)
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
scene=$root/scenes/many_spheres.pov
NX=24          # spheres across (x), 0.5 units apart
NZ=22          # rows in depth (z), 0.5 units apart

S=2024
# rnd N: step the generator, set R to S mod N (as the scene's Step() and mod)
rnd() {
    S=$(( (S * 123) % 16381 ))
    R=$(( S % $1 ))
}
# k1024 VAR N: set VAR to N/1024 as an exact decimal (N may be negative)
k1024() {
    local n=$2 sign="" frac
    if (( n < 0 )); then sign="-"; n=$(( -n )); fi
    printf -v frac '%010d' $(( (n % 1024) * 9765625 ))    # 1/1024 = 9765625e-10
    frac=${frac%%+(0)}
    if [[ -z $frac ]]; then printf -v "$1" '%s%d' "$sign" $(( n / 1024 ))
    else printf -v "$1" '%s%d.%s' "$sign" $(( n / 1024 )) "$frac"; fi
}
shopt -s extglob

emit() {
    # the header: everything before the field's loop
    sed '/^\/\/ ---- the field/,$d' "$scene"
    echo "// ---- the field, expanded by tests/tools/gen_many_spheres.sh"
    local i j x z r cr cg cb fin X Z Rs CR CG CB
    for (( j = 0; j < NZ; j++ )); do
        for (( i = 0; i < NX; i++ )); do
            rnd 205; x=$(( i * 512 - 5888 + R - 102 ))     # in 1/1024: i*0.5 - 5.75 + jitter
            rnd 205; z=$(( j * 512 - 2048 + R - 102 ))
            rnd 112; r=$(( 113 + R ))
            rnd 820; cr=$(( 154 + R ))
            rnd 820; cg=$(( 154 + R ))
            rnd 820; cb=$(( 154 + R ))
            rnd 3;   if (( R == 0 )); then fin=Matte; else fin=Shiny; fi
            k1024 X $x; k1024 Z $z; k1024 Rs $r; k1024 CR $cr; k1024 CG $cg; k1024 CB $cb
            printf 'sphere { <%s, %s, %s>, %s pigment { color rgb <%s, %s, %s> } finish { %s } }\n' \
                "$X" "$Rs" "$Z" "$Rs" "$CR" "$CG" "$CB" "$fin"
        done
    done
}

if (( $# > 0 )); then emit > "$1"; else emit; fi

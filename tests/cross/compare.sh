#!/usr/bin/env bash
# tests/cross/compare.sh HOST_SCANRAY PSNR OUTDIR "RUN_TARGET" CROSS_SCANRAY
# Renders every bundled scene with the x86-64 build and with a cross build
# (under qemu-user): fixed-point output must be byte-identical, float output
# within 8 levels per channel (no -ffast-math, contraction off).
set -u
host=$1
psnr=$2
out=$3
run=$4
cross=$5
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
pass=0
fail=0
arch=$(basename "$(dirname "$(dirname "$cross")")")
# the bundled scenes, and the noise patterns and the orthographic camera
# (tests/parity/noise: the noise is integer arithmetic in fixed point, so
# the same bytes here too)
for scene in "$here"/../../scenes/*.pov "$here"/../parity/noise/{marble,turbulence,wood,agate,orthographic}.pov; do
    name=$(basename "$scene" .pov)
    [[ "$scene" == */parity/noise/* ]] && name=noise_$name
    for math in fixed float; do
        a="$out/$name.$math.host.ppm"
        b="$out/$name.$math.cross.ppm"
        # shellcheck disable=SC2086
        if ! "$host" -q -W 160 -H 120 --math $math -o "$a" "$scene" ||
           ! $run "$cross" -q -W 160 -H 120 --math $math -o "$b" "$scene"; then
            echo "cross: $arch $name $math FAIL (render failed)"
            fail=$((fail + 1))
            continue
        fi
        res=$("$psnr" "$a" "$b")
        maxdiff=$(sed -E 's/.*maxdiff=([0-9]+).*/\1/' <<<"$res")
        if [ $math = fixed ] && cmp -s "$a" "$b"; then
            echo "cross: $arch $name fixed PASS (byte-identical)"
            pass=$((pass + 1))
        elif [ $math = float ] && [ "$maxdiff" -le 8 ]; then
            echo "cross: $arch $name float PASS ($res)"
            pass=$((pass + 1))
        else
            echo "cross: $arch $name $math FAIL ($res)"
            fail=$((fail + 1))
        fi
    done
done
# budgets (src/plan.c): the same settings on both architectures in both
# maths, and fixed-point bytes identical
for nb in soft_16x16:300000 dof_near:2000000 reflect:100000; do
    name=${nb%%:*} budget=${nb#*:}
    scene=$here/../../scenes/$name.pov
    for math in fixed float; do
        a="$out/$name.$math.budget.host.ppm"
        b="$out/$name.$math.budget.cross.ppm"
        # shellcheck disable=SC2086
        if ! "$host" -q --stats -W 160 -H 120 --budget-rays "$budget" --math $math -o "$a" "$scene" 2>"$a.stats" ||
           ! $run "$cross" -q --stats -W 160 -H 120 --budget-rays "$budget" --math $math -o "$b" "$scene" 2>"$b.stats"; then
            echo "cross: $arch $name $math budget FAIL (render failed)"
            fail=$((fail + 1))
            continue
        fi
        sa=$(grep -E '^(worst_rays|budget_[a-z_]+)=' "$a.stats" | tr '\n' ' ')
        sb=$(grep -E '^(worst_rays|budget_[a-z_]+)=' "$b.stats" | tr '\n' ' ')
        if [ -z "$sa" ] || [ "$sa" != "$sb" ]; then
            echo "cross: $arch $name $math budget FAIL (settings: host $sa; cross $sb)"
            fail=$((fail + 1))
        elif [ $math = fixed ] && ! cmp -s "$a" "$b"; then
            echo "cross: $arch $name fixed budget FAIL (bytes differ)"
            fail=$((fail + 1))
        else
            echo "cross: $arch $name $math budget PASS (same settings: $sa)"
            pass=$((pass + 1))
        fi
    done
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]

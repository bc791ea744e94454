#!/usr/bin/env bash
# tests/fixed/run.sh SCANRAY PSNR OUTDIR - the numerical hard cases, in float
# and in fixed point:
#   - fixed vs float on every bundled scene (>= 40 dB, >= 38 dB with focal blur)
#   - fixed vs float on the area-light parity scenes, tests/parity/area (>= 40 dB)
#   - fixed vs float on tests/parity/directives/functions.pov (>= 40 dB)
#   - fixed vs float on tests/parity/optics (transparency, clock, fog; >= 40 dB)
#   - fixed vs float on tests/parity/patterns (>= 45 dB, 33 with a far plane);
#     a pattern fixed point cannot evaluate is refused at load
#   - range: the balls scene scaled x100 and x0.01 (fixed within 35 dB of float)
#   - a scene fixed point cannot represent fails at load, naming value and line
#   - shadow acne at grazing light on a sphere, a plane and a box, both maths
#   - degenerate input: defined behaviour or a clear error, both maths
#   - issue 9: scenes that overflowed fixed point: close to float, or refused
# Prints one line per case and "N passed, M failed" last; exit 1 on failure.
set -u
sr=$1
psnr=$2
out=$3
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
run=${RUN_TARGET:-}
mkdir -p "$out"
pass=0
fail=0
ok() { pass=$((pass + 1)); echo "fixed: $1 PASS${2:+ ($2)}"; }
bad() { fail=$((fail + 1)); echo "fixed: $1 FAIL${2:+ ($2)}"; }

# render NAME MATH SCENE [args...] -> $out/NAME.ppm; returns scanray's status
render() {
    local name=$1 math=$2 scene=$3
    shift 3
    # shellcheck disable=SC2086
    $run "$sr" -q --math "$math" -o "$out/$name.ppm" "$@" "$scene" 2>"$out/$name.err"
}

# psnr_at_least NAME A B MIN
psnr_at_least() {
    local name=$1 a=$2 b=$3 min=$4 line
    # shellcheck disable=SC2086
    line=$($run "$psnr" "$a" "$b" 2>&1)
    if $run "$psnr" --min "$min" "$a" "$b" >/dev/null 2>&1; then
        ok "$name" "$line, min $min"
    else
        bad "$name" "$line, min $min"
    fi
}

# ---- fixed vs float on every bundled scene --------------------------------
for scene in "$top"/scenes/*.pov; do
    name=$(basename "$scene" .pov)
    min=40
    grep -qE '^\s*aperture' "$scene" && min=38
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" $min
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done

# ---- fixed vs float on the area-light parity scenes (issue 8 points 2-4) ---
for scene in "$top"/tests/parity/area/*.pov; do
    name=area.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done

# ---- fixed vs float on the optics parity scenes (transparency, clock) ------
for scene in "$top"/tests/parity/optics/*.pov; do
    name=optics.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done

# ---- fixed vs float on the built-in functions' parity scene (issue 14) -----
# mod/div/int/floor/ceil are exact in both maths; the series (trig, exp, ln,
# vector functions) keep fixed point's picture within its 40 dB bar
for scene in "$top"/tests/parity/directives/functions.pov; do
    name=directives.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done
# ---- csg (tests/parity/csg): fixed vs float >= 40 dB; and a union is its
# children: the union scene gives the same bytes as its objects written
# out one by one, in each math
for scene in "$top"/tests/parity/csg/*.pov; do
    name=csg.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" -W 320 -H 240 && render "$name.fixed" fixed "$scene" -W 320 -H 240; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done
csg_u=$out/csg_union.pov
csg_f=$out/csg_flat.pov
printf '%s\n' 'camera { location <0, 2, -6> look_at <0, 0.5, 0> }' 'light_source { <5, 8, -6> rgb 1 }' \
    'plane { y, 0 pigment { rgb 0.8 } }' '#declare B = sphere { 0, 0.5 finish { phong 0.6 } }' \
    'union { object { B translate -x } object { B pigment { rgb <0,0,1> } translate x }' \
    '  box { -0.3, 0.3 pigment { rgb <0, 1, 0> } rotate 30*y } pigment { rgb <1, 0, 0> }' \
    '  rotate y*20 translate <0, 0.5, 0.5> }' > "$csg_u"
printf '%s\n' 'camera { location <0, 2, -6> look_at <0, 0.5, 0> }' 'light_source { <5, 8, -6> rgb 1 }' \
    'plane { y, 0 pigment { rgb 0.8 } }' \
    'sphere { 0, 0.5 finish { phong 0.6 } translate -x rotate y*20 translate <0, 0.5, 0.5> }' \
    'sphere { 0, 0.5 finish { phong 0.6 } pigment { rgb <0,0,1> } translate x rotate y*20 translate <0, 0.5, 0.5> }' \
    'box { -0.3, 0.3 pigment { rgb <0, 1, 0> } rotate 30*y rotate y*20 translate <0, 0.5, 0.5> }' > "$csg_f"
for math in float fixed; do
    if render "csg_union.$math" $math "$csg_u" -W 160 -H 120 && render "csg_flat.$math" $math "$csg_f" -W 160 -H 120; then
        if cmp -s "$out/csg_union.$math.ppm" "$out/csg_flat.$math.ppm"; then
            ok "csg-union-is-its-children-$math"
        else
            bad "csg-union-is-its-children-$math" "the union and its objects written out differ"
        fi
    else
        bad "csg-union-is-its-children-$math" "render failed: $(cat "$out/csg_union.$math.err" "$out/csg_flat.$math.err")"
    fi
done
# ---- patterns (tests/parity/patterns): fixed vs float. The scenes whose
# floor is a bounded box: >= 45 dB. Those with an infinite patterned plane
# (checker, hexagon, modifiers): >= 33 dB -- at the horizon a pixel covers
# many squares and which one its centre lands on depends on the hit point's
# last bits (Q16.16 there is 2^-16 of ~10^3 units), so those pixels differ
# by a whole colour; everything nearer agrees.
for scene in "$top"/tests/parity/patterns/*.pov; do
    name=patterns.$(basename "$scene" .pov)
    min=45
    grep -q '^plane' "$scene" && min=33
    if render "$name.float" float "$scene" -W 320 -H 240 && render "$name.fixed" fixed "$scene" -W 320 -H 240; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" $min
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done
# ---- noise (tests/parity/noise): fixed vs float, >= 38 dB. The noise is
# Q16.16 inside (its lattice cell and fraction exact from the 64-bit point);
# the default bozo map's hard steps turn its last-bit differences into whole
# colours on a few hundred pixels (measured 39.9 dB on turbulence.pov, 40.9 on
# generator.pov, 45-50 on the others, 71.6 on orthographic.pov).
for scene in "$top"/tests/parity/noise/*.pov; do
    name=noise.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" -W 320 -H 240 && render "$name.fixed" fixed "$scene" -W 320 -H 240; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 38
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done

# a pattern whose folded transform leaves what fixed point evaluates (a
# scale under 1/256: |M| > 256) is refused at load at the scale's
# line:col; float renders it. A pattern of scale 0.01 on a plane seen to the
# horizon (q up to ~10^6: only 64 bits hold it) renders in both maths.
pat_small=$out/pattern_small.pov
printf '%s\n' 'camera { location <0, 1, -3> look_at 0 }' 'light_source { <2, 5, -3> rgb 1 }' \
    'plane { y, 0 pigment { checker rgb 1, rgb 0 scale 0.001 } }' > "$pat_small"
if render pattern_small.fixed fixed "$pat_small" -W 32 -H 24; then
    bad "pattern-range-refused" "fixed point rendered a pattern scaled by 0.001"
elif grep -q 'pattern_small.pov:3:45: pattern transform out of range' "$out/pattern_small.fixed.err"; then
    ok "pattern-range-refused" "$(cat "$out/pattern_small.fixed.err")"
else
    bad "pattern-range-refused" "$(cat "$out/pattern_small.fixed.err")"
fi
if render pattern_small.float float "$pat_small" -W 32 -H 24; then
    ok "pattern-range-float"
else
    bad "pattern-range-float" "$(cat "$out/pattern_small.float.err")"
fi
pat_far=$out/pattern_far.pov
printf '%s\n' 'camera { location <0, 1, -3> look_at <0, 0.9, 0> }' 'light_source { <2, 5, -3> rgb 1 }' \
    'plane { y, 0 pigment { gradient x color_map { [0 rgb 1] [1 rgb 0] } scale 0.01 } }' > "$pat_far"
if render pattern_far.fixed fixed "$pat_far" -W 64 -H 48 && render pattern_far.float float "$pat_far" -W 64 -H 48; then
    ok "pattern-far-plane"
else
    bad "pattern-far-plane" "$(cat "$out/pattern_far.fixed.err" "$out/pattern_far.float.err")"
fi

# ---- range: the same picture at x1, x100, x0.01 ----------------------------
for s in 1 100 0.01; do
    sed "s/^#declare S = 1;/#declare S = $s;/" "$here/scenes/balls_scaled.pov" > "$out/balls_x$s.pov"
    if render "balls_x$s.float" float "$out/balls_x$s.pov" && render "balls_x$s.fixed" fixed "$out/balls_x$s.pov"; then
        psnr_at_least "range-x$s" "$out/balls_x$s.fixed.ppm" "$out/balls_x$s.float.ppm" 35
    else
        bad "range-x$s" "render failed: $(cat "$out/balls_x$s.fixed.err")"
    fi
done
# the scaled scenes are the same picture (float against float)
psnr_at_least "range-same-picture-x100" "$out/balls_x100.float.ppm" "$out/balls_x1.float.ppm" 35
psnr_at_least "range-same-picture-x0.01" "$out/balls_x0.01.float.ppm" "$out/balls_x1.float.ppm" 35

# ---- unrepresentable: a clear error, never a garbage picture --------------
printf '#version 3.7;\ncamera { location <0, 2, -5> look_at 0 }\nlight_source { <0, 20000, 0> color rgb 1 }\nsphere { 0, 1 }\n' \
    > "$out/huge.pov"
if render huge.fixed fixed "$out/huge.pov"; then
    bad "unrepresentable-value" "fixed point rendered a light at y = 20000"
elif grep -q "huge.pov:3:20: number 20000 out of range (fixed point holds |x| <= 16383)" "$out/huge.fixed.err"; then
    ok "unrepresentable-value" "$(cat "$out/huge.fixed.err")"
else
    bad "unrepresentable-value" "message: $(cat "$out/huge.fixed.err")"
fi
render huge.float float "$out/huge.pov" && ok "unrepresentable-value-float-renders" \
    || bad "unrepresentable-value-float-renders" "$(cat "$out/huge.float.err")"
printf '#version 3.7;\ncamera { location <0, 2, -5000> look_at 0 }\nsphere { 0, 1000 }\nsphere { <0, 1200, 0>, 0.0001 }\n' \
    > "$out/tiny.pov"
if render tiny.fixed fixed "$out/tiny.pov"; then
    bad "unrepresentable-tiny" "fixed point rendered a 0.0001 sphere beside a 1000 one"
elif grep -qE "tiny.pov:4:1: .*too small" "$out/tiny.fixed.err"; then
    ok "unrepresentable-tiny" "$(cat "$out/tiny.fixed.err")"
else
    bad "unrepresentable-tiny" "message: $(cat "$out/tiny.fixed.err")"
fi

# ---- shadow acne at grazing light: the image equals its shadowless twin ----
acne() {
    local kind=$1 ly=$2 obj=$3 math
    for math in float fixed; do
        sed -e "s|OBJECT|$obj|" -e "s|LIGHT_Y|$ly|" -e "s|SHADOWLESS||" "$here/scenes/grazing.pov" > "$out/acne_$kind.pov"
        sed -e "s|OBJECT|$obj|" -e "s|LIGHT_Y|$ly|" -e "s|SHADOWLESS|shadowless|" "$here/scenes/grazing.pov" > "$out/acne_${kind}_twin.pov"
        if render "acne_$kind.$math" $math "$out/acne_$kind.pov" && render "acne_${kind}_twin.$math" $math "$out/acne_${kind}_twin.pov" &&
            cmp -s "$out/acne_$kind.$math.ppm" "$out/acne_${kind}_twin.$math.ppm"; then
            ok "acne-$kind-$math" "identical to the shadowless twin"
        else
            bad "acne-$kind-$math" "$($run "$psnr" "$out/acne_$kind.$math.ppm" "$out/acne_${kind}_twin.$math.ppm" 2>&1)"
        fi
    done
}
acne sphere 0 'sphere { 0, 1 pigment { rgb 1 } }'
acne plane 1 'plane { y, 0 pigment { rgb 1 } }'
acne box 1.5 'box { <-1, -0.5, -1>, <1, 0.5, 1> pigment { rgb 1 } }'
# the shapes (shape*.c): a closed cylinder and cone decide their own shadow
# exactly (convex solids), a disc and a triangle never shadow themselves
acne cylinder 0.5 'cylinder { <0, -0.5, 0>, <0, 0.5, 0>, 1 pigment { rgb 1 } }'
acne cone 0.5 'cone { <0, -0.5, 0>, 1, <0, 0.5, 0>, 0.3 pigment { rgb 1 } }'
acne disc 1 'disc { 0, y, 1.5 pigment { rgb 1 } }'
acne triangle 1 'triangle { <-1.5, 0, -1>, <1.5, 0, -1>, <0, 0, 1.5> pigment { rgb 1 } }'

# ---- the shapes' parity scenes: fixed vs float (issue 14) ------------------
for scene in "$top"/tests/parity/shapes/*.pov; do
    name=shapes.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done
# a cone far flatter than long: its quadric leaves Q16.16, refused at load
# in fixed point, rendered in float
printf '#version 3.7;\ncamera { location <0, 2, -5> look_at 0 }\nlight_source { <2, 5, -3> rgb 1 }\ncone { 0, 4, <0, 0.01, 0>, 0 }\n' \
    > "$out/flat_cone.pov"
if render flat_cone.fixed fixed "$out/flat_cone.pov"; then
    bad "cone-too-flat" "fixed point rendered a cone of slope 400"
elif grep -q "flat_cone.pov:4:1: cone or cylinder too flat for fixed point" "$out/flat_cone.fixed.err"; then
    ok "cone-too-flat" "$(cat "$out/flat_cone.fixed.err")"
else
    bad "cone-too-flat" "message: $(cat "$out/flat_cone.fixed.err")"
fi
render flat_cone.float float "$out/flat_cone.pov" && ok "cone-too-flat-float-renders" \
    || bad "cone-too-flat-float-renders" "$(cat "$out/flat_cone.float.err")"

# area_illumination sums a row of n2 samples at the light's full colour
# before their mean: a bright 16x16 light must be refused, not overflow
printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { location <0, 2, -5> look_at 0 }\nlight_source { <0, 5, 0> rgb 900 area_light x, z, 16, 16 area_illumination }\nsphere { 0, 1 pigment { rgb 1 } }\n' \
    > "$out/ai_bright.pov"
if render ai_bright.fixed fixed "$out/ai_bright.pov"; then
    bad "area-illumination-row-range" "fixed point rendered a row sum past Q16.16"
elif grep -q "ai_bright.pov:4:1: colours too bright for fixed point: area_illumination" "$out/ai_bright.fixed.err"; then
    ok "area-illumination-row-range" "$(grep -v warning "$out/ai_bright.fixed.err" | head -1)"
else
    bad "area-illumination-row-range" "message: $(cat "$out/ai_bright.fixed.err")"
fi

# ---- degenerate input -----------------------------------------------------
# expect_error NAME SCENE-TEXT PATTERN: both maths fail with exit 2 and the message
expect_error() {
    local name=$1 text=$2 pat=$3 math rc
    printf '%s\n' "$text" > "$out/$name.pov"
    for math in float fixed; do
        render "$name.$math" $math "$out/$name.pov"
        rc=$?
        if [ $rc -eq 2 ] && grep -qE "$pat" "$out/$name.$math.err"; then
            ok "$name-$math" "$(head -c 120 "$out/$name.$math.err")"
        else
            bad "$name-$math" "exit $rc: $(cat "$out/$name.$math.err")"
        fi
    done
}
expect_error look-at-location 'camera { location <1, 2, 3> look_at <1, 2, 3> }' 'look_at equals its location'
# looking straight down with the default sky is POV-Ray's warning, not an
# error (below: it renders as sky z); with right along the view too, refused
expect_error sky-parallel 'camera { location <0, 5, 0> right <0, 2, 0> look_at <0, 0, 0> }' 'sky and right are both parallel'
expect_error zero-normal 'plane { <0, 0, 0>, 1 }' 'plane normal must not be zero'
expect_error focal-at-camera 'camera { location <0, 1, -5> look_at 0 aperture 1 blur_samples 4 focal_point <0, 1, -5> } sphere { 0, 1 }' 'focal_point is at the camera'
expect_error zero-right 'camera { right 0 }' 'must not be zero'

# expect_same NAME A-TEXT B-TEXT: both maths render A and B to the same bytes
expect_same() {
    local name=$1 a=$2 b=$3 math
    printf '%s\n' "$a" > "$out/$name.a.pov"
    printf '%s\n' "$b" > "$out/$name.b.pov"
    for math in float fixed; do
        if render "$name.a.$math" $math "$out/$name.a.pov" -W 80 -H 60 --stats &&
            render "$name.b.$math" $math "$out/$name.b.pov" -W 80 -H 60 --stats &&
            cmp -s "$out/$name.a.$math.ppm" "$out/$name.b.$math.ppm" &&
            [ "$(grep shadow_rays= "$out/$name.a.$math.err")" = "$(grep shadow_rays= "$out/$name.b.$math.err")" ]; then
            ok "$name-$math" "same bytes, $(grep shadow_rays= "$out/$name.a.$math.err")"
        else
            bad "$name-$math" "$(grep shadow_rays= "$out/$name.a.$math.err" "$out/$name.b.$math.err" | tr '\n' ' ')"
        fi
    done
}
base='camera { location <0, 2, -6> look_at <0, 1, 0> } plane { y, 0 pigment { rgb 1 } } sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.5, 0.2> } }'
expect_same zero-size-area "$base light_source { <-3, 6, -3> color rgb 1 area_light <0, 0, 0>, <0, 0, 0>, 8, 8 }" \
    "$base light_source { <-3, 6, -3> color rgb 1 }"
expect_same one-by-one-area "$base light_source { <-3, 6, -3> color rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 1, 1 }" \
    "$base light_source { <-3, 6, -3> color rgb 1 }"
expect_same aperture-zero "camera { location <0, 2, -6> look_at <0, 1, 0> aperture 0 blur_samples 16 } plane { y, 0 pigment { rgb 1 } } light_source { <-3, 6, -3> color rgb 1 }" \
    "camera { location <0, 2, -6> look_at <0, 1, 0> } plane { y, 0 pigment { rgb 1 } } light_source { <-3, 6, -3> color rgb 1 }"
down='plane { y, 0 pigment { rgb 1 } } sphere { <1, 1, 0.5>, 1 pigment { rgb <1, 0.5, 0.2> } } light_source { <-3, 6, -3> color rgb 1 }'
expect_same straight-down-is-sky-z "camera { location <0, 5, 0> look_at 0 } $down" \
    "camera { location <0, 5, 0> look_at 0 sky z } $down"
# the camera inside a sphere sees its inside, lit by a light inside it
printf '%s\n' 'camera { location 0 look_at z } light_source { <0, 0.5, 0> color rgb 1 } sphere { 0, 2 pigment { rgb 1 } }' > "$out/inside.pov"
for math in float fixed; do
    if render "inside.$math" $math "$out/inside.pov" -W 40 -H 30; then
        # an inside wall lit from inside: no pixel is black
        if python3 - "$out/inside.$math.ppm" <<'EOF'
import sys
d = open(sys.argv[1], 'rb').read()
px = d[d.index(b'255\n') + 4:]
sys.exit(0 if min(px) > 0 else 1)
EOF
        then ok "camera-inside-sphere-$math"; else bad "camera-inside-sphere-$math" "black pixels"; fi
    else
        bad "camera-inside-sphere-$math" "$(cat "$out/inside.$math.err")"
    fi
done

# ---- issue 9: fixed point that never lies ----------------------------------
# Each case once broke fixed point on a valid scene (overflow: a wrong
# picture or, under UBSan + FIXED_TRAP=1, a report). Now fixed renders it
# close to float, or refuses it at load with file:line:col and the reason.
# fixed_case NAME SCENE MIN [args]: float and fixed render, fixed >= MIN dB
fixed_case() {
    local name=$1 scene=$here/scenes/$2 min=$3
    shift 3
    if render "$name.float" float "$scene" "$@" && render "$name.fixed" fixed "$scene" "$@"; then
        psnr_at_least "$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" "$min"
    else
        bad "$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
}
# the sum of 4000 blur samples of a bright light (was black blotches)
fixed_case range-blur-4000-bright blur_bright.pov 40 -W 32 -H 24
# an area light at 16000 with axes of 16000 by a small scene (the light
# vanished: 12 dB)
fixed_case range-area-light-far area_far.pov 45 -W 80 -H 60
# fade_distance 0.001, fade_power 2 (signed overflow in the fade)
fixed_case range-fade-tiny fade_tiny.pov 60 -W 80 -H 60
# a light of rgb 12000 (signed overflow in |R|+|G|+|B|)
fixed_case range-colour-sum colour_sum.pov 45 -W 80 -H 60
# two facing mirrors, 64 levels, bright lights: the reflection sum
fixed_case range-mirrors mirrors.pov 45 -W 80 -H 60
# a 2000-unit sky sphere around a small scene (was 41 dB here, 83 pixels
# off by more than 20 levels): at least 45 dB and at most 0.1 % of the
# pixels off by more than 20
fixed_case range-sky-sphere sky_sphere.pov 45 -W 160 -H 120
if off=$(python3 - "$out/range-sky-sphere.fixed.ppm" "$out/range-sky-sphere.float.ppm" 2>&1 <<'PY'
import sys
a, b = (open(f, 'rb').read() for f in sys.argv[1:3])
a, b = a[a.index(b'255\n') + 4:], b[b.index(b'255\n') + 4:]
n = sum(1 for i in range(0, len(a), 3) if max(abs(a[i + k] - b[i + k]) for k in range(3)) > 20)
print(n)
sys.exit(0 if len(a) == len(b) and n * 1000 <= len(a) // 3 else 1)
PY
); then
    ok "range-sky-sphere-speckles" "$off of 19200 pixels off by > 20, max 19"
else
    bad "range-sky-sphere-speckles" "$off of 19200 pixels off by > 20, max 19"
fi
# a floor 1000 units under a 2-unit scene (was 21 dB: the scene shrunk,
# the floor near the horizon missed)
fixed_case range-far-floor far_floor.pov 45 -W 160 -H 120
# a mirror corridor: reflection chains run far past the scene (they
# stopped at 2048 units and reflected the background: 36.4 dB)
fixed_case range-mirror-corridor mirror_corridor.pov 40 -W 160 -H 120
# a scene at scale 2^-10 with exact coordinates: the camera basis built
# from tiny vectors was 0.1 % long (43.6 dB)
fixed_case range-tiny-exact tiny_exact.pov 45 -W 160 -H 120
# three lights of rgb 3000 on a white phong sphere: the shading sum cannot
# be represented: refused at load naming the sphere; float renders it
render range-bright-sum.float float "$here/scenes/bright_sum.pov" -W 40 -H 30 && ok "range-bright-sum-float-renders" \
    || bad "range-bright-sum-float-renders" "$(cat "$out/range-bright-sum.float.err")"
rm -f "$out/range-bright-sum.fixed.ppm"
render range-bright-sum.fixed fixed "$here/scenes/bright_sum.pov" -W 40 -H 30
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$out/range-bright-sum.fixed.ppm" ] &&
    grep -q "bright_sum.pov:11:1: colours too bright for fixed point: .* can reach [0-9]* (fixed point holds < 16384" "$out/range-bright-sum.fixed.err"; then
    ok "range-bright-sum-refused" "$(cat "$out/range-bright-sum.fixed.err")"
else
    bad "range-bright-sum-refused" "exit $rc: $(cat "$out/range-bright-sum.fixed.err")"
fi
# a tiny scene under a light 10^5 times farther: refused at load naming the light
rm -f "$out/range-light-too-far.fixed.ppm"
render range-light-too-far.fixed fixed "$here/scenes/light_too_far.pov" -W 40 -H 30
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$out/range-light-too-far.fixed.ppm" ] &&
    grep -q "light_too_far.pov:6:1: light too far from the scene for fixed point" "$out/range-light-too-far.fixed.err"; then
    ok "range-light-too-far-refused" "$(cat "$out/range-light-too-far.fixed.err")"
else
    bad "range-light-too-far-refused" "exit $rc: $(cat "$out/range-light-too-far.fixed.err")"
fi
render range-light-too-far.float float "$here/scenes/light_too_far.pov" -W 40 -H 30 && ok "range-light-too-far-float-renders" \
    || bad "range-light-too-far-float-renders" "$(cat "$out/range-light-too-far.float.err")"
# a transparent pigment brighter than 1: refused at load in fixed point, at its object
rm -f "$out/range-bright-filter.fixed.ppm"
render range-bright-filter.fixed fixed "$here/scenes/bright_filter.pov" -W 40 -H 30
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$out/range-bright-filter.fixed.ppm" ] &&
    grep -q "bright_filter.pov:8:1: colours too bright for fixed point: a transparent pigment" "$out/range-bright-filter.fixed.err"; then
    ok "range-bright-filter-refused"
else
    bad "range-bright-filter-refused" "exit $rc: $(cat "$out/range-bright-filter.fixed.err")"
fi
render range-bright-filter.float float "$here/scenes/bright_filter.pov" -W 40 -H 30 && ok "range-bright-filter-float-renders" \
    || bad "range-bright-filter-float-renders" "$(cat "$out/range-bright-filter.float.err")"

# ---- xform: transformed objects (issue 14) ---------------------------------
# fixed vs float on the transform parity scenes (>= 40 dB); a scene of
# transformed objects at x1, x100, x0.01 (>= 35 dB: the inverse matrix is
# normalized at load, the base geometry shifted with the scene); a transform
# too flat for Q16.16 is refused at load naming its object's line
for scene in "$top"/tests/parity/xform/*.pov; do
    name=xform.$(basename "$scene" .pov)
    if render "$name.float" float "$scene" && render "$name.fixed" fixed "$scene"; then
        psnr_at_least "scene-$name" "$out/$name.fixed.ppm" "$out/$name.float.ppm" 40
    else
        bad "scene-$name" "render failed: $(cat "$out/$name.fixed.err" "$out/$name.float.err")"
    fi
done
for s in 1 100 0.01; do
    sed "s/^#declare S = 1;/#declare S = $s;/" "$here/scenes/xform_scaled.pov" > "$out/xform_x$s.pov"
    if render "xform_x$s.float" float "$out/xform_x$s.pov" && render "xform_x$s.fixed" fixed "$out/xform_x$s.pov"; then
        psnr_at_least "xform-range-x$s" "$out/xform_x$s.fixed.ppm" "$out/xform_x$s.float.ppm" 35
    else
        bad "xform-range-x$s" "render failed: $(cat "$out/xform_x$s.fixed.err" "$out/xform_x$s.float.err")"
    fi
done
rm -f "$out/xform-flat.fixed.ppm"
render xform-flat.fixed fixed "$here/scenes/xform_flat.pov" -W 40 -H 30
rc=$?
if [ $rc -eq 2 ] && [ ! -e "$out/xform-flat.fixed.ppm" ] &&
    grep -q "xform_flat.pov:8:1: transform too flat for fixed point" "$out/xform-flat.fixed.err"; then
    ok "xform-flat-refused" "$(grep flat "$out/xform-flat.fixed.err")"
else
    bad "xform-flat-refused" "exit $rc: $(cat "$out/xform-flat.fixed.err")"
fi
render xform-flat.float float "$here/scenes/xform_flat.pov" -W 40 -H 30 && ok "xform-flat-float-renders" \
    || bad "xform-flat-float-renders" "$(cat "$out/xform-flat.float.err")"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

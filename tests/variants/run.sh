#!/usr/bin/env bash
# tests/variants/run.sh - every combination of the core's feature switches
# (SR_ENABLE_AREA_LIGHTS, SR_ENABLE_DOF, SR_ENABLE_REFLECTION; and
# SR_ENABLE_DIRECTIVES=0 on its own, SR_ENABLE_NOISE=0 on its own, SR_ENABLE_PATTERNS=0 with
# SR_ENABLE_DEFAULT=0, and SR_ENABLE_PARSER=0 with compiled scenes, at the
# end), built with
# -Werror like libfixmath's variant builds, each checked against the full
# build on every bundled scene, in float and in fixed point:
#   - a scene that needs a compiled-out feature is refused with exit 2 and
#     "FILE:LINE:COL: ... compiled out", LINE and COL > 0;
#   - any other scene renders byte for byte as the full build renders it.
# Which features a scene needs is read from the full build's --stats
# (blur_samples > 1, area_lights > 0, reflective_objects > 0). Then the
# optional tables (SR_ENABLE_COLORS_INC, SR_ENABLE_UNSUPPORTED_KEYWORDS,
# SR_ENABLE_MESSAGES): see their block at the end.
#
# usage: tests/variants/run.sh FULL_SCANRAY OUTDIR
set -uo pipefail
(( $# == 2 )) || { echo "usage: tests/variants/run.sh FULL_SCANRAY OUTDIR" >&2; exit 2; }
full=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out" || exit 2
out=$(cd "$out" && pwd)
W=48
H=36
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { echo "variants: FAIL: $*"; fail=$((fail + 1)); }

# what each bundled scene needs, and its full-build images
declare -A needs
for scene in "$root"/scenes/*.pov; do
    name=$(basename "$scene" .pov)
    stats=$("$full" -q --stats -W $W -H $H -o "$out/$name.full.float.ppm" "$scene" 2>&1 >/dev/null) ||
        { bad "$name: the full build failed"; continue; }
    "$full" -q --math fixed -W $W -H $H -o "$out/$name.full.fixed.ppm" "$scene" ||
        { bad "$name: the full build failed in fixed point"; continue; }
    n=""
    grep -qE '^blur_samples=([2-9]|[1-9][0-9]+)$' <<<"$stats" && n+=" dof"
    grep -qE '^area_lights=[1-9]' <<<"$stats" && n+=" area"
    grep -qE '^reflective_objects=[1-9]' <<<"$stats" && n+=" reflection"
    needs[$name]=$n
done

# VARIANTS_PARSER_ONLY=1: only the SR_ENABLE_PARSER=0 builds below
for area in 0 1; do
  [[ "${VARIANTS_PARSER_ONLY:-0}" == 1 ]] && break
  for dof in 0 1; do
    for refl in 0 1; do
        (( area && dof && refl )) && continue          # the full build itself
        tag="area${area}-dof${dof}-refl${refl}"
        flags="-DSR_ENABLE_AREA_LIGHTS=$area -DSR_ENABLE_DOF=$dof -DSR_ENABLE_REFLECTION=$refl"
        if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="$flags" \
                "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
            bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
            sed -n '1,20p' "$out/$tag.build.log"
            continue
        fi
        ok
        cli=$out/$tag/host/scanray
        off=""
        (( area )) || off+=" area"
        (( dof )) || off+=" dof"
        (( refl )) || off+=" reflection"
        for scene in "$root"/scenes/*.pov; do
            name=$(basename "$scene" .pov)
            [[ -n "${needs[$name]+x}" ]] || continue
            missing=""
            for f in ${needs[$name]}; do
                [[ " $off " == *" $f "* ]] && missing+=" $f"
            done
            for math in float fixed; do
                img="$out/$tag.$name.$math.ppm"
                rm -f "$img"
                "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
                rc=$?
                if [[ -n "$missing" ]]; then
                    if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out" "$out/err.txt" \
                            && [[ ! -e "$img" ]]; then
                        ok
                    else
                        bad "$tag $name $math: needs${missing}: expected exit 2 with FILE:LINE:COL 'compiled out' and no image, got exit $rc: $(head -c 300 "$out/err.txt")"
                    fi
                elif (( rc != 0 )); then
                    bad "$tag $name $math: exit $rc: $(head -c 300 "$out/err.txt")"
                elif cmp -s "$img" "$out/$name.full.$math.ppm"; then
                    ok
                else
                    bad "$tag $name $math: the image differs from the full build's"
                fi
            done
        done
    done
  done
done
# SR_ENABLE_DIRECTIVES=0: the directive scenes of tests/parity/directives are
# refused at a line:col with "compiled out"; every bundled scene renders as
# the full build renders it.
tag=directives0
if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_DIRECTIVES=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/directives/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_DIRECTIVES=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        # a bundled scene built with directives (many_spheres' #while) is refused like the others
        if grep -qE '^[[:space:]]*#[[:space:]]*(if|ifdef|ifndef|while|for|switch|macro)\b' "$scene"; then
            "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_DIRECTIVES=0\)" \
                    "$out/err.txt"; then ok
            else bad "$tag $name: expected exit 2 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"; fi
            continue
        fi
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
            fi
        done
    done
fi
# SR_ENABLE_TRANSFORMS=0: every transform parity scene (tests/parity/xform)
# is refused at a line:col with "compiled out (SR_ENABLE_TRANSFORMS=0)" and no
# image; every bundled scene renders as the full build renders it.
tag=transforms0
if [[ "${VARIANTS_PARSER_ONLY:-0}" != 1 ]]; then
if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_TRANSFORMS=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/xform/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_TRANSFORMS=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
            fi
        done
    done
fi
fi
# SR_ENABLE_TRANSPARENCY=0 and SR_ENABLE_FOG=0 (one build): every transparent
# or foggy scene of tests/parity/optics is refused at a line:col with
# "compiled out"; the clock scene still renders.
tag=transparency0-fog0
if [[ "${VARIANTS_PARSER_ONLY:-0}" == 1 ]]; then :
elif ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_TRANSPARENCY=0 -DSR_ENABLE_FOG=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/optics/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if [[ $name == clock ]]; then
            if (( rc == 0 )); then ok; else bad "$tag $name: exit $rc: $(head -c 300 "$out/err.txt")"; fi
        elif (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_(TRANSPARENCY|FOG)=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
fi
# SR_ENABLE_PATTERNS=0 and SR_ENABLE_DEFAULT=0 (one build): every scene of
# tests/parity/patterns is refused at a line:col with "compiled out"; every
# bundled scene renders byte for byte as the full build renders it.
tag=patterns0-default0
if [[ "${VARIANTS_PARSER_ONLY:-0}" == 1 ]]; then :
elif ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_PATTERNS=0 -DSR_ENABLE_DEFAULT=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/patterns/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_(PATTERNS|DEFAULT)=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
            fi
        done
    done
fi
# SR_ENABLE_NOISE=0: every scene of tests/parity/noise (each has a noise
# pattern) is refused at a line:col with "compiled out"; every bundled scene
# renders byte for byte as the full build renders it.
tag=noise0
if [[ "${VARIANTS_PARSER_ONLY:-0}" == 1 ]]; then :
elif ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_NOISE=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/noise/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_NOISE=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
            fi
        done
    done
fi
# SR_ENABLE_CSG=0 and SR_ENABLE_OBJECTS=0 (one build): every scene of
# tests/parity/csg is refused at a line:col with "compiled out"; every
# bundled scene renders byte for byte as the full build renders it.
tag=csg0-objects0
if [[ "${VARIANTS_PARSER_ONLY:-0}" == 1 ]]; then :
elif ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_CSG=0 -DSR_ENABLE_OBJECTS=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/csg/*.pov; do
        name=$(basename "$scene" .pov)
        rm -f "$out/$tag.$name.ppm"
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: .*compiled out \(SR_ENABLE_(CSG|OBJECTS)=0\)" \
                "$out/err.txt" && [[ ! -e "$out/$tag.$name.ppm" ]]; then
            ok
        else
            bad "$tag $name: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"
        fi
    done
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
            fi
        done
    done
fi
# SR_ENABLE_PARSER=0: the core loads only compiled scenes. Text is refused
# (exit 2, "parser was compiled out"); every bundled scene compiled by the
# full build renders in it byte for byte as the full build renders the text,
# in float and in fixed point; with every feature also compiled out, a blob
# needing one is refused naming its offset.
for tag in parser0 parser0-area0-dof0-refl0; do
    flags="-DSR_ENABLE_PARSER=0"
    [[ $tag == parser0 ]] || flags+=" -DSR_ENABLE_AREA_LIGHTS=0 -DSR_ENABLE_DOF=0 -DSR_ENABLE_REFLECTION=0"
    if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="$flags" \
            "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
        bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
        sed -n '1,20p' "$out/$tag.build.log"
        continue
    fi
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -n "${needs[$name]+x}" ]] || continue
        "$cli" -q -W $W -H $H -o "$out/$tag.$name.text.ppm" "$scene" 2> "$out/err.txt"
        rc=$?
        if (( rc == 2 )) && grep -q "parser was compiled out" "$out/err.txt"; then ok
        else bad "$tag $name: text: expected exit 2 'parser was compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"; fi
        "$full" --compile -o "$out/$name.srb" "$scene" || { bad "$name: the full build cannot compile it"; continue; }
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            rm -f "$img"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$out/$name.srb" 2> "$out/err.txt"
            rc=$?
            if [[ $tag != parser0 && -n "${needs[$name]}" ]]; then
                if (( rc == 2 )) && grep -qE "$name\.srb: compiled scene, offset [0-9]+: .*compiled out" "$out/err.txt" \
                        && [[ ! -e "$img" ]]; then ok
                else bad "$tag $name $math: needs${needs[$name]}: expected exit 2 'offset N: ... compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"; fi
            elif (( rc != 0 )); then
                bad "$tag $name $math: the blob: exit $rc: $(head -c 300 "$out/err.txt")"
            elif cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: the blob's image differs from the full build's text render"
            fi
        done
    done
done

# SR_ENABLE_BVH=0: a scene whose compiled form's --features header says it
# needs the BVH (8 or more bounded objects) is refused with exit 2,
# "FILE:LINE:COL: ... (SR_ENABLE_BVH=0)", as text and as a blob; every other
# bundled scene renders byte for byte as the full build renders it, in float
# and in fixed point (what the header promises a firmware built from it).
if [[ "${VARIANTS_PARSER_ONLY:-0}" != 1 ]]; then
tag=bvh0
if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_BVH=0" \
        "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
    bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
    sed -n '1,20p' "$out/$tag.build.log"
else
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        [[ -e "$out/$name.full.float.ppm" ]] || continue
        "$full" --compile -o "$out/$name.srb" --features "$out/$name.features.h" "$scene" ||
            { bad "$name: the full build cannot compile it"; continue; }
        want=$(sed -n 's/^#define SR_ENABLE_BVH \([01]\)$/\1/p' "$out/$name.features.h")
        [[ $want == [01] ]] || { bad "$name: no SR_ENABLE_BVH in its --features header"; continue; }
        for math in float fixed; do
            for input in "$scene" "$out/$name.srb"; do
                img="$out/$tag.$name.$math.ppm"
                rm -f "$img"
                "$cli" -q --math $math -W $W -H $H -o "$img" "$input" 2> "$out/err.txt"
                rc=$?
                if (( want == 1 )); then
                    if (( rc == 2 )) && grep -qE "$(basename "$input")"':[1-9][0-9]*:[1-9][0-9]*: .*\(SR_ENABLE_BVH=0\)' \
                            "$out/err.txt" && [[ ! -e "$img" ]]; then ok
                    else bad "$tag $name $math $(basename "$input"): needs the BVH: expected exit 2 at FILE:LINE:COL, got exit $rc: $(head -c 300 "$out/err.txt")"; fi
                elif (( rc == 0 )) && cmp -s "$img" "$out/$name.full.$math.ppm"; then
                    ok
                else
                    bad "$tag $name $math $(basename "$input"): exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"
                fi
            done
        done
    done
fi
fi

if [[ "${VARIANTS_PARSER_ONLY:-0}" != 1 ]]; then
# ---- the optional tables, one build each (the features above on):
# SR_ENABLE_COLORS_INC=0: every bundled scene that includes colors.inc is
#   refused with exit 2, "FILE:LINE:COL: colors.inc was compiled out" at its
#   #include, and no image; a scene in plain rgb renders as the full build's.
# SR_ENABLE_UNSUPPORTED_KEYWORDS=0, SR_ENABLE_MESSAGES=0: every bundled scene
#   renders byte for byte as the full build renders it; a scene with a
#   POV-Ray keyword outside the subset still fails with exit 2 at the
#   line:col the full build names (without messages: "unsupported feature
#   (message compiled out", the status's text).
plain=$out/plain_rgb.pov
printf '%s\n' '#version 3.7;' 'global_settings { assumed_gamma 1.0 }' 'camera { location <0, 1, -4> look_at <0, 0.5, 0> }' \
    'light_source { <2, 4, -3> rgb 1 }' 'plane { y, 0 pigment { rgb <0.3, 0.6, 0.2> } }' \
    'sphere { <0, 1, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.5 } }' > "$plain"
torus=$out/torus_kw.pov
printf '%s\n' '#version 3.7;' 'global_settings { assumed_gamma 1.0 }' 'camera { location <0, 1, -4> look_at 0 }' \
    'light_source { <2, 4, -3> rgb 1 }' '  torus { 1, 0.25 pigment { rgb 1 } }' > "$torus"
for math in float fixed; do
    "$full" -q --math $math -W $W -H $H -o "$out/plain_rgb.full.$math.ppm" "$plain" || bad "plain_rgb: the full build failed"
done
"$full" -q -W $W -H $H -o "$out/torus.full.ppm" "$torus" 2> "$out/torus.full.err" && bad "torus_kw: the full build rendered it"
torus_at=$(grep -oE 'torus_kw\.pov:[0-9]+:[0-9]+:' "$out/torus.full.err")
[[ $torus_at == "torus_kw.pov:5:3:" ]] || bad "torus_kw: the full build says '$(cat "$out/torus.full.err")'"
for table in colors_inc unsupported_keywords messages; do
    tag="no-$table"
    flag="-DSR_ENABLE_$(tr a-z A-Z <<<"$table")=0"
    if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="$flag" \
            "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
        bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
        sed -n '1,20p' "$out/$tag.build.log"
        continue
    fi
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/scenes/*.pov "$plain"; do
        name=$(basename "$scene" .pov)
        inc=$(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"colors.inc"' "$scene" | head -n 1)
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            rm -f "$img"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if [[ $table == colors_inc && -n "$inc" ]]; then
                line=${inc%%:*}
                col=$(( $(awk -v l="$line" 'NR == l { print index($0, "#") }' "$scene") ))
                if (( rc == 2 )) && grep -qF "$name.pov:$line:$col: " "$out/err.txt" \
                        && grep -q "colors.inc was compiled out" "$out/err.txt" && [[ ! -e "$img" ]]; then
                    ok
                else
                    bad "$tag $name $math: expected exit 2 at $name.pov:$line:$col 'colors.inc was compiled out' and no image, got exit $rc: $(head -c 300 "$out/err.txt")"
                fi
            elif (( rc != 0 )); then
                bad "$tag $name $math: exit $rc: $(head -c 300 "$out/err.txt")"
            elif cmp -s "$img" "$out/$name.full.$math.ppm"; then
                ok
            else
                bad "$tag $name $math: the image differs from the full build's"
            fi
        done
    done
    "$cli" -q -W $W -H $H -o "$out/$tag.torus.ppm" "$torus" 2> "$out/err.txt"
    rc=$?
    if (( rc == 2 )) && grep -qF "$torus_at " "$out/err.txt" && [[ ! -e "$out/$tag.torus.ppm" ]] &&
            { [[ $table != messages ]] || grep -qF "$torus_at unsupported feature (message compiled out" "$out/err.txt"; }; then
        ok
    else
        bad "$tag torus_kw: expected exit 2 at $torus_at and no image, got exit $rc: $(head -c 300 "$out/err.txt")"
    fi
    # the core's own refusals after the parse (the plan's ray limit): without
    # messages, the same exit status and line:col as the full build, the
    # status's text for the words
    if [[ $table == messages ]]; then
        "$full" -q -W $W -H $H --max-rays 100 -o "$out/limit.full.ppm" "$plain" 2> "$out/limit.full.err"
        frc=$?
        "$cli" -q -W $W -H $H --max-rays 100 -o "$out/$tag.limit.ppm" "$plain" 2> "$out/err.txt"
        rc=$?
        at=$(grep -oE 'plain_rgb\.pov:[0-9]+:[0-9]+:' "$out/limit.full.err")
        if (( frc != 0 && rc == frc )) && [[ -n $at ]] && grep -q "the frame needs up to" "$out/limit.full.err" &&
                grep -qF "$at " "$out/err.txt" && grep -q "(message compiled out" "$out/err.txt" &&
                ! grep -q "the frame needs" "$out/err.txt" && [[ ! -e "$out/$tag.limit.ppm" ]]; then
            ok
        else
            bad "$tag --max-rays 100: expected exit $frc at '$at' with the words compiled out, got exit $rc: $(head -c 300 "$out/err.txt") (full build: $(head -c 200 "$out/limit.full.err"))"
        fi
    fi
done
fi

# SR_ENABLE_SHAPES=0 (disc, cylinder, cone) and SR_ENABLE_TRIANGLES=0
# (triangle, smooth_triangle, mesh): each scene of tests/parity/shapes that
# uses a compiled-out shape is refused at its line:col with "compiled out
# (SR_ENABLE_X=0)" and no image; the others, and every bundled scene, render
# as the full build renders them.
for sw in SHAPES TRIANGLES; do
    tag="shapes-$sw-0"
    if [[ $sw == SHAPES ]]; then words='disc|cylinder|cone'; else words='triangle|smooth_triangle|mesh'; fi
    if ! make -s -C "$root" O="$out/$tag" WERROR=1 SR_CONFIG_FLAGS="-DSR_ENABLE_$sw=0" \
            "$out/$tag/host/scanray" > "$out/$tag.build.log" 2>&1; then
        bad "$tag: does not build with -Werror (see $out/$tag.build.log)"
        sed -n '1,20p' "$out/$tag.build.log"
        continue
    fi
    ok
    cli=$out/$tag/host/scanray
    for scene in "$root"/tests/parity/shapes/*.pov "$root"/scenes/*.pov; do
        name=$(basename "$scene" .pov)
        for math in float fixed; do
            img="$out/$tag.$name.$math.ppm"
            rm -f "$img"
            "$cli" -q --math $math -W $W -H $H -o "$img" "$scene" 2> "$out/err.txt"
            rc=$?
            if grep -qE "^[[:space:]]*($words)[[:space:]]*\{" "$scene"; then
                if (( rc == 2 )) && grep -qE "$name\.pov:[1-9][0-9]*:[1-9][0-9]*: '($words)' was compiled out \(SR_ENABLE_$sw=0\)" \
                        "$out/err.txt" && [[ ! -e "$img" ]]; then ok
                else bad "$tag $name $math: expected exit 2 with FILE:LINE:COL 'compiled out', got exit $rc: $(head -c 300 "$out/err.txt")"; fi
                continue
            fi
            full_img="$out/$name.full.$math.ppm"
            [[ -e "$full_img" ]] || "$full" -q --math $math -W $W -H $H -o "$full_img" "$scene" 2>/dev/null
            if (( rc == 0 )) && cmp -s "$img" "$full_img"; then ok
            else bad "$tag $name $math: exit $rc or an image unlike the full build's: $(head -c 300 "$out/err.txt")"; fi
        done
    done
done

echo "variants: $pass passed, $fail failed"
echo "$pass passed, $fail failed"
(( fail == 0 ))

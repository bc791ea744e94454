#!/usr/bin/env bash
# tests/parity/run.sh - render every bundled scene with POV-Ray 3.7 and with
# scanray at 320x240 and require that they agree (PSNR over all channels).
#
# usage: tests/parity/run.sh SCANRAY_BINARY PSNR_BINARY OUTDIR
#
#   SCANRAY_BINARY  the host CLI, called as  SCANRAY -q -W 320 -H 240 -o OUT.ppm SCENE
#   PSNR_BINARY     build/host/sr_psnr (tests/tools/sr_psnr.c)
#   OUTDIR          where renders, converged scene variants and parity.log go
#
# Thresholds (issue 8):
#   scenes without focal blur and without jitter       >= 70 dB
#   scenes with an area light's `jitter`               >= 30 dB: POV-Ray's jitter
#     is random, scanray's reproducible; POV-Ray's own spread (+WT1 vs +WT2)
#     is 33.0 dB on soft_2x2 with jitter, 61.7 dB on soft_16x16 with jitter
#   focal-blur scenes at their own blur_samples        >= 40 dB (both are noisy)
#   focal-blur scenes rendered to convergence by both  >= 50 dB: the camera block
#     is rewritten to "blur_samples N variance 0" (POV-Ray N = 160, scanray 512)
#   tests/parity/scenes/*.pov                          their own, in the block
#     near the end (shadow rays: area_close >= 70 dB, balls_tiny >= 50 dB)
#   tests/parity/area/*.pov (area-light meanings, checked as area.NAME) >= 70 dB
#
# POV-Ray renders are cached, keyed by a hash of the scene text, the POV-Ray
# command line and POV-Ray's version, so reruns only render scanray.
#
# Environment:
#   PARITY_CACHE             cache folder (default OUTDIR/povray-cache)
#   PARITY_SCENES            space-separated scene names to run (default: all)
#   PARITY_POV_CONV_SAMPLES  POV-Ray's blur_samples for the converged check (160)
#   PARITY_SR_CONV_SAMPLES   scanray's blur_samples for the converged check (512)
#   PARITY_TIMEOUT           seconds allowed per render (default 600)
#   RUN_TARGET               command prefix for SCANRAY and PSNR, e.g. "qemu-arm -L
#                            /usr/arm-linux-gnueabihf" for a cross build (the
#                            Makefile passes it); empty for native binaries
#   CI                       when "true", a missing povray is a failure, not a skip
#
# Output: one line per check, "parity: NAME psnr=<dB> (min <dB>) PASS|FAIL",
# then "N passed, M failed" as the last line. Exit 0 if all passed, 1 if any
# failed, 2 on a usage error.
set -uo pipefail

W=320
H=240
MIN_PLAIN=70
MIN_JITTER=30
MIN_DOF=40
MIN_DOF_CONVERGED=50
POV_CONV=${PARITY_POV_CONV_SAMPLES:-160}
SR_CONV=${PARITY_SR_CONV_SAMPLES:-512}
TIMEOUT=${PARITY_TIMEOUT:-600}
read -r -a run_target <<< "${RUN_TARGET:-}"   # word-split on purpose: "qemu-arm -L DIR"
# -A: no antialiasing. Default (sRGB) file gamma. +WT1: one thread, leaving the
# other core free (1 and 2 threads gave the same bytes on every bundled scene,
# focal blur included, but the thread count is part of the cache key anyway).
POV_ARGS=(-D -A "+W$W" "+H$H" +FP +WT1)

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)

if (( $# != 3 )); then
    echo "usage: tests/parity/run.sh SCANRAY_BINARY PSNR_BINARY OUTDIR" >&2
    exit 2
fi
scanray=$1
psnr=$2
out=$3

if ! command -v povray >/dev/null 2>&1; then
    if [[ "${CI:-}" == "true" ]]; then
        echo "parity: povray not found — install the Debian package povray"
        echo "0 passed, 1 failed"
        exit 1
    fi
    echo "parity: SKIPPED — install the Debian package povray"
    exit 0
fi
for tool in "$scanray" "$psnr"; do
    if [[ ! -x "$tool" ]]; then
        echo "parity: '$tool' is not an executable file" >&2
        exit 2
    fi
done
# Absolute paths: renders run from other folders.
scanray=$(cd "$(dirname "$scanray")" && pwd)/$(basename "$scanray")
psnr=$(cd "$(dirname "$psnr")" && pwd)/$(basename "$psnr")

mkdir -p "$out" || exit 2
out=$(cd "$out" && pwd)
cache=${PARITY_CACHE:-$out/povray-cache}
mkdir -p "$cache" || exit 2
log=$out/parity.log
: > "$log"

pov_version=$(povray --version 2>&1 | grep -m1 'POV-Ray' || echo unknown)
passed=0
failed=0

note() { printf '%s\n' "$*" >> "$log"; }

# Drop // and /* */ comments (enough for our scenes) to look at keywords.
strip_comments() { sed -e 's://.*$::' "$1" | tr '\n' ' ' | sed -e 's:/\*[^*]*\*\+\([^/*][^*]*\*\+\)*/::g'; }

has_focal_blur() {
    local text
    text=$(strip_comments "$1")
    [[ "$text" =~ (^|[^A-Za-z0-9_])aperture([^A-Za-z0-9_]|$) ]] &&
    [[ "$text" =~ (^|[^A-Za-z0-9_])blur_samples([^A-Za-z0-9_]|$) ]]
}

has_jitter() {
    local text
    text=$(strip_comments "$1")
    [[ "$text" =~ (^|[^A-Za-z0-9_])jitter([^A-Za-z0-9_]|$) ]]
}

# to_converged IN OUT SAMPLES: copy a scene, rewriting its camera block to
# "blur_samples SAMPLES variance 0" (confidence/variance given by the scene
# are dropped, and so are the block's // comments). The camera block runs
# from a line starting "camera" to the next line that is just "}".
to_converged() {
    sed -e '/^[[:space:]]*camera[[:space:]]*{/,/^[[:space:]]*}[[:space:]]*$/{
              s://.*$::
              s/\(^\|[[:space:]]\)confidence[[:space:]]\+[0-9.eE/+-]\+//
              s/\(^\|[[:space:]]\)variance[[:space:]]\+[0-9.eE/+-]\+//
              s/blur_samples[[:space:]]\+[0-9]\+/blur_samples '"$3"' variance 0/
            }' "$1" > "$2" &&
    grep -q "blur_samples $3 variance 0" "$2"
}

# povray_render SCENE OUT.ppm: render with POV-Ray through the cache.
povray_render() {
    local scene=$1 dst=$2 key cached tmp t0 t1
    key=$( { cat "$scene"; printf '\n%s\n' "${POV_ARGS[*]}" "$pov_version"; } | sha256sum | cut -c1-24)
    cached=$cache/$key.ppm
    if [[ -s "$cached" ]]; then
        note "povray  $(basename "$scene"): cached ($key)"
    else
        tmp=$cache/$key.tmp.$$.ppm
        t0=$(date +%s.%N)
        if ! timeout "$TIMEOUT" povray "${POV_ARGS[@]}" +O"$tmp" "$scene" > "$cache/$key.log" 2>&1; then
            echo "parity: povray failed on $scene (log: $cache/$key.log)" >&2
            tail -5 "$cache/$key.log" >&2
            rm -f "$tmp"
            return 1
        fi
        t1=$(date +%s.%N)
        mv "$tmp" "$cached"
        note "povray  $(basename "$scene"): rendered in $(awk "BEGIN{printf \"%.2f\", $t1-$t0}") s ($key)"
        # POV-Ray's parse warnings (e.g. a missing assumed_gamma) go to the log
        grep -iE 'warning|possible parse error' "$cache/$key.log" | grep -v 'Stream to console' |
            sed 's/^/        povray: /' >> "$log" || true
    fi
    cp "$cached" "$dst"
}

# scanray_render SCENE OUT.ppm
scanray_render() {
    local scene=$1 dst=$2 t0 t1 errf=$2.stderr
    rm -f "$dst"
    t0=$(date +%s.%N)
    if ! timeout "$TIMEOUT" "${run_target[@]}" "$scanray" -q -W $W -H $H -o "$dst" "$scene" 2> "$errf"; then
        echo "parity: scanray failed on $scene:" >&2
        tail -5 "$errf" >&2
        return 1
    fi
    t1=$(date +%s.%N)
    note "scanray $(basename "$scene"): rendered in $(awk "BEGIN{printf \"%.2f\", $t1-$t0}") s"
}

# check NAME POV_SCENE SR_SCENE MIN: render both, compare, print the line.
check() {
    local name=$1 pov_scene=$2 sr_scene=$3 min=$4
    local pov_ppm=$out/$name.povray.ppm sr_ppm=$out/$name.scanray.ppm
    local result value="error" status=FAIL rc
    if povray_render "$pov_scene" "$pov_ppm" && scanray_render "$sr_scene" "$sr_ppm"; then
        result=$("${run_target[@]}" "$psnr" --min "$min" "$pov_ppm" "$sr_ppm" 2>&1)
        rc=$?
        note "psnr    $name: $result"
        if (( rc == 0 || rc == 1 )); then
            value=$(sed -n 's/^psnr=\([^ ]*\).*/\1/p' <<< "$result")
            [[ -n "$value" ]] || value="error"
        else
            echo "parity: $name: $result" >&2
        fi
        (( rc == 0 )) && [[ "$value" != "error" ]] && status=PASS
    fi
    echo "parity: $name psnr=$value (min $min) $status"
    if [[ $status == PASS ]]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}

wanted() {
    [[ -z "${PARITY_SCENES:-}" ]] && return 0
    local s
    for s in $PARITY_SCENES; do [[ "$s" == "$1" ]] && return 0; done
    return 1
}

shopt -s nullglob
scenes=("$root"/scenes/*.pov)
if (( ${#scenes[@]} == 0 )); then
    echo "parity: no scenes found in $root/scenes" >&2
fi

note "parity run $(date -u +%Y-%m-%dT%H:%M:%SZ): $pov_version; scanray ${run_target[*]} $scanray"
for scene in "${scenes[@]}"; do
    name=$(basename "$scene" .pov)
    wanted "$name" || continue
    if has_focal_blur "$scene"; then
        check "$name" "$scene" "$scene" $MIN_DOF
        conv_pov=$out/$name.converged-povray.pov
        conv_sr=$out/$name.converged-scanray.pov
        if to_converged "$scene" "$conv_pov" "$POV_CONV" &&
           to_converged "$scene" "$conv_sr" "$SR_CONV"; then
            check "$name.converged" "$conv_pov" "$conv_sr" $MIN_DOF_CONVERGED
        else
            echo "parity: $name: could not rewrite the camera block's blur_samples" >&2
            echo "parity: $name.converged psnr=error (min $MIN_DOF_CONVERGED) FAIL"
            failed=$((failed + 1))
        fi
    elif has_jitter "$scene"; then
        check "$name" "$scene" "$scene" $MIN_JITTER
    else
        check "$name" "$scene" "$scene" $MIN_PLAIN
    fi
done

# ---- shadow rays (tests/parity/scenes): area-light samples below the lit
# surface's tangent plane are shadowed (area_close: 46.8 dB before, 95.7
# after), and contact shadows survive a scene scaled by 0.001 (balls_tiny:
# 39.9 dB before, 51.4 after)
for spec in area_close:70 balls_tiny:50; do
    name=${spec%%:*}
    wanted "$name" || continue
    check "$name" "$here/scenes/$name.pov" "$here/scenes/$name.pov" "${spec#*:}"
done

# Area-light meanings (issue 8 points 2-4): area_illumination on odd, even and
# adaptive grids, orient (forcing circular and axis1's length), a large
# circular light. Single-feature scenes in tests/parity/area/.
MIN_AREA=70
for scene in "$here"/area/*.pov; do
    name=area.$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_AREA
done

# ---- parser rules: one scene per rule of POV-Ray's parser that changes the
# picture (#version and gamma, the pre-3.5 camera order, a camera looking
# straight down, layered textures, rgb <...> + f, max_trace_level's cap),
# each in tests/parity/parser and each >= 70 dB against POV-Ray. Names are
# parser_<file>, e.g. PARITY_SCENES="parser_version36".
MIN_PARSER=70
for scene in "$here"/parser/*.pov; do
    name=parser_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_PARSER
done

# ---- directives: #if/#while/#for/#switch, comparisons and logic, one scene
# per group in tests/parity/directives, each >= 60 dB (issue 14's bar). Names
# are directives_<file>.
MIN_DIRECTIVES=60
for scene in "$here"/directives/*.pov; do
    name=directives_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_DIRECTIVES
done

# ---- shapes: disc, cylinder, cone (closed and open), triangle,
# smooth_triangle, mesh, one scene each in tests/parity/shapes, each >= 60 dB
# (issue 14's bar). Names are shapes_<file>.
MIN_SHAPES=60
for scene in "$here"/shapes/*.pov; do
    name=shapes_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_SHAPES
done

# ---- xform: rotate, scale <x,y,z>, matrix, transform { } and #declare'd
# transforms, inverse, one scene per feature in tests/parity/xform, each
# >= 60 dB (issue 14's bar). Names are xform_<file>.
MIN_XFORM=60
for scene in "$here"/xform/*.pov; do
    name=xform_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_XFORM
done

# ---- patterns: checker, gradient + color_map, hexagon, brick, the pattern
# modifiers, sky_sphere, #default -- one scene per feature in
# tests/parity/patterns, each >= 60 dB (issue 14's bar). Names are
# patterns_<file>.
MIN_PATTERNS=60
for scene in "$here"/patterns/*.pov; do
    name=patterns_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_PATTERNS
done

# ---- noise: bozo, spotted, granite, marble, wood, agate, leopard, onion,
# turbulence (octaves, omega, lambda), noise_generator, the wave types,
# and the orthographic camera -- one scene each in tests/parity/noise,
# each >= 60 dB (issue 14's bar). Names are noise_<file>.
MIN_NOISE=60
for scene in "$here"/noise/*.pov; do
    name=noise_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_NOISE
done

# ---- csg: union, merge, nested unions, declared objects and object { }
# with modifiers, one scene each in tests/parity/csg, each >= 60 dB (issue
# 14's bar). Names are csg_<file>.
MIN_CSG=60
for scene in "$here"/csg/*.pov; do
    name=csg_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_CSG
done

# ---- optics: filter, transmit (and colors.inc's Clear), a coloured soft
# shadow under an area light, nested transparency past max_trace_level, the
# clock's single-frame values, constant fog (with filter and transmit) --
# tests/parity/optics, each >= 60 dB (issue
# 14's bar). Names are optics_<file>.
MIN_OPTICS=60
for scene in "$here"/optics/*.pov; do
    name=optics_$(basename "$scene" .pov)
    wanted "$name" || continue
    check "$name" "$scene" "$scene" $MIN_OPTICS
done

echo "$passed passed, $failed failed"
(( failed == 0 ))

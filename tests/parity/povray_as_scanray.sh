#!/usr/bin/env bash
# povray_as_scanray.sh - a stand-in for the scanray CLI that renders with
# POV-Ray instead, to test run.sh itself (the harness, the cache, the
# converged-variant rewrite, the PSNR thresholds) without a scanray build:
#
#   tests/parity/run.sh tests/parity/povray_as_scanray.sh build/host/sr_psnr /tmp/parity
#
# Takes the scanray options run.sh uses: -q -W W -H H -o OUT.ppm SCENE.
# Extra POV-Ray options may be given in POVRAY_AS_SCANRAY_ARGS, e.g. "+WT2"
# to see how much POV-Ray's own thread count moves focal-blur pixels.
set -euo pipefail
w=320 h=240 o=
while (( $# > 1 )); do
    case $1 in
        -q) shift ;;
        -W) w=$2; shift 2 ;;
        -H) h=$2; shift 2 ;;
        -o) o=$2; shift 2 ;;
        *) echo "povray_as_scanray: unknown option $1" >&2; exit 2 ;;
    esac
done
(( $# == 1 )) && [[ -n $o ]] || { echo "usage: povray_as_scanray.sh -q -W W -H H -o OUT.ppm SCENE" >&2; exit 2; }
# shellcheck disable=SC2086
exec povray -D -A +W"$w" +H"$h" +FP +WT1 ${POVRAY_AS_SCANRAY_ARGS:-} +O"$o" "$1" > /dev/null 2>&1

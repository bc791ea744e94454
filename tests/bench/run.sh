#!/usr/bin/env bash
# tests/bench/run.sh - what accuracy costs in time: sweep scanray's accuracy
# knobs over the bundled scenes, time scanray (-j 1) and POV-Ray 3.7 (+WT1)
# side by side, measure each render's error against a converged reference.
#
# usage: tests/bench/run.sh [--quick] [--report-dir DIR] [--build-root O]
#                           SCANRAY PSNR OUTDIR
#
#   make bench        tests/bench/run.sh build/host/scanray build/host/sr_psnr build/bench
#                     ~10 min on 2 cores; rewrites tests/bench/REPORT.md and
#                     tests/bench/accuracy_vs_time.png
#   make bench-quick  tests/bench/run.sh --quick ... build/bench-quick
#                     ~1 min, small images, 3 runs; report and plot go to
#                     OUTDIR (the committed REPORT.md is left alone)
#
# Writes OUTDIR/results.csv, OUTDIR/summary.json, REPORT.md and the plot,
# then checks that the numbers are sane (times > 0, PSNR rising with samples,
# ray counts matching the knobs: n^2 shadow rays on a full n x n grid, one
# primary ray per pixel and sample, ...) - never a timing threshold.
#
# First, the Cortex-M figures (port/cortex-m/README.md): `make PORT=cortex-m
# O=O size size-features cycles` from the top of the tree (O: --build-root,
# default build; make bench passes its O), flash / RAM per image, flash per
# feature compiled out, instructions per pixel fixed vs soft-float vs M4F;
# into OUTDIR/cortex_m.csv, summary.json and the report. --quick runs only
# `size` and `cycles` (`size-features` builds four more images). The last
# line is "N passed, M failed"; exit 0 if all passed, 1 if any failed, 2 on a
# usage error or a missing tool.
#
# Needs bash, python3 (standard library), sed, awk, make, gnuplot (Debian
# package gnuplot-nox), POV-Ray 3.7 (Debian package povray), and for the
# Cortex-M section arm-none-eabi-gcc and qemu-system-arm (Debian packages
# gcc-arm-none-eabi and qemu-system-arm); ImageMagick's `compare` is used
# once, if present, to cross-check sr_psnr.
#
# Environment:
#   CI            when "true", a missing povray, gnuplot or Cortex-M tool is a
#                 failure; else the POV-Ray columns (the plot, the Cortex-M
#                 section) are skipped with a message
#   SR_CM_*, QEMU_SYSTEM_ARM, CROSS_COMPILE   passed to the Cortex-M make
#                 runs as to any make (port/cortex-m/README.md, "Knobs")
#   BENCH_CACHE   where converged POV-Ray references are cached (default
#                 OUTDIR/povray-cache), keyed by scene text, options, version
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
quick=()
report=()
build_root=$(cd "$here/../.." && pwd)/build
while (( $# > 0 )); do
    case $1 in
        --quick) quick=(--quick); shift ;;
        --report-dir) report=(--report-dir "$2"); shift 2 ;;
        --build-root) build_root=$2; shift 2 ;;
        -h|--help) sed -n '2,43p' "$0"; exit 0 ;;
        -*) echo "bench: unknown option $1" >&2; exit 2 ;;
        *) break ;;
    esac
done
if (( $# != 3 )); then
    echo "usage: tests/bench/run.sh [--quick] [--report-dir DIR] [--build-root O] SCANRAY PSNR OUTDIR" >&2
    exit 2
fi
scanray=$1 psnr=$2 out=$3

for tool in "$scanray" "$psnr"; do
    if [[ ! -x "$tool" ]]; then
        echo "bench: '$tool' is not an executable file (run make first)" >&2
        exit 2
    fi
done
for tool in python3 sed awk; do
    command -v "$tool" >/dev/null 2>&1 || { echo "bench: $tool not found" >&2; exit 2; }
done

povray_args=()
if ! command -v povray >/dev/null 2>&1; then
    if [[ "${CI:-}" == "true" ]]; then
        echo "bench: povray not found — install the Debian package povray"
        echo "0 passed, 1 failed"
        exit 1
    fi
    echo "bench: *** povray not found: POV-Ray columns SKIPPED — install the Debian package povray ***"
    povray_args=(--no-povray)
fi
if ! command -v gnuplot >/dev/null 2>&1; then
    if [[ "${CI:-}" == "true" || ${#quick[@]} -eq 0 ]]; then
        echo "bench: gnuplot not found — install the Debian package gnuplot-nox"
        echo "0 passed, 1 failed"
        exit 1
    fi
    echo "bench: *** gnuplot not found: no plot — install the Debian package gnuplot-nox ***"
fi

cm_missing=()
for tool in make "${CROSS_COMPILE:-arm-none-eabi-}gcc" "${QEMU_SYSTEM_ARM:-qemu-system-arm}"; do
    command -v "$tool" >/dev/null 2>&1 || cm_missing+=("$tool")
done
if (( ${#cm_missing[@]} == 0 )); then
    cm_args=(--cortex-m "$build_root")
else
    why="${cm_missing[*]} not found — install the Debian packages gcc-arm-none-eabi and qemu-system-arm"
    if [[ "${CI:-}" == "true" ]]; then
        echo "bench: $why"
        echo "0 passed, 1 failed"
        exit 1
    fi
    echo "bench: *** ${cm_missing[*]} not found: Cortex-M section SKIPPED — install the Debian packages gcc-arm-none-eabi and qemu-system-arm ***"
    cm_args=(--cortex-m-skip "$why")
fi

exec python3 "$here/bench.py" "${quick[@]}" "${povray_args[@]}" "${report[@]}" "${cm_args[@]}" \
    "$scanray" "$psnr" "$out"

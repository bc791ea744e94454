#!/usr/bin/env bash
# tests/bench/run.sh - what accuracy costs in time (tests/bench/README.md).
#
# usage: tests/bench/run.sh [--quick] [--report-dir DIR] [--build-root O] SCANRAY PSNR OUTDIR
#
# Runs cortex_m.py (-> OUTDIR/cortex_m.csv), boards.py (-> OUTDIR/boards.csv), measure.py (-> OUTDIR/results.csv),
# report.py (-> REPORT.md and accuracy_vs_time.png in DIR: tests/bench/, or
# OUTDIR with --quick) and check.py (the numbers are sane; never a timing
# threshold). Last line "N passed, M failed"; exit 1 if any failed, 2 on a
# usage error. A missing povray, gnuplot or Cortex-M tool skips its part with a
# message naming the Debian package; with CI=true (or gnuplot in a full run)
# it is a failure.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
quick=() report_dir="" build_root=$here/../../build
while (( $# > 0 )); do
    case $1 in
        --quick) quick=(--quick); shift ;;
        --report-dir) report_dir=$2; shift 2 ;;
        --build-root) build_root=$2; shift 2 ;;
        -*) echo "bench: unknown option $1" >&2; exit 2 ;;
        *) break ;;
    esac
done
if (( $# != 3 )) || [[ ! -x $1 || ! -x $2 ]]; then
    echo "usage: tests/bench/run.sh [--quick] [--report-dir DIR] [--build-root O] SCANRAY PSNR OUTDIR" >&2
    echo "       (SCANRAY and PSNR: executables; run make first)" >&2
    exit 2
fi
out=$3
[[ -n $report_dir ]] || { (( ${#quick[@]} )) && report_dir=$out || report_dir=$here; }
mkdir -p "$out/bin" "$report_dir" || exit 2
rm -f "$out"/{results.csv,meta.json,cortex_m.csv,cortex_m.json,boards.csv,boards.json,skipped.txt}

fail() { echo "bench: $1"; echo "0 passed, 1 failed"; exit 1; }
# missing TOOL PACKAGE WHAT: fail under CI, else note WHAT as skipped
missing() {
    command -v "$1" >/dev/null 2>&1 && return 1
    [[ ${CI:-} == true ]] && fail "$1 not found — install the Debian package $2"
    echo "$1 not found: $3 skipped — install the Debian package $2" >>"$out/skipped.txt"
    echo "bench: *** $1 not found: $3 SKIPPED — install the Debian package $2 ***"
}
for tool in python3 sed awk make; do command -v "$tool" >/dev/null || fail "$tool not found"; done
povray=()
missing povray povray "POV-Ray columns" && povray=(--no-povray)
if (( ${#quick[@]} == 0 )) && ! command -v gnuplot >/dev/null 2>&1; then
    fail "gnuplot not found — install the Debian package gnuplot-nox"
fi
missing gnuplot gnuplot-nox "the plot"
cm=yes
missing "${CROSS_COMPILE:-arm-none-eabi-}gcc" gcc-arm-none-eabi "Cortex-M section" && cm=
[[ -n $cm ]] && missing "${QEMU_SYSTEM_ARM:-qemu-system-arm}" qemu-system-arm "Cortex-M section" && cm=

# measure one binary: others may rebuild build/host/ while the bench runs
cp "$1" "$out/bin/scanray" && cp "$2" "$out/bin/sr_psnr" || exit 2
if [[ -n $cm ]]; then
    python3 "$here/cortex_m.py" "${quick[@]}" "$build_root" "$out" || fail "cortex_m.py failed"
    # the board table: every port with size and cycles targets (a port whose
    # tools are missing is named in it; check.py fails on it under CI)
    python3 "$here/boards.py" "$build_root" "$out" || fail "boards.py failed"
fi
python3 "$here/measure.py" "${quick[@]}" "${povray[@]}" "$out/bin/scanray" "$out/bin/sr_psnr" "$out" \
    || fail "measure.py failed"
python3 "$here/report.py" "$out" "$report_dir" || fail "report.py failed"
# the budget section: budget.csv, appended to REPORT.md, budget_vs_psnr.png
python3 "$here/budget.py" "${quick[@]}" "$out/bin/scanray" "$out/bin/sr_psnr" "$out" "$report_dir" \
    || fail "budget.py failed"
exec python3 "$here/check.py" "$out" "$report_dir"

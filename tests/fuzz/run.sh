#!/usr/bin/env bash
# tests/fuzz/run.sh FUZZER WORKDIR SECONDS - run libFuzzer on the scene parser
# for a bounded time, seeded with the bundled scenes and the regressions
# (SR_FUZZ_SEEDS=DIR: seeded from DIR and regressions-blob/ instead).
# A crash leaves its input in WORKDIR/crashes/ and fails the run: copy it to
# tests/fuzz/regressions/ (named for what it found) and fix the core.
set -u
fuzzer=$1
work=$2
seconds=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/corpus" "$work/crashes"
if [ -n "${SR_FUZZ_SEEDS:-}" ]; then   # another target's seeds (compiled scenes)
    cp "$SR_FUZZ_SEEDS"/* "$here"/regressions-blob/* "$work/corpus/" 2>/dev/null
else
    cp "$here"/../../scenes/*.pov "$here"/../parity/directives/*.pov "$here"/../parity/shapes/*.pov \
        "$here"/../parity/patterns/*.pov \
       "$here"/regressions/* "$work/corpus/" 2>/dev/null
fi
"$fuzzer" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$work/crashes/" -print_final_stats=1 "$work/corpus" >"$work/fuzz.log" 2>&1
rc=$?
grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+ *DONE)" "$work/fuzz.log" | sed 's/^/fuzz: /'
if [ $rc -ne 0 ] || [ -n "$(ls -A "$work/crashes")" ]; then
    echo "fuzz: FAIL - crash inputs in $work/crashes:"
    ls "$work/crashes"
    tail -40 "$work/fuzz.log"
    echo "0 passed, 1 failed"
    exit 1
fi
echo "fuzz: ${seconds}s without a crash"
echo "1 passed, 0 failed"

#!/usr/bin/env bash
# tests/fuzz/replay.sh FUZZER DIR - run every saved crash input once more.
set -u
fuzzer=$1
dir=$2
n=0
fail=0
for f in "$dir"/*; do
    [ -e "$f" ] || continue
    n=$((n + 1))
    if ! "$fuzzer" "$f" >/dev/null 2>&1; then
        echo "fuzz-regression: $(basename "$f") FAIL"
        fail=$((fail + 1))
    fi
done
echo "fuzz-regression: $n inputs replayed"
echo "$((n - fail)) passed, $fail failed"
[ $fail -eq 0 ]

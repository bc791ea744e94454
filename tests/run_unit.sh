#!/usr/bin/env bash
# tests/run_unit.sh RUN_TARGET BIN... - run cmocka unit-test binaries (under
# qemu-user when RUN_TARGET is set, for cross builds) and total the results.
set -u
run_target=$1
shift
pass=0
fail=0
failed=()
for bin in "$@"; do
    name=$(basename "$bin")
    # shellcheck disable=SC2086
    if out=$($run_target "$bin" 2>&1); then
        pass=$((pass + 1))
        echo "unit: $name PASS ($(grep -cE '^\[       OK \]' <<<"$out") cases)"
    else
        fail=$((fail + 1))
        failed+=("$name")
        echo "unit: $name FAIL"
        echo "$out" | sed 's/^/    /'
    fi
done
[ ${#failed[@]} -gt 0 ] && echo "unit: failed: ${failed[*]}"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

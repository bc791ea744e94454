#!/usr/bin/env bash
# tests/core_rules.sh LIB NM [PUBLIC_SYMS [PREFIX]] - the core's standing
# rules, checked on every `make check`: freestanding headers only, no heap,
# no mutable globals, nothing but mem* needed from outside the archive, and
# (with PUBLIC_SYMS, one name a line) nothing exported but the public API;
# PREFIX is what the archive's names start with instead of sr_ (the fixed
# core's public names are renamed sr_fx_*).
set -u
lib=$1
nm=${2:-nm}
public=${3:-}
prefix=${4:-sr_}
fail=0
bad() { echo "core-rules: FAIL: $*"; fail=$((fail + 1)); }
if [ ! -f "$lib" ] || ! "$nm" "$lib" > /dev/null; then
    echo "core-rules: FAIL: cannot read the archive '$lib'"
    echo "0 passed, 1 failed"
    exit 1
fi

hdrs=$(grep -hoE '#\s*include\s*<[^>]+>' src/*.[ch] include/scanray/*.h | sed -E 's/.*<([^>]+)>.*/\1/' | sort -u)
for h in $hdrs; do
    case $h in
        stdint.h|stddef.h|stdbool.h|float.h|limits.h|stdarg.h) ;;
        *) bad "hosted header <$h> in the core: $(grep -lE "#\s*include\s*<$h>" src/*.[ch] include/scanray/*.h | tr '\n' ' ')" ;;
    esac
done
heap=$(grep -nE '\b(malloc|calloc|realloc|free)\s*\(' src/*.[ch] include/scanray/*.h)
[ -n "$heap" ] && bad "heap calls in the core: $heap"

undef=$("$nm" -u "$lib" | awk 'NF {print $NF}' | grep -v ':$' | sort -u | grep -vE '^(memcpy|memset|memmove|memcmp)$')
[ -n "$undef" ] && bad "$lib needs symbols beyond mem*: $(echo $undef)"

# mutable globals: any object in .data, .bss or COMMON (tables of pointers
# land in .data.rel.ro: read-only once relocated, so they are allowed)
objdump=${OBJDUMP:-${nm%nm}objdump}
globals=$("$objdump" -t "$lib" | awk '$0 ~ / O / {print}' | grep -E '\s(\.data|\.bss|\.sdata|\.sbss|\*COM\*)(\.[^ ]*)?\s' \
          | grep -v '\.data\.rel\.ro' | awk '{print $NF}' | sort -u)
[ -n "$globals" ] && bad "writable data in the core (no mutable globals allowed): $(echo $globals)"

if [ -n "$public" ]; then
    extra=$("$nm" -g --defined-only "$lib" | awk 'NF == 3 {print $3}' | sed "s/^$prefix/sr_/" | sort -u | \
            comm -23 - <(sort -u "$public"))
    [ -n "$extra" ] && bad "$lib exports names outside the public API (include/scanray/): $(echo $extra)"
fi

if [ $fail -eq 0 ]; then
    echo "core-rules: freestanding headers, no heap, no mutable globals, nm -u: $("$nm" -u "$lib" | awk 'NF {print $NF}' | grep -v ':$' | sort -u | tr '\n' ' ')"
    echo "1 passed, 0 failed"
else
    echo "0 passed, 1 failed"
    exit 1
fi

#!/usr/bin/env bash
# tests/object_types.sh [CC] - adding an object type is a list of compiler
# errors, and README's "Adding an object type" is that list. A copy of the
# core gets one more sr_obj_type value; each core file is compiled (float
# and fixed) with -Wswitch-enum. Every function the compiler names must be
# in the README's list, every function of the list must be named, and no
# file may fail to compile for another reason.
set -u
cc=${1:-cc}
fail=0
bad() { echo "object-types: FAIL: $*"; fail=$((fail + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r src include "$tmp/"
sed -i -E 's/(typedef enum sr_obj_type \{[^}]*SR_OBJ_BOX)/\1, SR_OBJ_NEW_TYPE_TEST/' "$tmp/src/scene.h"
grep -q 'SR_OBJ_NEW_TYPE_TEST' "$tmp/src/scene.h" || bad "cannot add a type to sr_obj_type in src/scene.h"

# file:line of each "not handled in switch", then the function around it
: > "$tmp/hits"
for f in "$tmp"/src/*.c; do
    for fx in 0 1; do
        "$cc" -std=c99 -ffreestanding -fsyntax-only -Wswitch-enum -DSR_FIXED=$fx -I"$tmp/include" -I"$tmp/src" \
            "$f" 2> "$tmp/err" || bad "$(basename "$f") (SR_FIXED=$fx) does not compile: $(head -3 "$tmp/err")"
        grep "SR_OBJ_NEW_TYPE_TEST.* not handled in switch" "$tmp/err" | cut -d: -f1,2 >> "$tmp/hits"
    done
done
found=$(sort -u "$tmp/hits" | while IFS=: read -r file line; do
    head -n "$line" "$file" | grep -E '^[a-z].*\(' | tail -1 | sed -E 's/\(.*//; s/.*[ *]//'
done | sort -u)
[ "$(echo "$found" | grep -c .)" -ge 10 ] || bad "the compiler named only: $found"

# the bullet list of the section (its "- " items and their continued lines)
listed=$(sed -n '/^### Adding an object type/,/^The compiler cannot list these/p' README.md | grep -E '^(- |  )' |
         grep -oE '`sr_[a-z0-9_]+`' | tr -d '`' | sort -u)
[ -n "$listed" ] || bad "README.md has no 'Adding an object type' list"
for fn in $found; do
    echo "$listed" | grep -qx "$fn" || bad "$fn switches over sr_obj_type but is not in README's list"
done
for fn in $listed; do
    echo "$found" | grep -qx "$fn" || bad "README lists $fn, but the compiler does not name it"
done
if [ $fail -eq 0 ]; then
    echo "object-types: a new type is $(sort -u "$tmp/hits" | wc -l) compiler warnings in $(echo "$found" | wc -l) functions, all in README"
    echo "1 passed, 0 failed"
    exit 0
fi
echo "0 passed, 1 failed"
exit 1

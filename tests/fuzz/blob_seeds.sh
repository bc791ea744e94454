#!/bin/sh
# tests/fuzz/blob_seeds.sh CLI DIR - the bundled scenes and the parity
# scenes of every object kind and pattern compiled (both maths, and each
# math alone) into DIR: the blob fuzzers' seeds. Made at run time so
# they always have the current format version.
set -eu
cli=$1
dir=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$dir"
for f in "$here"/../../scenes/*.pov; do
    n=$(basename "$f" .pov)
    [ "$n" = many_spheres ] && continue      # 98 KB: past the fuzzer's -max_len
    "$cli" --compile -o "$dir/$n.srb" "$f"
    "$cli" --compile --math fixed -o "$dir/$n-fixed.srb" "$f"
    "$cli" --compile --math float -o "$dir/$n-float.srb" "$f"
done
# the version 2 kinds: shapes, meshes (with transforms), transformed
# objects, patterns and sky_sphere; a seed past -max_len (8192) is left out
for f in "$here"/../parity/shapes/*.pov "$here"/../parity/xform/*.pov "$here"/../parity/patterns/*.pov; do
    n=$(basename "$(dirname "$f")")-$(basename "$f" .pov)
    for m in both fixed float; do
        if [ "$m" = both ]; then "$cli" --compile -o "$dir/$n.srb" "$f" 2>/dev/null || continue
        else "$cli" --compile --math "$m" -o "$dir/$n-$m.srb" "$f" 2>/dev/null || continue; fi
    done
done
for f in "$dir"/*.srb; do
    [ "$(wc -c < "$f")" -le 8192 ] || rm -f "$f"
done

#!/bin/sh
# tests/fuzz/blob_seeds.sh CLI DIR - the bundled scenes compiled (both maths,
# and each math alone) into DIR: the blob fuzzers' seeds. Made at run time so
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

#!/usr/bin/env bash
# tests/cli/run.sh - black-box tests of the host CLI: usage and scene errors,
# hostile input, output-file safety, stdout and streaming, determinism, the
# effect-plan counters (--stats), shadow-acne twins, pixel formats, --mem and
# --gamma; then a selection of them again under --math fixed (skipped, and
# reported as such, when the binary has no fixed-point core). Every case asserts
# something the CLI or the core could get wrong.
#
# usage: tests/cli/run.sh SCANRAY OUTDIR
#
#   SCANRAY  the host CLI (build/host/scanray)
#   OUTDIR   scratch folder for scenes and renders, one subfolder per case
#
# Environment:
#   RUN_TARGET   command prefix for every scanray run, e.g. "qemu-arm -L
#                /usr/arm-linux-gnueabihf" for a cross build; empty natively
#   CLI_CASES    space-separated globs of case names to run (default: all)
#   CLI_TIMEOUT  seconds one scanray run may take before it counts as a hang
#                (default 120)
#
# Needs bash, python3 (tests/cli/helpers.py), coreutils (timeout, cmp, stat).
# Output: one line per case, "cli: NAME PASS|FAIL (detail)", then
# "N passed, M failed" as the last line. Exit 0 if all passed, 1 if any
# failed, 2 on a usage error of this script.
set -uo pipefail

if (( $# != 2 )); then
    echo "usage: tests/cli/run.sh SCANRAY OUTDIR" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
read -r -a run_target <<< "${RUN_TARGET:-}"   # word-split on purpose: "qemu-arm -L DIR"
tmo=${CLI_TIMEOUT:-120}
helpers=$here/helpers.py
# the interpreter itself, not a version-manager shim (each shim call costs ~0.5 s)
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) || python=python3

if [[ ! -x "$1" ]]; then
    echo "cli: '$1' is not an executable file" >&2
    exit 2
fi
scanray=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2" || exit 2
out=$(cd "$2" && pwd)
scenes=$root/scenes

# ---- helpers -------------------------------------------------------------------

# sr OUT ERR ARGS...: run scanray (under RUN_TARGET, with a hang guard), stdout
# to OUT, stderr to ERR, stdin from /dev/null; sets rc. The options in $math
# (--math fixed for the fixed_* cases) go first.
rc=0
math=()
sr() {
    local o=$1 e=$2
    shift 2
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" "${math[@]}" "$@" >"$o" 2>"$e" </dev/null
    rc=$?
}
# the same command line, for helpers.py to run itself
sr_cmd=("${run_target[@]}" "$scanray")

why=""
fail_() { why="$*"; return 1; }
first_line() { head -n 1 "$1" | cut -c 1-160; }

# expect_rc N ERR: the last run exited N
expect_rc() {
    if (( rc != $1 )); then
        fail_ "exit $rc, expected $1: $(first_line "$2")"
        return 1
    fi
}
# a run that fails must fail cleanly: exit 1 or 2, a message, no signal, no
# sanitizer report, no hang
expect_clean_failure() {
    local err=$1
    if (( rc == 124 || rc == 137 )); then fail_ "hang: killed after ${tmo}s"; return 1; fi
    if (( rc >= 128 )); then fail_ "killed by signal $((rc - 128)): $(first_line "$err")"; return 1; fi
    if grep -qE 'Sanitizer|runtime error:' "$err"; then fail_ "sanitizer: $(grep -m1 -E 'Sanitizer|runtime error:' "$err")"; return 1; fi
    if (( rc != 1 && rc != 2 )); then fail_ "exit $rc, expected 1 or 2: $(first_line "$err")"; return 1; fi
    if [[ ! -s "$err" ]]; then fail_ "exit $rc with nothing on stderr"; return 1; fi
    if ! grep -q '^scanray: ' "$err"; then fail_ "stderr does not start 'scanray: ': $(first_line "$err")"; return 1; fi
}
expect_empty() {   # FILE WHAT
    if [[ -s "$1" ]]; then fail_ "$2 not empty ($(wc -c <"$1") bytes): $(head -c 80 "$1" | tr -c '[:print:]' '.')"; return 1; fi
}
expect_ppm() {     # FILE W H: exactly "P6\nW H\n255\n" and W*H*3 bytes after it
    local hdr size want
    hdr=$(printf 'P6\n%d %d\n255\n_' "$2" "$3")
    hdr=${hdr%_}
    if ! cmp -s <(printf '%s' "$hdr") <(head -c "${#hdr}" "$1"); then
        fail_ "$(basename "$1"): header $(head -c "${#hdr}" "$1" | od -An -c | tr -s ' ' | head -c 80), expected P6\\n$2 $3\\n255\\n"
        return 1
    fi
    size=$(stat -c %s "$1")
    want=$(( ${#hdr} + $2 * $3 * 3 ))
    (( size == want )) || { fail_ "$(basename "$1"): $size bytes, expected $want"; return 1; }
}
expect_same() {    # A B WHAT
    if ! cmp -s "$1" "$2"; then
        fail_ "$3: $(cmp "$1" "$2" 2>&1 | head -n 1), $(cmp -l "$1" "$2" 2>/dev/null | wc -l) bytes differ"
        return 1
    fi
}
no_tmp_files() {   # DIR: nothing named *.tmp.* in it
    local t
    t=$(find "$1" -maxdepth 1 -name '*.tmp.*' -printf '%f ' | head -c 200)
    if [[ -n "$t" ]]; then fail_ "temporary files left behind: $t"; return 1; fi
}
stat_of() {        # ERRFILE NAME -> value of NAME=value
    sed -n "s/^$2=//p" "$1" | head -n 1
}

# ---- scenes ----------------------------------------------------------------------

cases_dir=$out/cases
rm -rf "$cases_dir"
mkdir -p "$cases_dir"
S=$out/scenes
mkdir -p "$S"

: > "$S/empty.pov"
# line 6, column 1 is 'torus'
cat > "$S/torus.pov" <<'EOF'
// a scene with one object outside the subset
#version 3.7;
camera { location <0, 1, -5> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { color rgb 1 } }
torus { 1, 0.25 pigment { color rgb 1 } }
EOF
# line 3, column 13 is 'Foo'
cat > "$S/undeclared.pov" <<'EOF'
camera { location <0, 1, -5> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, Foo pigment { color rgb 1 } }
EOF
# the sphere's block never closes: the error is at the end of the file (line 4)
cat > "$S/unclosed.pov" <<'EOF'
camera { location <0, 1, -5> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphere { 0, 1 pigment { color rgb 1 }
EOF
cat > "$S/include.pov" <<'EOF'
#include "foo.inc"
sphere { 0, 1 }
EOF

# ---- cases ------------------------------------------------------------------------

# usage_case SUBSTRING ARGS...: exit 2, the message on stderr names SUBSTRING, stdout empty
usage_case() {
    local d=$1 want=$2
    shift 2
    sr "$d/out" "$d/err" "$@"
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qF -- "$want" "$d/err" || { fail_ "message does not mention '$want': $(first_line "$d/err")"; return 1; }
    grep -q '^scanray: ' "$d/err" || { fail_ "message not prefixed 'scanray: '"; return 1; }
    why=$(first_line "$d/err")
}
balls=$scenes/soft_2x2.pov
c_usage_unknown_option()  { usage_case "$1" "--bogus" --bogus "$balls"; }
c_usage_missing_scene()   { usage_case "$1" "no scene" -W 64 -H 48; }
c_usage_two_scenes()      { usage_case "$1" "more than one scene" "$balls" "$scenes/soft_16x16.pov"; }
c_usage_width_zero()      { usage_case "$1" "'0'" -W 0 "$balls"; }
c_usage_width_huge()      { usage_case "$1" "99999999999" -W 99999999999 "$balls"; }
c_usage_width_abc()       { usage_case "$1" "abc" -W abc "$balls"; }
c_usage_height_negative() { usage_case "$1" "-5" -H -5 "$balls"; }
c_usage_gamma_zero()      { usage_case "$1" "gamma" --gamma 0 "$balls"; }
c_usage_gamma_x()         { usage_case "$1" "gamma" --gamma x "$balls"; }
c_usage_threads_zero()    { usage_case "$1" "thread" -j 0 "$balls"; }
c_usage_lines_reversed()  { usage_case "$1" "5:2" --lines 5:2 "$balls"; }
c_usage_lines_past_height() { usage_case "$1" "height" -W 64 -H 48 --lines 40:49 "$balls"; }
c_usage_format_bogus()    { usage_case "$1" "bogus" --format bogus "$balls"; }
c_usage_math_bogus()      { usage_case "$1" "bogus" --math bogus "$balls"; }
c_usage_missing_value()   { usage_case "$1" "-W" "$balls" -W; }

c_help() {
    local d=$1
    sr "$d/out" "$d/err" --help
    expect_rc 0 "$d/err" || return 1
    grep -q '^usage: scanray' "$d/out" || { fail_ "no 'usage: scanray' on stdout"; return 1; }
    expect_empty "$d/err" stderr || return 1
    why="$(wc -l <"$d/out") lines"
}
c_version() {
    local d=$1
    sr "$d/out" "$d/err" --version
    expect_rc 0 "$d/err" || return 1
    grep -qE '^scanray [0-9]+\.[0-9]+' "$d/out" || { fail_ "stdout: $(first_line "$d/out")"; return 1; }
    expect_empty "$d/err" stderr || return 1
    why=$(first_line "$d/out")
}
# --version must not promise a core that --math cannot select
c_version_names_cores() {
    local d=$1 v fixed_ok
    sr "$d/v" "$d/verr" --version
    v=$(first_line "$d/v")
    sr "$d/out" "$d/err" --math fixed -q -W 8 -H 6 -o "$d/f.ppm" "$S/empty.pov"
    fixed_ok=$rc
    if (( fixed_ok == 0 )) && ! grep -qi fixed <<<"$v"; then
        fail_ "--math fixed works but --version says: $v"; return 1
    fi
    if (( fixed_ok != 0 )) && grep -qi fixed <<<"$v"; then
        fail_ "--version says '$v' but --math fixed exits $fixed_ok: $(first_line "$d/err")"; return 1
    fi
    why="$v; --math fixed exit $fixed_ok"
}

# ---- scene errors

c_scene_unsupported_keyword() {
    local d=$1 want="scanray: $S/torus.pov:6:1: unsupported keyword 'torus': its quartic cannot be solved stably in Q16.16 (a scene means the same in both maths)"
    sr "$d/out" "$d/err" -q -W 64 -H 48 "$S/torus.pov"
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    [[ "$(cat "$d/err")" == "$want" ]] || { fail_ "stderr '$(cat "$d/err")', expected '$want'"; return 1; }
}
c_scene_undeclared() {
    local d=$1 want="scanray: $S/undeclared.pov:3:13: undeclared identifier 'Foo'"
    sr "$d/out" "$d/err" -q -W 64 -H 48 "$S/undeclared.pov"
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    [[ "$(cat "$d/err")" == "$want" ]] || { fail_ "stderr '$(cat "$d/err")', expected '$want'"; return 1; }
}
c_scene_unclosed_brace() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 64 -H 48 "$S/unclosed.pov"
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qE "^scanray: $S/unclosed.pov:4:1: .*end of file" "$d/err" ||
        { fail_ "expected '$S/unclosed.pov:4:1: ... end of file', got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$S/##")
}
c_scene_include() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 64 -H 48 "$S/include.pov"
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qE "^scanray: $S/include.pov:1:[0-9]+: .*foo\.inc" "$d/err" ||
        { fail_ "expected '$S/include.pov:1:COL: ... foo.inc', got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$S/##")
}
c_scene_missing_file() {   # reading the scene is I/O: exit 1
    local d=$1
    sr "$d/out" "$d/err" -q -W 64 -H 48 "$d/no-such-scene.pov"
    expect_rc 1 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qF "$d/no-such-scene.pov" "$d/err" || { fail_ "message does not name the file: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}

# ---- hostile input: never a crash, always a message

hostile_case() {   # DIR KIND: generated scene must fail cleanly
    local d=$1 kind=$2
    "$python" "$helpers" gen "$kind" "$d/$kind.pov" >/dev/null || { fail_ "gen $kind"; return 1; }
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/$kind.pov"
    expect_clean_failure "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    why="exit $rc: $(first_line "$d/err" | sed "s#$d/##")"
}
c_hostile_random_1mb()     { hostile_case "$1" urandom; }
c_hostile_token_soup_1mb() { hostile_case "$1" tokens; }
c_hostile_nested_parens()  { hostile_case "$1" parens; }
c_hostile_nested_braces()  { hostile_case "$1" braces; }
c_hostile_nested_blocks()  { hostile_case "$1" sphere_braces; }
c_hostile_nested_vectors() { hostile_case "$1" vectors; }
c_hostile_unary_chain()    { hostile_case "$1" unary; }
c_hostile_nul_byte() {
    local d=$1
    hostile_case "$d" nul || return 1
    grep -qE "^scanray: $d/nul.pov:2:15: " "$d/err" || { fail_ "error not located at 2:15: $(first_line "$d/err")"; return 1; }
}
# NUMBER in a scene that renders fine otherwise: must be 'number out of range'
number_case() {
    local d=$1 num=$2
    printf 'camera { location <0, 0, -5> look_at 0 }\nlight_source { <2, 3, -4> color rgb 1 }\nsphere { 0, %s pigment { color rgb 1 } }\n' "$num" > "$d/num.pov"
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/out.ppm" "$d/num.pov"
    if (( rc == 0 )); then fail_ "radius $num accepted (exit 0)"; return 1; fi
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    grep -qE "^scanray: $d/num.pov:3:[0-9]+: number (.* )?out of range" "$d/err" ||
        { fail_ "expected 'num.pov:3:COL: number [N ]out of range', got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_hostile_number_1e999()    { number_case "$1" 1e999; }
c_hostile_number_26_digits() { number_case "$1" 99999999999999999999999999; }
c_hostile_number_neg_1e40() { number_case "$1" -1e40; }
c_hostile_absurd_size() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 99999999999 -H 99999999999 "$S/empty.pov"
    expect_rc 2 "$d/err" || return 1
    sr "$d/out" "$d/err" -q -W 16385 -H 10 "$S/empty.pov"
    expect_rc 2 "$d/err" || return 1
    sr "$d/out" "$d/err" -q -W 10 -H -1 "$S/empty.pov"
    expect_rc 2 "$d/err" || return 1
    # the largest legal frame, one row of it: exit 0 and exactly one raw row
    sr "$d/row" "$d/err" -q -W 16384 -H 16384 --lines 16383:16384 "$S/empty.pov"
    expect_rc 0 "$d/err" || return 1
    [[ $(wc -c <"$d/row") -eq $((16384 * 3)) ]] || { fail_ "16384x16384 --lines 16383:16384 wrote $(wc -c <"$d/row") bytes, expected $((16384 * 3))"; return 1; }
}
c_hostile_huge_file() {    # larger than the CLI's 64 MiB scene limit (a sparse file)
    local d=$1
    truncate -s 65M "$d/huge.pov" || { fail_ "truncate"; return 1; }
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/huge.pov"
    rm -f "$d/huge.pov"
    expect_clean_failure "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    why="exit $rc: $(first_line "$d/err" | sed "s#$d/##")"
}
c_hostile_20000_declares() {
    local d=$1
    "$python" "$helpers" gen declares "$d/declares.pov" >/dev/null
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 "$d/declares.pov"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 32 24 || return 1
    # the sphere of radius V19999/19999 = 1 fills the middle: not background
    local mid
    mid=$(tail -c +$(( 13 + (12 * 32 + 16) * 3 + 1 )) "$d/out.ppm" | head -c 3 | od -An -tu1 | tr -s ' ')
    [[ "$mid" != " 0 0 0" ]] || { fail_ "centre pixel is background: the declared radius was lost"; return 1; }
}
c_hostile_nested_comments() {
    local d=$1
    "$python" "$helpers" gen comments "$d/c.pov" >/dev/null
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 "$d/c.pov"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 32 24 || return 1
}
c_hostile_empty_file() {   # default camera, no objects: all background (black)
    local d=$1 h
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 "$S/empty.pov"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 32 24 || return 1
    h=$("$python" "$helpers" bytes "$d/out.ppm" 13)
    [[ "$h" == "0:$((32 * 24 * 3))" ]] || { fail_ "pixel bytes (value:count) $h, expected all 0"; return 1; }
}

# ---- output files

old_content() {    # FILE: fill with bytes a render could never produce
    printf 'old content, not a PPM\n' > "$1"
    head -c 4096 /dev/zero | tr '\0' 'x' >> "$1"
    cp "$1" "$1.orig"
}
c_out_failed_run_keeps_file() {
    local d=$1
    mkdir -p "$d/o"
    old_content "$d/o/out.ppm"
    mv "$d/o/out.ppm.orig" "$d/orig"
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 -o "$d/o/out.ppm" "$S/torus.pov"
    expect_rc 2 "$d/err" || return 1
    expect_same "$d/orig" "$d/o/out.ppm" "bad scene changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 --mem 2000 -o "$d/o/out.ppm" "$balls"
    expect_rc 1 "$d/err" || return 1
    expect_same "$d/orig" "$d/o/out.ppm" "--mem 2000 changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
}
# a render that fails while writing: file size limit, SIGXFSZ ignored so the
# write returns EFBIG like a full disk would return ENOSPC
c_out_write_error_keeps_file() {
    local d=$1
    mkdir -p "$d/o"
    old_content "$d/o/out.ppm"
    mv "$d/o/out.ppm.orig" "$d/orig"
    ( trap '' XFSZ; ulimit -f 16; exec timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" \
        -q -W 200 -H 150 -o "$d/o/out.ppm" "$balls" ) >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_clean_failure "$d/err" || return 1
    expect_same "$d/orig" "$d/o/out.ppm" "failed write changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
    why=$(first_line "$d/err" | sed "s#$d/##")
}
# start a slow render to OUT in the background; wait until its temporary file
# exists; sets bg_pid
slow_w=1280 slow_h=960   # slow_render_bg's default image
slow_render_bg() {   # DIR OUT [W H]
    local d=$1 o=$2 w=${3:-$slow_w} h=${4:-$slow_h} _
    # seconds of work whatever the speed: focal blur at 1280x960 (soft_16x16
    # at 640x480 now ends within the 0.2 s the callers wait before a signal)
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -j 1 -W "$w" -H "$h" -o "$o" \
        "$scenes/dof_near.pov" >"$d/stdout" 2>"$d/err" </dev/null &
    bg_pid=$!
    for _ in $(seq 1 500); do
        compgen -G "$o.tmp.*" >/dev/null && return 0
        kill -0 "$bg_pid" 2>/dev/null || return 1
        sleep 0.02
    done
    return 1
}
c_out_interrupted_keeps_file() {   # SIGTERM mid-render: old file intact, no temporary left
    local d=$1
    mkdir -p "$d/o"
    old_content "$d/o/out.ppm"
    mv "$d/o/out.ppm.orig" "$d/orig"
    slow_render_bg "$d" "$d/o/out.ppm" || { wait; fail_ "no temporary file appeared during the render"; return 1; }
    sleep 0.2
    kill -TERM "$bg_pid"
    wait "$bg_pid"
    rc=$?
    expect_same "$d/orig" "$d/o/out.ppm" "interrupted render changed the output file" || return 1
    no_tmp_files "$d/o" || { why="after SIGTERM (exit $rc): $why"; return 1; }
    why="exit $rc"
}
c_out_atomic_replace() {
    local d=$1 ino0 ino1
    mkdir -p "$d/o"
    old_content "$d/o/out.ppm"
    mv "$d/o/out.ppm.orig" "$d/orig"
    ln "$d/o/out.ppm" "$d/o/link.ppm"          # a hard link keeps the old inode's bytes
    ino0=$(stat -c %i "$d/o/out.ppm")
    # this render must finish (within $tmo s even under qemu-user, where focal
    # blur runs ~20x slower), so a quarter of the signal tests' size per axis
    slow_render_bg "$d" "$d/o/out.ppm" 320 240 || { wait; fail_ "no temporary file appeared during the render"; return 1; }
    expect_same "$d/orig" "$d/o/out.ppm" "output file changed while rendering" || { kill "$bg_pid"; wait; return 1; }
    wait "$bg_pid"
    rc=$?
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/o/out.ppm" 320 240 || return 1
    ino1=$(stat -c %i "$d/o/out.ppm")
    (( ino0 != ino1 )) || { fail_ "same inode: the file was rewritten in place, not renamed over"; return 1; }
    expect_same "$d/orig" "$d/o/link.ppm" "the old file's other link changed" || return 1
    no_tmp_files "$d/o" || return 1
}
c_out_missing_directory() {
    local d=$1
    sr "$d/stdout" "$d/err" -q -W 32 -H 24 -o "$d/no/such/dir/out.ppm" "$balls"
    expect_rc 1 "$d/err" || return 1
    expect_empty "$d/stdout" stdout || return 1
    grep -qF "$d/no/such/dir/out.ppm" "$d/err" || { fail_ "message does not name the path: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_out_to_directory() {     # -o DIR: exit 1, the directory untouched, no temporary left
    local d=$1
    mkdir -p "$d/o/target"
    touch "$d/o/target/keep"
    sr "$d/stdout" "$d/err" -q -W 32 -H 24 -o "$d/o/target" "$balls"
    expect_rc 1 "$d/err" || return 1
    [[ -d "$d/o/target" && -e "$d/o/target/keep" ]] || { fail_ "the directory was replaced"; return 1; }
    no_tmp_files "$d/o" || return 1
    why=$(first_line "$d/err" | sed "s#$d/##")
}
# -o naming a FIFO: the image goes into it, and it stays a FIFO (a rename
# over it would leave the reader waiting and a regular file in its place)
c_out_fifo() {
    local d=$1 reader src _
    mkdir -p "$d/o"
    mkfifo "$d/o/pipe" || { fail_ "mkfifo"; return 1; }
    timeout 60 cat "$d/o/pipe" > "$d/got" &
    reader=$!
    sr "$d/stdout" "$d/err" -q -W 32 -H 24 -o "$d/o/pipe" "$balls"
    src=$rc
    for _ in $(seq 1 50); do kill -0 "$reader" 2>/dev/null || break; sleep 0.1; done
    kill "$reader" 2>/dev/null
    wait "$reader" 2>/dev/null
    [[ -p "$d/o/pipe" ]] || { fail_ "exit $src, and the FIFO was replaced by a $(stat -c %F "$d/o/pipe" 2>/dev/null || echo 'missing file')"; return 1; }
    rc=$src
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/got" 32 24 || { why="read from the FIFO: $why"; return 1; }
    no_tmp_files "$d/o" || return 1
}
# -o naming a character device (what -o /dev/null does): it stays a device.
# Never aims at the real /dev/null where it could be replaced: a private node
# made with mknod, or /dev/null only where this user cannot create files in /dev.
c_out_char_device() {
    local d=$1 dev
    mkdir -p "$d/o"
    if mknod "$d/o/null" c 1 3 2>/dev/null; then
        dev=$d/o/null
    elif [[ ! -w /dev ]]; then
        dev=/dev/null
    else
        why="skipped: cannot make a device node, and /dev is writable"
        return 0
    fi
    sr "$d/stdout" "$d/err" -q -W 32 -H 24 -o "$dev" "$balls"
    [[ -c "$dev" ]] || { fail_ "exit $rc, and -o $(basename "$dev") (a copy of /dev/null) was replaced by a $(stat -c %F "$dev")"; return 1; }
    expect_rc 0 "$d/err" || { why="-o $dev: $why"; return 1; }
    no_tmp_files "$d/o" || return 1
}
c_out_honours_umask() {    # a new output file gets the mode any file would: 0666 & ~umask
    local d=$1 m
    ( umask 077; exec timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -W 8 -H 6 \
        -o "$d/private.ppm" "$S/empty.pov" ) >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 0 "$d/err" || return 1
    m=$(stat -c %a "$d/private.ppm")
    [[ "$m" == 600 ]] || { fail_ "umask 077 gave mode $m, expected 600"; return 1; }
    ( umask 022; exec timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -W 8 -H 6 \
        -o "$d/public.ppm" "$S/empty.pov" ) >"$d/stdout" 2>"$d/err" </dev/null
    m=$(stat -c %a "$d/public.ppm")
    [[ "$m" == 644 ]] || { fail_ "umask 022 gave mode $m, expected 644"; return 1; }
}

# ---- stdout

c_stdout_refuses_tty() {
    local d=$1 r
    r=$("$python" "$helpers" pty "${sr_cmd[@]}" -q -W 32 -H 24 "$balls" 2>"$d/err")
    rc=${r% *}
    expect_rc 2 "$d/err" || return 1
    [[ "${r#* }" == 0 ]] || { fail_ "${r#* } bytes written to the terminal"; return 1; }
    grep -qi 'terminal' "$d/err" || { fail_ "message does not say 'terminal': $(first_line "$d/err")"; return 1; }
    r=$("$python" "$helpers" pty "${sr_cmd[@]}" -q -W 32 -H 24 -o - "$balls" 2>"$d/err")
    rc=${r% *}
    expect_rc 2 "$d/err" || { why="-o -: $why"; return 1; }
    [[ "${r#* }" == 0 ]] || { fail_ "-o -: ${r#* } bytes written to the terminal"; return 1; }
    # a file output with a terminal on stdout is fine
    r=$("$python" "$helpers" pty "${sr_cmd[@]}" -q -W 32 -H 24 -o "$d/f.ppm" "$balls" 2>"$d/err")
    rc=${r% *}
    expect_rc 0 "$d/err" || { why="-o FILE: $why"; return 1; }
    expect_ppm "$d/f.ppm" 32 24 || return 1
    why=$(first_line "$d/err")
}
c_stdout_pipe_p6() {
    local d=$1
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -W 64 -H 48 "$balls" 2>"$d/err" </dev/null | cat > "$d/a.ppm"
    rc=${PIPESTATUS[0]}
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/a.ppm" 64 48 || return 1
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -W 64 -H 48 -o - "$balls" 2>"$d/err" </dev/null | cat > "$d/b.ppm"
    rc=${PIPESTATUS[0]}
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/a.ppm" "$d/b.ppm" "no -o and -o - differ" || return 1
    sr "$d/c.ppm" "$d/err" -q -W 64 -H 48 -o "$d/file.ppm" "$balls"
    expect_same "$d/a.ppm" "$d/file.ppm" "pipe and file outputs differ" || return 1
    expect_empty "$d/c.ppm" "stdout with -o FILE" || return 1
}
c_stdout_closed_pipe() {
    local d=$1
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -o - "$scenes/soft_16x16.pov" -W 640 -H 480 \
        2>"$d/err" </dev/null | head -c 100 >/dev/null
    rc=${PIPESTATUS[0]}
    (( rc < 124 )) || { fail_ "exit $rc (signal or hang)"; return 1; }
    expect_empty "$d/err" stderr || return 1
    why="exit $rc"
}

c_stdout_write_error() {   # a full device on stdout: exit 1 and say so
    local d=$1
    [[ -c /dev/full && -w /dev/full ]] || { why="skipped: no /dev/full"; return 0; }
    timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" -q -W 64 -H 48 "$balls" >/dev/full 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_clean_failure "$d/err" || return 1
    why=$(first_line "$d/err")
}

c_ppm_header() {
    local d=$1 wh w h
    for wh in 64x48 1x1 7x3 333x2; do
        w=${wh%x*}; h=${wh#*x}
        sr "$d/$wh.ppm" "$d/err" -q -W "$w" -H "$h" "$balls"
        expect_rc 0 "$d/err" || return 1
        expect_ppm "$d/$wh.ppm" "$w" "$h" || return 1
    done
}

# the header and the first rows reach a pipe long before the frame is done
c_stream_first_rows() {   # rows leave as they are rendered, not when the frame is done
    local d=$1 r first total
    # 640x960: the pipe (64 KB, ~34 rows) and the thread's ring (32 rows) let
    # the renderer run at most ~14 % of the frame ahead of the reader
    r=$("$python" "$helpers" stream 640 960 10 "${sr_cmd[@]}" -q -j 1 -W 640 -H 960 -o - "$scenes/soft_16x16.pov")
    read -r first total bytes rc <<<"$r"
    [[ -n "${rc:-}" ]] || { fail_ "the stream reader failed: $r"; return 1; }
    (( rc == 0 )) || { fail_ "exit $rc"; return 1; }
    (( bytes == 15 + 640 * 960 * 3 )) || { fail_ "$bytes bytes, expected $((15 + 640 * 960 * 3))"; return 1; }
    awk -v f="$first" -v t="$total" 'BEGIN { exit !(f >= 0 && f < 0.25 * t) }' ||
        { fail_ "header + 10 rows after ${first} s of the renderer's ${total} s of CPU time"; return 1; }
    why="10 rows after ${first} s of ${total} s of CPU time"
}

# ---- determinism

c_det_threads() {
    local d=$1 sc j
    for sc in dof_near adaptive_17 many_spheres; do
        for j in 1 2 7; do
            sr "$d/$sc-j$j.ppm" "$d/err" -q -W 64 -H 48 -j "$j" "$scenes/$sc.pov"
            expect_rc 0 "$d/err" || return 1
        done
        expect_same "$d/$sc-j1.ppm" "$d/$sc-j2.ppm" "$sc -j 1 vs -j 2" || return 1
        expect_same "$d/$sc-j1.ppm" "$d/$sc-j7.ppm" "$sc -j 1 vs -j 7" || return 1
    done
}
bands_case() {     # DIR JOBS [OPTIONS...]: three --lines bands concatenate to the full frame
    local d=$1 j=$2 b
    shift 2
    sr "$d/full" "$d/err" -q -W 48 -H 240 -j "$j" "$@" "$scenes/dof_near.pov"
    expect_rc 0 "$d/err" || return 1
    : > "$d/cat"
    for b in 0:100 100:173 173:240; do
        sr "$d/band" "$d/err" -q -W 48 -H 240 -j "$j" --lines "$b" "$@" "$scenes/dof_near.pov"
        expect_rc 0 "$d/err" || { why="--lines $b: $why"; return 1; }
        cat "$d/band" >> "$d/cat"
    done
    expect_same "$d/full" "$d/cat" "bands 0:100 100:173 173:240 vs the full frame" || return 1
}
c_det_lines_bands()        { bands_case "$1" 1; }
c_det_lines_bands_j3()     { bands_case "$1" 3; }
c_det_lines_bands_rgb565() { bands_case "$1" 2 --format rgb565; }   # dither keyed on the image row

# ---- #include: the scene's folder, -L folders, POV-Ray's include folder

include_tree() {   # DIR: a scene in DIR/scene that includes parts.inc (in DIR/lib) and its own local.inc
    local d=$1
    mkdir -p "$d/scene" "$d/lib"
    printf '#declare Ball_R = 0.7;\n#include "local.inc"\n' > "$d/lib/parts.inc"
    printf 'sphere { <0, Ball_R, 0>, Ball_R pigment { rgb <1, 0.4, 0.2> } }\n' > "$d/scene/local.inc"
    printf '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 2, -5> look_at <0, 0.5, 0> }\nlight_source { <3, 6, -4> rgb 1 }\nplane { y, 0 pigment { rgb 0.8 } }\n#include "parts.inc"\n' > "$d/scene/main.pov"
    printf '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 2, -5> look_at <0, 0.5, 0> }\nlight_source { <3, 6, -4> rgb 1 }\nplane { y, 0 pigment { rgb 0.8 } }\n#declare Ball_R = 0.7;\nsphere { <0, Ball_R, 0>, Ball_R pigment { rgb <1, 0.4, 0.2> } }\n' > "$d/inline.pov"
}
c_include_search_path() {     # -L finds parts.inc; parts.inc's own include is found by the scene's folder
    local d=$1
    include_tree "$d"
    sr "$d/inc.ppm" "$d/err" -q -W 64 -H 48 -L "$d/lib" "$d/scene/main.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/inline.ppm" "$d/err" -q -W 64 -H 48 "$d/inline.pov"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/inc.ppm" "$d/inline.ppm" "the included scene vs the same text inline" || return 1
}
c_include_not_found() {       # without -L: the include's line:col, what was searched; no output file
    local d=$1
    include_tree "$d"
    sr "$d/out" "$d/err" -q -W 64 -H 48 -o "$d/none.ppm" "$d/scene/main.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qE "main\.pov:6:10: cannot include \"parts\.inc\": not found" "$d/err" ||
        { fail_ "no line:col or reason: $(first_line "$d/err")"; return 1; }
    [[ ! -e "$d/none.ppm" ]] || { fail_ "an output file was written"; return 1; }
    why=$(first_line "$d/err")
}
c_include_error_names_file() {   # an error inside an included file names that file
    local d=$1
    include_tree "$d"
    printf '\n  sphere { 0, -1 }\n' > "$d/lib/parts.inc"
    sr "$d/out" "$d/err" -q -W 64 -H 48 -L "$d/lib" "$d/scene/main.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qE "lib/parts\.inc:2:3: .*radius" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err")
}
c_include_self_bounded() {    # a file that includes itself: a clear limit, quickly
    local d=$1
    printf '#include "self.inc"\n' > "$d/self.inc"
    printf '#include "self.inc"\n' > "$d/loop.pov"
    sr "$d/out" "$d/err" -q -W 16 -H 16 "$d/loop.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qF "nested too deeply" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err")
}
c_usage_include_dir_missing() { usage_case "$1" "-L" "$balls" -L; }

# ---- row order (--order interlaced: for displays; files keep their order and bytes)

order_case() {     # DIR JOBS [OPTIONS...]: --order interlaced gives the top-down bytes
    local d=$1 j=$2
    shift 2
    sr "$d/top" "$d/err" -q -W 40 -H 77 -j "$j" "$@" "$scenes/dof_near.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/inter" "$d/err" -q -W 40 -H 77 -j "$j" --order interlaced "$@" "$scenes/dof_near.pov"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/top" "$d/inter" "--order interlaced vs top-down" || return 1
}
c_order_interlaced_ppm()        { order_case "$1" 1; }
c_order_interlaced_j3()         { order_case "$1" 3; }
c_order_interlaced_rgb565_band() { order_case "$1" 2 --format rgb565 --lines 9:70; }
c_order_interlaced_fixed()      { order_case "$1" 2 --math fixed --format gray8; }
c_order_top_down_named()        { order_case "$1" 2 --order top-down; }
c_usage_order_bogus()           { usage_case "$1" "zigzag" --order zigzag "$balls"; }
c_usage_order_missing()         { usage_case "$1" "--order" "$balls" --order; }

# ---- effect counters

# Scenes for the effect counters: one fixed geometry, the light varies.
stats_camera='camera { location <0, 2, -6> look_at <0, 0.5, 0> }'
stats_geometry='plane  { y, 0 pigment { color rgb 0.8 } }
sphere { <-1, 1, 0>, 1 pigment { color rgb <1, 0.2, 0.2> } }
box    { <0.5, 0, -0.5>, <1.5, 1, 0.5> pigment { color rgb <0.2, 1, 0.2> } }'
stats_scene() {    # NAME [TEXT...]: the camera (unless $cam is set), the geometry, TEXT
    local name=$1
    shift
    printf '%s\n' "${cam:-$stats_camera}" "$stats_geometry" "$@" > "$S/$name.pov"
}

c_stats_output() {
    local d=$1 k
    sr "$d/out.ppm" "$d/err" -q --stats -W 64 -H 48 -o - "$balls"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 64 48 || { why="stdout with --stats: $why"; return 1; }
    for k in pixels primary_rays shadow_rays reflection_rays; do
        grep -qE "^$k=[0-9]+$" "$d/err" || { fail_ "no '$k=N' line on stderr"; return 1; }
    done
    k=$(grep -cvE '^[a-z_0-9]+=[^ ]*$' "$d/err")
    (( k == 0 )) || { fail_ "$k stderr lines are not name=value: $(grep -m1 -vE '^[a-z_0-9]+=' "$d/err")"; return 1; }
    [[ $(stat_of "$d/err" pixels) == 3072 ]] || { fail_ "pixels=$(stat_of "$d/err" pixels), expected 3072"; return 1; }
}
# the work counted does not depend on the thread count, and a band counts its rows only
c_stats_threads_and_bands() {
    local d=$1 k a b sc
    for sc in reflect dof_near; do
        sr "$d/a.ppm" "$d/a.err" -q --stats -j 1 -W 64 -H 48 "$scenes/$sc.pov"
        expect_rc 0 "$d/a.err" || return 1
        sr "$d/b.ppm" "$d/b.err" -q --stats -j 3 -W 64 -H 48 "$scenes/$sc.pov"
        expect_rc 0 "$d/b.err" || return 1
        for k in pixels primary_rays shadow_rays reflection_rays; do
            a=$(stat_of "$d/a.err" $k)
            b=$(stat_of "$d/b.err" $k)
            [[ -n "$a" && "$a" == "$b" ]] || { fail_ "$sc: $k=$a with -j 1, $b with -j 3"; return 1; }
        done
    done
    sr "$d/c.ppm" "$d/c.err" -q --stats -j 2 -W 64 -H 48 --lines 10:20 "$scenes/dof_near.pov"
    expect_rc 0 "$d/c.err" || return 1
    a=$(stat_of "$d/c.err" pixels)
    b=$(stat_of "$d/c.err" primary_rays)
    # dof_near stops adaptively (blur.c): between its first batch (7) and 24 per pixel
    (( a == 640 && b >= 7 * 640 && b <= 24 * 640 )) || { fail_ "--lines 10:20 at width 64: pixels=$a primary_rays=$b, expected 640 and $((7 * 640))..$((24 * 640))"; return 1; }
}

# stats SCENE: run it at 64x48 with --stats; sets pixels primary shadow refl
stats() {
    local d=$1 sc=$2
    sr "$d/out.ppm" "$d/err" -q --stats -W 64 -H 48 -o "$d/out.ppm" "$sc"
    expect_rc 0 "$d/err" || return 1
    pixels=$(stat_of "$d/err" pixels)
    primary=$(stat_of "$d/err" primary_rays)
    shadow=$(stat_of "$d/err" shadow_rays)
    refl=$(stat_of "$d/err" reflection_rays)
    [[ -n "$pixels" && -n "$primary" && -n "$shadow" && -n "$refl" ]] || { fail_ "missing counters"; return 1; }
}
expect_eq() {      # WHAT GOT WANT
    (( $2 == $3 )) || { fail_ "$1=$2, expected $3"; return 1; }
    why="$1=$2"
}
key_light='light_source { <-3, 6, -4> color rgb 1 }'
camera_blur() {    # APERTURE SAMPLES
    printf 'camera { location <0, 2, -6> look_at <0, 0.5, 0> aperture %s blur_samples %s focal_point <0, 0.5, 0> }\n' "$1" "$2"
}
c_stats_no_blur() {
    stats_scene noblur "$key_light"
    stats "$1" "$S/noblur.pov" || return 1
    expect_eq primary_rays "$primary" "$pixels"
}
c_stats_blur_7() {
    cam=$(camera_blur 0.5 7) stats_scene blur7 "$key_light"
    stats "$1" "$S/blur7.pov" || return 1
    expect_eq primary_rays "$primary" "$((7 * pixels))"
}
c_stats_blur_aperture_0() {
    cam=$(camera_blur 0 7) stats_scene blur_ap0 "$key_light"
    stats "$1" "$S/blur_ap0.pov" || return 1
    expect_eq primary_rays "$primary" "$pixels"
}
c_stats_blur_samples_1() {
    cam=$(camera_blur 0.5 1) stats_scene blur_s1 "$key_light"
    stats "$1" "$S/blur_s1.pov" || return 1
    expect_eq primary_rays "$primary" "$pixels"
}
# ---- adaptive focal blur (confidence, variance: POV-Ray's stop, src/blur.c)
# blur_samples 24: POV-Ray's batches 7, 6, 6, then 4; the pixel stops after a
# batch once its variance test passes, so 7..24 rays a pixel.
c_stats_blur_adaptive_range() {
    local d=$1 sc
    for sc in dof_near dof_far; do
        stats "$d" "$scenes/$sc.pov" || return 1
        (( primary >= 7 * pixels && primary <= 24 * pixels )) ||
            { fail_ "$sc: primary_rays=$primary, expected $((7 * pixels))..$((24 * pixels))"; return 1; }
        # and it does stop early somewhere, and does not everywhere
        (( primary < 24 * pixels && primary > 7 * pixels )) ||
            { fail_ "$sc: primary_rays=$primary: no pixel adapted"; return 1; }
    done
    why="dof_far primary_rays=$primary of $((24 * pixels))"
}
c_stats_blur_variance_0() {
    cam='camera { location <0, 2, -6> look_at <0, 0.5, 0> aperture 0.5 blur_samples 24 variance 0 focal_point <0, 0.5, 0> }' \
        stats_scene blur_var0 "$key_light"
    stats "$1" "$S/blur_var0.pov" || return 1
    expect_eq primary_rays "$primary" "$((24 * pixels))"
}
c_stats_blur_minimum() {
    # blur_samples 20, 30: never below 20 (batches 7, 6, 6, 4: the first test at 23)
    cam='camera { location <0, 2, -6> look_at <0, 0.5, 0> aperture 0.5 blur_samples 20, 30 focal_point <0, 0.5, 0> }' \
        stats_scene blur_min "$key_light"
    stats "$1" "$S/blur_min.pov" || return 1
    (( primary >= 23 * pixels && primary <= 30 * pixels )) ||
        { fail_ "primary_rays=$primary, expected $((23 * pixels))..$((30 * pixels))"; return 1; }
    why="primary_rays=$primary"
}
c_det_blur_adaptive_threads() {
    local d=$1 sc j a b
    for sc in dof_near dof_far; do
        for j in 1 2; do
            sr "$d/$sc-j$j.ppm" "$d/$sc-j$j.err" -q --stats -W 80 -H 60 -j "$j" "$scenes/$sc.pov"
            expect_rc 0 "$d/$sc-j$j.err" || return 1
        done
        expect_same "$d/$sc-j1.ppm" "$d/$sc-j2.ppm" "$sc -j 1 vs -j 2" || return 1
        a=$(stat_of "$d/$sc-j1.err" primary_rays)
        b=$(stat_of "$d/$sc-j2.err" primary_rays)
        [[ -n "$a" && "$a" == "$b" ]] || { fail_ "$sc: primary_rays=$a with -j 1, $b with -j 2"; return 1; }
    done
}

c_stats_no_reflection() {
    local d=$1
    stats_scene norefl "$key_light" 'sphere { <-2.5, 0.5, -1>, 0.5 finish { reflection 0 phong 1 } }'
    stats "$d" "$S/norefl.pov" || return 1
    expect_eq reflection_rays "$refl" 0 || return 1
    # and the counter does count when there is a mirror
    stats_scene refl "$key_light" 'sphere { <-2.5, 0.5, -1>, 0.5 finish { reflection 0.5 } }'
    stats "$d" "$S/refl.pov" || return 1
    (( refl > 0 )) || { fail_ "a mirror ball gave reflection_rays=0"; return 1; }
    why="0 without a mirror, $refl with one"
}
c_stats_shadowless_only() {
    stats_scene shadowless 'light_source { <-3, 6, -4> color rgb 1 shadowless }' \
        'light_source { <3, 6, -4> color rgb 0.5 area_light 2*x, 2*z, 4, 4 shadowless }'
    stats "$1" "$S/shadowless.pov" || return 1
    expect_eq shadow_rays "$shadow" 0
}
c_stats_point_light() {    # one ray per lit point at most, and some
    stats_scene point "$key_light"
    stats "$1" "$S/point.pov" || return 1
    (( shadow > 0 && shadow <= pixels )) || { fail_ "shadow_rays=$shadow, expected 1..$pixels"; return 1; }
    why="shadow_rays=$shadow of $pixels pixels"
}
c_stats_area_grid() {      # n1 x n2 rays per lit point, lit points counted with a point light
    local d=$1 lit
    stats_scene point "$key_light"
    stats "$d" "$S/point.pov" || return 1
    lit=$shadow
    stats_scene area35 'light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 3, 5 }'
    stats "$d" "$S/area35.pov" || return 1
    expect_eq shadow_rays "$shadow" "$((15 * lit))" || return 1
    stats_scene area1616 'light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 16, 16 jitter }'
    stats "$d" "$S/area1616.pov" || return 1
    expect_eq "shadow_rays(16x16 jitter)" "$shadow" "$((256 * lit))" || return 1
    why="3x5: $((15 * lit)), 16x16: $shadow for $lit lit points"
}
c_stats_adaptive_0_unoccluded() {   # a plane alone: the four corners agree, no subdivision
    local d=$1 lit
    printf '%s\n' 'camera { location <0, 2, -6> look_at <0, 0.5, 0> }' 'plane { y, 0 pigment { color rgb 0.8 } }' \
        "$key_light" > "$S/plane_point.pov"
    stats "$d" "$S/plane_point.pov" || return 1
    lit=$shadow
    (( lit > 0 )) || { fail_ "no lit points"; return 1; }
    printf '%s\n' 'camera { location <0, 2, -6> look_at <0, 0.5, 0> }' 'plane { y, 0 pigment { color rgb 0.8 } }' \
        'light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 9, 9 adaptive 0 }' > "$S/plane_adaptive.pov"
    stats "$d" "$S/plane_adaptive.pov" || return 1
    expect_eq shadow_rays "$shadow" "$((4 * lit))" || return 1
    why="shadow_rays=$shadow = 4 x $lit"
}
c_stats_area_1x1() {
    local d=$1 lit
    stats_scene point "$key_light"
    stats "$d" "$S/point.pov" || return 1
    lit=$shadow
    stats_scene area11 'light_source { <-3, 6, -4> color rgb 1 area_light 2*x, 2*z, 1, 1 }'
    stats "$d" "$S/area11.pov" || return 1
    expect_eq shadow_rays "$shadow" "$lit" || return 1
    local a b
    a=$(tail -c +14 "$d/out.ppm" | md5sum)
    stats "$d" "$S/point.pov" || return 1
    b=$(tail -c +14 "$d/out.ppm" | md5sum)
    [[ "$a" == "$b" ]] || { fail_ "a 1x1 area light renders differently from a point light"; return 1; }
}
c_stats_no_lights() {
    stats_scene nolights
    stats "$1" "$S/nolights.pov" || return 1
    expect_eq shadow_rays "$shadow" 0
}
c_stats_light_behind() {   # below the floor, under the box: every visible surface faces away
    printf '%s\n' 'camera { location <0, 2, -6> look_at <0, 0.5, 0> }' 'plane { y, 0 pigment { color rgb 0.8 } }' \
        'box { <0.5, 0, -0.5>, <1.5, 1, 0.5> pigment { color rgb <0.2, 1, 0.2> } }' \
        'light_source { <1, -5, 0> color rgb 1 }' 'light_source { <1, -5, 0> color rgb 1 area_light x, z, 4, 4 }' > "$S/behind.pov"
    stats "$1" "$S/behind.pov" || return 1
    expect_eq shadow_rays "$shadow" 0
}

# ---- shadow-acne twins: a grazing light, with and without shadows, same bytes

light_at_elevation() {   # DEGREES Y0 -> a point 10000 units away, DEGREES above the plane y = Y0
    awk -v e="$1" -v y0="$2" 'BEGIN { r = e * atan2(0, -1) / 180;
        printf "<%.6f, %.6f, %.6f>", -6000 * cos(r), y0 + 10000 * sin(r), -8000 * cos(r) }'
}
# twin_case DIR NAME OBJECT CAMERA Y0: OBJECT (FIN stands for its finish) lit from
# 0.5, 1 and 2 degrees above the horizon of height Y0 (the top of the object)
twin_case() {
    local d=$1 name=$2 obj=$3 cam=$4 y0=$5 el lp fin='finish { ambient 0.1 diffuse 0.9 phong 0 specular 0 }'
    for el in 0.5 1 2; do
        lp=$(light_at_elevation "$el" "$y0")
        printf '%s\n%s\nlight_source { %s color rgb 1 }\n' "$cam" "${obj/FIN/$fin}" "$lp" > "$d/lit.pov"
        printf '%s\n%s\nlight_source { %s color rgb 1 shadowless }\n' "$cam" "${obj/FIN/$fin}" "$lp" > "$d/shadowless.pov"
        printf '%s\n%s\n' "$cam" "${obj/FIN/$fin}" > "$d/dark.pov"
        sr "$d/lit.ppm" "$d/err" -q -W 96 -H 72 "$d/lit.pov"
        expect_rc 0 "$d/err" || return 1
        sr "$d/shadowless.ppm" "$d/err" -q -W 96 -H 72 "$d/shadowless.pov"
        expect_rc 0 "$d/err" || return 1
        sr "$d/dark.ppm" "$d/err" -q -W 96 -H 72 "$d/dark.pov"
        expect_rc 0 "$d/err" || return 1
        # the light must actually reach the object, or the twins prove nothing
        cmp -s "$d/lit.ppm" "$d/dark.ppm" && { fail_ "$name at ${el} deg: the light changes nothing"; return 1; }
        expect_same "$d/lit.ppm" "$d/shadowless.ppm" "$name at ${el} deg: shadowed vs shadowless" || return 1
    done
}
c_twin_sphere() {
    twin_case "$1" sphere 'sphere { <0, 1, 0>, 1 pigment { color rgb 1 } FIN }' \
        'camera { location <0, 3, -6> look_at <0, 0.5, 0> }' 1 || return 1
    twin_case "$1" "big far sphere" 'sphere { <0, 100, 400>, 100 pigment { color rgb 1 } FIN }' \
        'camera { location <0, 150, -200> look_at <0, 100, 400> }' 100
}
c_twin_plane() {
    twin_case "$1" plane 'plane { y, 0 pigment { color rgb 1 } FIN }' \
        'camera { location <0, 3, -6> look_at <0, 0.5, 0> }' 0 || return 1
    twin_case "$1" "high plane" 'plane { y, 500 pigment { color rgb 1 } FIN }' \
        'camera { location <0, 503, -6> look_at <0, 500.5, 0> }' 500
}
c_twin_box() {
    twin_case "$1" box 'box { <-1, 0, -1>, <1, 1, 1> pigment { color rgb 1 } FIN }' \
        'camera { location <0, 3, -6> look_at <0, 0.5, 0> }' 1 || return 1
    twin_case "$1" "scaled box" 'box { 0, 1 scale 200 translate <-100, 0, 300> pigment { color rgb 1 } FIN }' \
        'camera { location <0, 400, -600> look_at <0, 100, 400> }' 200
}

# ---- shadow-acne twins, concave and tiny: the object a point lies on is
# decided exactly (src/shadow.c), at every scale, in both maths

# twin_scene DIR OBJECT CAMERA LIGHT [LIGHT_ITEMS]: renders DIR/lit.ppm,
# DIR/shadowless.ppm and DIR/dark.ppm (no light) at 96x72; fails when the
# light changes nothing (the twins would prove nothing)
twin_scene() {
    local d=$1 obj=$2 cam=$3 lp=$4 items=${5:-} fin='finish { ambient 0.1 diffuse 0.9 phong 0 specular 0 }'
    printf '%s\n%s\nlight_source { %s color rgb 1 %s }\n' "$cam" "${obj/FIN/$fin}" "$lp" "$items" > "$d/lit.pov"
    printf '%s\n%s\nlight_source { %s color rgb 1 %s shadowless }\n' "$cam" "${obj/FIN/$fin}" "$lp" "$items" > "$d/shadowless.pov"
    printf '%s\n%s\n' "$cam" "${obj/FIN/$fin}" > "$d/dark.pov"
    local f
    for f in lit shadowless dark; do
        sr "$d/$f.ppm" "$d/err" -q -W 96 -H 72 "$d/$f.pov"
        expect_rc 0 "$d/err" || return 1
    done
    cmp -s "$d/lit.ppm" "$d/dark.ppm" && { fail_ "the light changes nothing"; return 1; }
    return 0
}
# inside_twins DIR KIND S: camera and a point light (then an area light whose
# samples all lie inside) within a sphere or box of size S: never shadowed
# by it, so lit == shadowless, byte for byte. The factors are multiples of
# 1/64, so at S = 2^-10 every value is exact in fixed point (a tiny scene of
# rounded values is refused there: inside_tiny_refused)
inside_twins() {
    local d=$1 kind=$2 s=$3 obj
    if [[ $kind == sphere ]]; then
        obj="sphere { 0, $s pigment { color rgb 1 } FIN }"
    else
        obj="box { <-$s, -0.59375 * $s, -0.796875 * $s>, <$s, 0.703125 * $s, $s> pigment { color rgb 1 } FIN }"
    fi
    local cam="camera { location <0, 0, -0.5 * $s> look_at <0.296875 * $s, -0.09375 * $s, $s> }"
    local lp="<0.296875 * $s, 0.5 * $s, -0.203125 * $s>"
    twin_scene "$d" "$obj" "$cam" "$lp" || { why="$kind $s: $why"; return 1; }
    expect_same "$d/lit.ppm" "$d/shadowless.ppm" "inside a $kind of size $s, point light" || return 1
    twin_scene "$d" "$obj" "$cam" "$lp" \
        "area_light <0.40625 * $s, 0, 0>, <0, 0, 0.40625 * $s>, 4, 4" || { why="$kind $s area: $why"; return 1; }
    expect_same "$d/lit.ppm" "$d/shadowless.ppm" "inside a $kind of size $s, area light" || return 1
}
# fixed point: the same room at size 0.001, where 0.296875 * 0.001 is rounded
# to a few steps of 2^-16, is refused at load at that value's line:col
inside_tiny_refused() {
    local d=$1 kind=$2
    rm -f "$d"/*.ppm
    inside_twins "$d" "$kind" 0.001 && { fail_ "fixed point rendered a rounded 0.001 scene"; return 1; }
    grep -qE "lit\.pov:[1-9][0-9]*:[1-9][0-9]*: value rounded in a scene too small for fixed point" "$d/err" ||
        { fail_ "not the tiny-scene refusal: $(first_line "$d/err")"; return 1; }
    [[ ! -s "$d/lit.ppm" ]] || { fail_ "a refused render wrote its image"; return 1; }
}
# (before this rule, float showed 287 acne pixels of 19,200 inside a sphere of
# radius 8,000 and 3,944 at 16,000; 705 and 1,039 of 6,912 inside such a box)
# (float accepts values up to 1e15, fixed point up to 16383)
inside_scales() {
    echo 10 1000 8000 16000 0.0009765625
    if (( ${#math[@]} )); then :; else echo 0.001 1e6 1e12; fi
}
c_twin_inside_sphere() {
    local s
    for s in $(inside_scales); do inside_twins "$1" sphere "$s" || return 1; done
    if (( ${#math[@]} )); then inside_tiny_refused "$1" sphere || return 1; fi
}
c_twin_inside_box() {
    local s
    for s in $(inside_scales); do inside_twins "$1" box "$s" || return 1; done
    if (( ${#math[@]} )); then inside_tiny_refused "$1" box || return 1; fi
}
# the grazing twins of twin_case with the whole scene scaled by 0.001
c_twin_tiny() {
    local d=$1 el lp name obj cam
    for el in 0.5 1 2; do
        lp=$(awk -v e="$el" 'BEGIN { r = e * atan2(0, -1) / 180;
            printf "<%.9f, %.9f, %.9f>", -6 * cos(r), 0.001 + 10 * sin(r), -8 * cos(r) }')
        cam='camera { location <0, 0.003, -0.006> look_at <0, 0.0005, 0> }'
        for name in sphere box; do
            if [[ $name == sphere ]]; then obj='sphere { <0, 0.0005, 0>, 0.0005 pigment { color rgb 1 } FIN }'
            else obj='box { <-0.001, 0, -0.001>, <0.001, 0.001, 0.001> pigment { color rgb 1 } FIN }'; fi
            twin_scene "$d" "$obj" "$cam" "$lp" || { why="tiny $name at $el deg: $why"; return 1; }
            expect_same "$d/lit.ppm" "$d/shadowless.ppm" "tiny $name at ${el} deg" || return 1
        done
    done
}
# a light exactly in the plane of a box's top face: N.L = 0 there, so the
# light adds nothing to it (POV-Ray: nothing, highlights included; before
# the hit point was put on the face exactly, float rounding lit speckles)
c_light_in_face_plane() {
    local d=$1 f
    local obj='box { <-10, 0, -10>, <10, 1, 10> pigment { color rgb 1 } finish { ambient 0.2 diffuse 0.6 phong 0.9 phong_size 5 specular 0.9 roughness 0.2 } }'
    local cam='camera { location <0, 4, -1> look_at <0, 1, 0.5> angle 40 }'
    printf '%s\n%s\nlight_source { <-3, 1, 2> color rgb 1 }\nlight_source { <0, 30, -5> color rgb 0.5 }\n' "$cam" "$obj" > "$d/lit.pov"
    printf '%s\n%s\nlight_source { <0, 30, -5> color rgb 0.5 }\n' "$cam" "$obj" > "$d/dark.pov"
    for f in lit dark; do
        sr "$d/$f.ppm" "$d/err" -q -W 96 -H 72 "$d/$f.pov"
        expect_rc 0 "$d/err" || return 1
    done
    expect_same "$d/lit.ppm" "$d/dark.ppm" "box top lit by a light in its plane"
}
# area lights from outside: a plane never shadows itself (POV-Ray neither),
# even with half the samples below it: exact
c_twin_area_plane() {
    local d=$1
    twin_scene "$d" 'plane { y, 0 pigment { color rgb 1 } FIN }' 'camera { location <0, 3, -6> look_at <0, 0, 0> }' \
        '<0, 0.5, 8>' 'area_light <8, 0, 0>, <0, 8, 0>, 5, 5' || return 1
    expect_same "$d/lit.ppm" "$d/shadowless.ppm" "plane, area light straddling it"
}
# a sphere from outside under a grazing area light: the samples below each
# point's tangent plane are shadowed (as in POV-Ray, whose own twins are
# about 67 dB apart), nothing else: no acne (tens of dB), darker only
c_twin_area_sphere() {
    local d=$1 p
    twin_scene "$d" 'sphere { 0, 1 pigment { color rgb 1 } FIN }' 'camera { location <0, 3, -6> look_at <0, 0, 0> }' \
        '<-100, 0, 3>' 'area_light <0, 8, 0>, <0, 0, 8>, 5, 5' || return 1
    cmp -s "$d/lit.ppm" "$d/shadowless.ppm" && { fail_ "no sample below the tangent plane was shadowed"; return 1; }
    p=$("$python" "$helpers" psnr "$d/lit.ppm" "$d/shadowless.ppm")
    awk -v p="$p" 'BEGIN { exit !(p + 0 >= 60) }' || { fail_ "lit vs shadowless: $p dB, expected >= 60"; return 1; }
    why="lit vs shadowless $p dB"
}

# ---- formats

c_fmt_rgb565_size() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 64 -H 48 --format rgb565 "$balls"
    expect_rc 0 "$d/err" || return 1
    [[ $(wc -c <"$d/out") -eq $((64 * 48 * 2)) ]] || { fail_ "$(wc -c <"$d/out") bytes, expected $((64 * 48 * 2))"; return 1; }
}
c_fmt_rgb565le_swapped() {
    local d=$1 r
    sr "$d/be" "$d/err" -q -W 64 -H 48 --format rgb565 --no-dither "$balls"
    expect_rc 0 "$d/err" || return 1
    sr "$d/le" "$d/err" -q -W 64 -H 48 --format rgb565le --no-dither "$balls"
    expect_rc 0 "$d/err" || return 1
    [[ $(wc -c <"$d/le") -eq $((64 * 48 * 2)) ]] || { fail_ "rgb565le: $(wc -c <"$d/le") bytes, expected $((64 * 48 * 2))"; return 1; }
    r=$("$python" "$helpers" swapped "$d/be" "$d/le")
    [[ "$r" == ok ]] || { fail_ "rgb565le is not rgb565 byte-swapped: $r"; return 1; }
}
c_fmt_rgb565_values() {    # big-endian, each channel rounded to its nearest level
    local d=$1 r
    sr "$d/ppm" "$d/err" -q -W 64 -H 48 "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/565" "$d/err" -q -W 64 -H 48 --format rgb565 --no-dither "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    r=$("$python" "$helpers" rgb565 "$d/ppm" "$d/565")
    [[ "$r" == ok ]] || { fail_ "$r"; return 1; }
}
c_fmt_gray8() {
    local d=$1 r
    sr "$d/out" "$d/err" -q -W 64 -H 48 --format gray8 "$balls"
    expect_rc 0 "$d/err" || return 1
    [[ $(wc -c <"$d/out") -eq $((64 * 48)) ]] || { fail_ "$(wc -c <"$d/out") bytes, expected $((64 * 48))"; return 1; }
    sr "$d/ppm" "$d/err" -q -W 64 -H 48 "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/g" "$d/err" -q -W 64 -H 48 --format gray8 --no-dither "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    r=$("$python" "$helpers" gray8 "$d/ppm" "$d/g")
    [[ "$r" == ok ]] || { fail_ "$r"; return 1; }
}

# ---- --format gray4 (the SSD0323 OLED's 4-bit grey; port/lm3s6965evb)
# An odd width (63) checks the padded last nibble; the levels are checked
# against the PPM by helpers.py's own luma arithmetic, rounded and dithered.
c_fmt_gray4() {
    local d=$1 r
    sr "$d/ppm" "$d/err" -q -W 63 -H 20 "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/g" "$d/err" -q -W 63 -H 20 --format gray4 --no-dither "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    r=$("$python" "$helpers" gray4 "$d/ppm" "$d/g" 0)
    [[ "$r" == ok ]] || { fail_ "rounded: $r"; return 1; }
    sr "$d/gd" "$d/err" -q -W 63 -H 20 --format gray4 "$scenes/spec_box.pov"
    expect_rc 0 "$d/err" || return 1
    r=$("$python" "$helpers" gray4 "$d/ppm" "$d/gd" 1)
    [[ "$r" == ok ]] || { fail_ "dithered: $r"; return 1; }
    cmp -s "$d/g" "$d/gd" && { fail_ "the dithered gray4 equals the rounded one"; return 1; }
    return 0
}

# ---- PNG output (port/host/sr_png.c, libpng)
# Decoded by tests/cli/png_decode.py (Python's zlib, nothing shared with
# libpng) and, where netpbm is installed, by pngtopnm too; both must give the
# PPM's bytes. A scanray built without libpng (make SR_PNG=0, or no
# libpng-dev) must refuse PNG naming the package; under CI=true that is only
# accepted when SR_PNG=0 was asked for.

png_decoder=$here/png_decode.py
png_state=""
png_built() {      # 0 if this scanray writes PNG; sets png_state otherwise
    if [[ -z "$png_state" ]]; then
        sr "$out/png_probe" "$out/png_probe.err" -q -W 4 -H 3 --format png -o - "$S/empty.pov"
        if (( rc == 0 )); then png_state=built; else png_state="not built: $(first_line "$out/png_probe.err")"; fi
    fi
    [[ "$png_state" == built ]]
}
png_needed() {     # png_built, or why it may be missing; 1 = the case fails
    png_built && return 0
    if [[ "${CI:-}" == true && "${SR_PNG:-}" != 0 ]]; then
        fail_ "PNG support $png_state (CI=true: install libpng-dev)"; return 1
    fi
    why="skipped: PNG $png_state (c_png_not_built checks the message)"
    return 2
}
# png_same_as_ppm DIR NAME PNG PPM: both decoders turn PNG into PPM's bytes
png_same_as_ppm() {
    local d=$1 n=$2 r
    r=$("$python" "$png_decoder" ppm "$3" "$d/$n.dec.ppm" 2>&1) || { fail_ "$n: png_decode: $r"; return 1; }
    expect_same "$4" "$d/$n.dec.ppm" "$n: PNG decoded by png_decode.py vs the PPM" || return 1
    if command -v pngtopnm >/dev/null; then
        pngtopnm "$3" > "$d/$n.netpbm.ppm" 2>"$d/$n.netpbm.err" || { fail_ "$n: pngtopnm: $(first_line "$d/$n.netpbm.err")"; return 1; }
        expect_same "$4" "$d/$n.netpbm.ppm" "$n: PNG decoded by pngtopnm vs the PPM" || return 1
    elif [[ "${CI:-}" == true ]]; then
        fail_ "pngtopnm missing (CI=true: install netpbm)"; return 1
    fi
}
c_png_equals_ppm() {       # -o x.png, scene by scene, float and fixed
    local d=$1 s m n=0
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    for s in soft_2x2 spec_box reflect dof_near; do
        for m in float fixed; do
            sr "$d/$s.$m.ppm" "$d/err" -q -W 96 -H 72 --math $m "$scenes/$s.pov"
            expect_rc 0 "$d/err" || return 1
            sr "$d/stdout" "$d/err" -q -W 96 -H 72 --math $m -o "$d/$s.$m.png" "$scenes/$s.pov"
            expect_rc 0 "$d/err" || return 1
            expect_empty "$d/stdout" stdout || return 1
            png_same_as_ppm "$d" "$s.$m" "$d/$s.$m.png" "$d/$s.$m.ppm" || return 1
            n=$((n + 1))
        done
    done
    no_tmp_files "$d" || return 1
    why="$n images, decoded byte for byte"
}
c_png_format_flag_stdout() {   # --format png to a pipe: the same bytes as -o x.png
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    sr "$d/out.png" "$d/err" -q -W 64 -H 48 --format png -o - "$balls"
    expect_rc 0 "$d/err" || return 1
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 -o "$d/file.PNG" "$balls"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/file.PNG" "$d/out.png" "stdout PNG vs -o file.PNG" || return 1
    sr "$d/ref.ppm" "$d/err" -q -W 64 -H 48 "$balls"
    png_same_as_ppm "$d" stdout "$d/out.png" "$d/ref.ppm" || return 1
}
c_png_explicit_format_wins() {   # --format ppm -o x.png writes what was asked
    local d=$1
    sr "$d/stdout" "$d/err" -q -W 16 -H 12 --format ppm -o "$d/x.png" "$balls"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/x.png" 16 12 || return 1
}
c_png_deterministic_threads() {   # same file bytes for -j 1 and -j 2 (no time stamp)
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    sr "$d/stdout" "$d/err" -q -j 1 -W 128 -H 96 -o "$d/j1.png" "$scenes/soft_16x16.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/stdout" "$d/err" -q -j 2 -W 128 -H 96 -o "$d/j2.png" "$scenes/soft_16x16.pov"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/j1.png" "$d/j2.png" "PNG at -j 1 vs -j 2" || return 1
}
# the file gamma as POV-Ray 3.7 writes it (measured with povray +FN: IHDR
# gAMA=45455 sRGB=0 for its default sRGB output): sRGB + gAMA 1/2.2 by
# default, gAMA 1/G without sRGB for --gamma G; the pixels are the PPM's
c_png_gamma_chunks() {
    local d=$1 g want got
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    for g in default:"IHDR gAMA=45455 sRGB=0 tEXt IDAT IEND" 1.0:"IHDR gAMA=100000 tEXt IDAT IEND" \
             2.2:"IHDR gAMA=45455 tEXt IDAT IEND" 1.8:"IHDR gAMA=55556 tEXt IDAT IEND"; do
        want=${g#*:}
        g=${g%%:*}
        local args=()
        [[ $g != default ]] && args=(--gamma "$g")
        sr "$d/$g.ppm" "$d/err" -q -W 32 -H 24 "${args[@]}" "$balls"
        expect_rc 0 "$d/err" || return 1
        sr "$d/stdout" "$d/err" -q -W 32 -H 24 "${args[@]}" -o "$d/$g.png" "$balls"
        expect_rc 0 "$d/err" || return 1
        got=$("$python" "$png_decoder" chunks "$d/$g.png" 2>&1)
        [[ "$got" == "$want" ]] || { fail_ "--gamma $g: chunks '$got', expected '$want'"; return 1; }
        png_same_as_ppm "$d" "gamma$g" "$d/$g.png" "$d/$g.ppm" || return 1
    done
}
c_png_lines_refused() {    # a PNG is one whole image: no bands; the old file stays
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    old_content "$d/out.png"
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 --lines 0:10 -o "$d/out.png" "$balls"
    expect_rc 2 "$d/err" || return 1
    grep -qF -- "--lines" "$d/err" || { fail_ "message does not name --lines: $(first_line "$d/err")"; return 1; }
    expect_same "$d/out.png.orig" "$d/out.png" "refused --lines changed the file" || return 1
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 --lines 0:48 -o "$d/all.png" "$balls"
    expect_rc 0 "$d/err" || { why="--lines 0:48 (every row): $why"; return 1; }
    why=$(first_line "$d/err")
}
c_png_failed_run_keeps_file() {   # the PPM's atomic-replace rules, for PNG
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    mkdir -p "$d/o"
    old_content "$d/o/out.png"
    mv "$d/o/out.png.orig" "$d/orig"
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 -o "$d/o/out.png" "$S/torus.pov"
    expect_rc 2 "$d/err" || return 1
    expect_same "$d/orig" "$d/o/out.png" "bad scene changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
    slow_render_bg "$d" "$d/o/out.png" || { wait; fail_ "no temporary file appeared during the render"; return 1; }
    sleep 0.2
    kill -TERM "$bg_pid"
    wait "$bg_pid"
    rc=$?
    expect_same "$d/orig" "$d/o/out.png" "interrupted PNG render changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
    why="SIGTERM: exit $rc"
}
c_png_write_error_keeps_file() {   # the file size limit hits mid-image
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    mkdir -p "$d/o"
    old_content "$d/o/out.png"
    mv "$d/o/out.png.orig" "$d/orig"
    ( trap '' XFSZ; ulimit -f 16; exec timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" \
        -q -W 640 -H 480 -o "$d/o/out.png" "$balls" ) >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_clean_failure "$d/err" || return 1
    expect_same "$d/orig" "$d/o/out.png" "failed write changed the output file" || return 1
    no_tmp_files "$d/o" || return 1
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_png_write_error() {   # a device that refuses bytes: exit 1 and a message
    local d=$1
    png_needed || return $(( $? == 2 ? 0 : 1 ))
    [[ -c /dev/full && -w /dev/full ]] || { why="skipped: no /dev/full"; return 0; }
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 -o /dev/full --format png "$balls"
    expect_rc 1 "$d/err" || return 1
    expect_clean_failure "$d/err" || return 1
    why=$(first_line "$d/err")
}
c_png_not_built() {     # without libpng: exit 2 naming libpng-dev, no file
    local d=$1
    if png_built; then why="skipped: this scanray has PNG (make SR_PNG=0 builds one without)"; return 0; fi
    sr "$d/stdout" "$d/err" -q -W 16 -H 12 -o "$d/x.png" "$balls"
    expect_rc 2 "$d/err" || return 1
    grep -qF "libpng-dev" "$d/err" || { fail_ "message does not name libpng-dev: $(first_line "$d/err")"; return 1; }
    [[ ! -e "$d/x.png" ]] || { fail_ "x.png was created"; return 1; }
    no_tmp_files "$d" || return 1
    sr "$d/stdout" "$d/err" -q -W 16 -H 12 --format png "$balls"
    expect_rc 2 "$d/err" || return 1
    why=$(first_line "$d/err")
}

# ---- memory

c_mem_too_small() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 64 -H 48 --mem 2000 "$balls"
    expect_rc 1 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qi 'memory' "$d/err" || { fail_ "message does not mention memory: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$scenes/##")
}
c_mem_enough() {
    local d=$1
    sr "$d/a.ppm" "$d/err" -q -W 64 -H 48 "$balls"
    sr "$d/b.ppm" "$d/err" -q -W 64 -H 48 --mem 1000000 "$balls"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/a.ppm" "$d/b.ppm" "--mem 1000000 vs the default block" || return 1
}
c_mem_exact() {            # memory_used from --stats is enough, one byte less is not
    local d=$1 used
    sr "$d/a.ppm" "$d/err" -q --stats -W 64 -H 48 "$balls"
    used=$(stat_of "$d/err" memory_used)
    [[ -n "$used" ]] || { fail_ "no memory_used in --stats"; return 1; }
    sr "$d/b.ppm" "$d/err" -q -W 64 -H 48 --mem "$used" "$balls"
    expect_rc 0 "$d/err" || { why="--mem $used (memory_used): $why"; return 1; }
    expect_same "$d/a.ppm" "$d/b.ppm" "--mem memory_used vs the default block" || return 1
    sr "$d/c.ppm" "$d/err" -q -W 64 -H 48 --mem "$((used - 1))" "$balls"
    expect_rc 1 "$d/err" || { why="--mem $((used - 1)): $why"; return 1; }
    why="memory_used=$used"
}

# ---- gamma

# a flat colour everywhere: pigment rgb 0.2, ambient 1, no diffuse, same background
# (a 3.7 scene with assumed_gamma: without them POV-Ray turns gamma correction off)
cat > "$S/flat.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> }
background { color rgb 0.2 }
plane  { y, 0 pigment { color rgb 0.2 } finish { ambient 1 diffuse 0 } }
sphere { <0, 0.5, 0>, 0.5 pigment { color rgb 0.2 } finish { ambient 1 diffuse 0 } }
EOF
flat_bytes() {     # DIR [OPTIONS...] -> histogram of the pixel bytes of flat.pov
    local d=$1
    shift
    sr "$d/flat.ppm" "$d/err" -q -W 16 -H 12 "$@" "$S/flat.pov"
    (( rc == 0 )) || { echo "exit $rc"; return; }
    "$python" "$helpers" bytes "$d/flat.ppm" 13
}
c_gamma_linear() {         # 0.2 -> floor(255 * 0.2 + 0.5) = 51
    local h
    h=$(flat_bytes "$1" --gamma 1.0)
    [[ "$h" == "51:576" ]] || { fail_ "--gamma 1.0: bytes $h, expected all 51"; return 1; }
}
c_gamma_default_srgb() {   # sRGB(0.2) = 1.055 * 0.2^(1/2.4) - 0.055 = 0.4845 -> 124
    local h
    h=$(flat_bytes "$1")
    [[ "$h" == "124:576" ]] || { fail_ "default gamma: bytes $h, expected all 124"; return 1; }
    h=$(flat_bytes "$1" --gamma 2.2)   # 255 * 0.2^(1/2.2) = 122.9 -> 123
    [[ "$h" == "123:576" ]] || { fail_ "--gamma 2.2: bytes $h, expected all 123"; return 1; }
}

# ---- parser warnings: the core's warnings on stderr as "scanray: FILE:LINE:COL:
# warning: TEXT", where POV-Ray warns, with POV-Ray's picture (issue 8)

# pre37.pov: flat.pov as a 3.6 scene without assumed_gamma (gamma correction off)
cat > "$S/pre37.pov" <<'EOF'
#version 3.6;
camera { location <0, 1, -5> look_at <0, 0, 0> }
background { color rgb 0.2 }
plane  { y, 0 pigment { color rgb 0.2 } finish { ambient 1 diffuse 0 } }
sphere { <0, 0.5, 0>, 0.5 pigment { color rgb 0.2 } finish { ambient 1 diffuse 0 } }
EOF
# down.pov: a camera looking straight down with the default sky (line 3, column 1)
# and down_sky_z.pov: the same camera with sky z, which POV-Ray's picture equals
for sky in "" " sky z"; do
    cat > "$S/down${sky:+_sky_z}.pov" <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, 0> look_at <0, 0, 0>$sky }
light_source { <2, 4, -3> color rgb 1 }
sphere { <1, 0.5, 0.5>, 0.5 pigment { color rgb <1, 0.2, 0.1> } }
box { <-1.5, 0, -0.5>, <-0.5, 0.3, 1.5> pigment { color rgb <0.1, 0.3, 1> } }
plane { y, 0 pigment { color rgb 0.6 } }
EOF
done
# a warning (line 2, column 19) before an error (line 3, column 1)
cat > "$S/warn_then_error.pov" <<'EOF'
#version 3.7;
global_settings { max_trace_level 300 }
torus { 1, 0.25 }
EOF

# gamma off: linear bytes (0.2 -> 51) whatever --gamma says, as POV-Ray ignores
# its File_Gamma then, and exactly one warning line in the format
c_parser_warning_gamma_off() {
    local d=$1 h g want
    want="scanray: $S/pre37.pov:1:1: warning: assumed_gamma not specified, so gamma_correction is turned off"
    for g in "" "--gamma 2.2"; do
        # shellcheck disable=SC2086
        sr "$d/out" "$d/err" -q -W 16 -H 12 $g -o "$d/o.ppm" "$S/pre37.pov"
        expect_rc 0 "$d/err" || return 1
        h=$("$python" "$helpers" bytes "$d/o.ppm" 13)
        [[ "$h" == "51:576" ]] || { fail_ "${g:-default gamma}: bytes $h, expected all 51 (linear)"; return 1; }
        [[ $(wc -l < "$d/err") -eq 1 ]] || { fail_ "$(wc -l < "$d/err") stderr lines, expected 1"; return 1; }
        grep -qF -- "$want" "$d/err" || { fail_ "stderr: $(first_line "$d/err")"; return 1; }
    done
    why=$(first_line "$d/err")
}
# straight down: POV-Ray's warning at the camera, and the picture of sky z
c_parser_warning_camera_down() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 48 -H 36 -o "$d/down.ppm" "$S/down.pov"
    expect_rc 0 "$d/err" || return 1
    grep -qF -- "scanray: $S/down.pov:3:1: warning: camera location to look_at direction and sky direction should be different" "$d/err" ||
        { fail_ "stderr: $(first_line "$d/err")"; return 1; }
    sr "$d/out" "$d/err2" -q -W 48 -H 36 -o "$d/skyz.ppm" "$S/down_sky_z.pov"
    expect_rc 0 "$d/err2" || return 1
    expect_empty "$d/err2" "stderr of the sky z twin" || return 1
    cmp -s "$d/down.ppm" "$d/skyz.ppm" || { fail_ "straight down differs from sky z"; return 1; }
    why=$(first_line "$d/err")
}
# warnings come as they are found: one before the error that stops the parse
c_parser_warning_then_error() {
    local d=$1
    sr "$d/out" "$d/err" -q -W 16 -H 12 -o "$d/o.ppm" "$S/warn_then_error.pov"
    expect_rc 2 "$d/err" || return 1
    [[ ! -e "$d/o.ppm" ]] || { fail_ "a failed run wrote its output"; return 1; }
    [[ "$(sed -n 1p "$d/err")" == "scanray: $S/warn_then_error.pov:2:19: warning: maximum max_trace_level is 256 but 300 was specified: using 256" ]] ||
        { fail_ "first line: $(sed -n 1p "$d/err")"; return 1; }
    sed -n 2p "$d/err" | grep -qF "scanray: $S/warn_then_error.pov:3:1: unsupported keyword 'torus'" ||
        { fail_ "second line: $(sed -n 2p "$d/err")"; return 1; }
    why=$(tr '\n' '|' < "$d/err" | cut -c 1-160)
}

# orient: POV-Ray's three warnings at the light's closing brace (line 4,
# column 83), in POV-Ray's order, and the render goes on
cat > "$S/orient_warn.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> }
light_source { <0, 5, 0> color rgb 1 area_light <2, 0, 0>, <0, 0, 1>, 4, 3 orient }
plane { y, 0 pigment { color rgb 1 } }
EOF
c_parser_warning_orient() {
    local d=$1 f="$S/orient_warn.pov"
    sr "$d/out" "$d/err" -q -W 16 -H 12 -o "$d/o.ppm" "$f"
    expect_rc 0 "$d/err" || return 1
    [[ -s "$d/o.ppm" ]] || { fail_ "no image"; return 1; }
    printf '%s\n' \
        "scanray: $f:4:83: warning: Orient can only be used with circular area lights. This area light is now circular." \
        "scanray: $f:4:83: warning: When using orient, the two axes of the area light must be of equal length. Only the length of the first axis will be used." \
        "scanray: $f:4:83: warning: When using orient, the two sample sizes for the area light should be equal." > "$d/want"
    cmp -s "$d/err" "$d/want" || { fail_ "stderr: $(tr '\n' '|' < "$d/err" | cut -c 1-200)"; return 1; }
    why=$(first_line "$d/err")
}

# ---- the fixed-point core: the same promises under --math fixed

fixed_state=""     # "yes", or why not, once known
fixed_case() {     # DIR FUNCTION: run a case above with --math fixed
    local d=$1 fn=$2 r
    if [[ -z "$fixed_state" ]]; then
        if timeout -k 5 "$tmo" "${run_target[@]}" "$scanray" --math fixed -q -W 4 -H 3 \
            -o "$d/probe.ppm" "$S/empty.pov" >/dev/null 2>"$d/probe.err" </dev/null; then
            fixed_state=yes
        else
            fixed_state="$(first_line "$d/probe.err")"
            fixed_state=${fixed_state:-no fixed-point core}
        fi
    fi
    if [[ "$fixed_state" != yes ]]; then
        why="skipped: $fixed_state"
        return 0
    fi
    math=(--math fixed)
    "$fn" "$d"
    r=$?
    math=()
    return "$r"
}
c_fixed_hostile_random_1mb()     { fixed_case "$1" c_hostile_random_1mb; }
c_fixed_hostile_token_soup_1mb() { fixed_case "$1" c_hostile_token_soup_1mb; }
c_fixed_hostile_nested_parens()  { fixed_case "$1" c_hostile_nested_parens; }
c_fixed_hostile_nul_byte()       { fixed_case "$1" c_hostile_nul_byte; }
c_fixed_hostile_number_1e999()   { fixed_case "$1" c_hostile_number_1e999; }
c_fixed_hostile_number_26_digits() { fixed_case "$1" c_hostile_number_26_digits; }
c_fixed_hostile_number_neg_1e40() { fixed_case "$1" c_hostile_number_neg_1e40; }
c_fixed_hostile_empty_file()     { fixed_case "$1" c_hostile_empty_file; }
c_fixed_det_threads()            { fixed_case "$1" c_det_threads; }
c_fixed_det_lines_bands_j3()     { fixed_case "$1" c_det_lines_bands_j3; }
c_fixed_stats_blur_7()           { fixed_case "$1" c_stats_blur_7; }
c_fixed_stats_blur_aperture_0()  { fixed_case "$1" c_stats_blur_aperture_0; }
c_fixed_stats_no_reflection()    { fixed_case "$1" c_stats_no_reflection; }
c_fixed_stats_shadowless_only()  { fixed_case "$1" c_stats_shadowless_only; }
c_fixed_stats_area_grid()        { fixed_case "$1" c_stats_area_grid; }
c_fixed_stats_adaptive_0_unoccluded() { fixed_case "$1" c_stats_adaptive_0_unoccluded; }
c_fixed_stats_light_behind()     { fixed_case "$1" c_stats_light_behind; }
c_fixed_twin_sphere()            { fixed_case "$1" c_twin_sphere; }
c_fixed_twin_plane()             { fixed_case "$1" c_twin_plane; }
c_fixed_twin_box()               { fixed_case "$1" c_twin_box; }
c_fixed_twin_inside_sphere()     { fixed_case "$1" c_twin_inside_sphere; }
c_fixed_twin_inside_box()        { fixed_case "$1" c_twin_inside_box; }
c_fixed_twin_tiny()              { fixed_case "$1" c_twin_tiny; }
c_fixed_twin_area_plane()        { fixed_case "$1" c_twin_area_plane; }
c_fixed_twin_area_sphere()       { fixed_case "$1" c_twin_area_sphere; }
c_fixed_light_in_face_plane()    { fixed_case "$1" c_light_in_face_plane; }
c_fixed_mem_exact()              { fixed_case "$1" c_mem_exact; }
c_fixed_gamma_linear()           { fixed_case "$1" c_gamma_linear; }
c_fixed_gamma_default_srgb()     { fixed_case "$1" c_gamma_default_srgb; }
c_fixed_parser_warning_gamma_off()   { fixed_case "$1" c_parser_warning_gamma_off; }
c_fixed_parser_warning_camera_down() { fixed_case "$1" c_parser_warning_camera_down; }

# ---- compiled scenes (--compile): blob renders == text renders, hostile blobs

# compiled_same DIR SCENE W H MATHS...: SCENE compiled (both maths, or the
# one --math names) renders the text's bytes in each math listed
compiled_same() {
    local d=$1 scene=$2 w=$3 h=$4 cm=$5 m n
    shift 5
    n=$(basename "$scene" .pov)
    if [[ $cm == both ]]; then sr "$d/c.out" "$d/c.err" --compile -o "$d/$n.srb" "$scene"
    else sr "$d/c.out" "$d/c.err" --compile --math "$cm" -o "$d/$n.srb" "$scene"; fi
    expect_rc 0 "$d/c.err" || { why="$n: $why"; return 1; }
    for m in "$@"; do
        sr "$d/t.out" "$d/t.err" -q --math "$m" -W "$w" -H "$h" -o "$d/$n-$m-text.ppm" "$scene"
        expect_rc 0 "$d/t.err" || { why="$n $m text: $why"; return 1; }
        sr "$d/b.out" "$d/b.err" -q --math "$m" -W "$w" -H "$h" -o "$d/$n-$m-blob.ppm" "$d/$n.srb"
        expect_rc 0 "$d/b.err" || { why="$n $m blob: $why"; return 1; }
        expect_same "$d/$n-$m-text.ppm" "$d/$n-$m-blob.ppm" "$n --math $m, blob vs text" || return 1
    done
}

c_compiled_bundled_scenes() {
    local d=$1 f k=0
    for f in "$scenes"/*.pov; do
        compiled_same "$d" "$f" 64 48 both float fixed || return 1
        k=$((k + 1))
    done
    why="$k scenes, blob == text in float and fixed"
}

# every scene of scenes/, tests/parity/*/ and tests/fixed/scenes: compiled
# (both maths, or the one whose text loads), each math's blob renders its
# text's bytes; a math whose text is refused is refused by --compile alike
c_compiled_every_scene() {
    local d=$1 f n k=0 refused=0 m ok
    for f in "$scenes"/*.pov "$root"/tests/parity/*/*.pov "$root"/tests/fixed/scenes/*.pov; do
        n=$(basename "$(dirname "$f")")-$(basename "$f" .pov)
        ok=()
        for m in float fixed; do
            sr "$d/t.out" "$d/t.err" -q --math "$m" -W 32 -H 24 -o "$d/$n-$m-text.ppm" "$f"
            if (( rc == 0 )); then
                ok+=("$m")
                continue
            fi
            sr "$d/c.out" "$d/c.err" --compile --math "$m" -o "$d/$n-$m-refused.srb" "$f"
            (( rc == 2 )) || { fail_ "$n --math $m: the text is refused but --compile exits $rc"; return 1; }
            [[ -e "$d/$n-$m-refused.srb" ]] && { fail_ "$n: a refused compile wrote its output"; return 1; }
            refused=$((refused + 1))
        done
        (( ${#ok[@]} )) || continue
        # what the blob cannot hold (noise patterns, the orthographic camera,
        # transparency, fog): --compile refuses it, naming it, and writes nothing
        if grep -qE '\b(orthographic|bozo|spotted|granite|marble|wood|agate|leopard|onion|filter|transmit|rgbf|rgbt|rgbft|fog|Clear)\b' "$f"; then
            sr "$d/c.out" "$d/c.err" --compile --math "${ok[0]}" -o "$d/$n-holds.srb" "$f"
            if (( rc == 2 )); then
                grep -qE "cannot be held by a compiled scene|compiled scenes? cannot hold" "$d/c.err" &&
                    [[ ! -e "$d/$n-holds.srb" ]] ||
                    { fail_ "$n: --compile refused without naming what: $(first_line "$d/c.err")"; return 1; }
                refused=$((refused + 1))
                continue
            fi
        fi
        if (( ${#ok[@]} == 2 )); then compiled_same "$d" "$f" 32 24 both float fixed || return 1
        else compiled_same "$d" "$f" 32 24 "${ok[0]}" "${ok[0]}" || return 1; fi
        k=$((k + ${#ok[@]}))
    done
    (( k > 100 )) || { fail_ "only $k scene/math pairs rendered"; return 1; }
    why="$k scene/math pairs blob == text, $refused refused alike"
}

# a mesh under rotate, matrix and a non-uniform scale, with a pattern, and
# a smooth mesh's normals: blob == text
c_compiled_mesh_transform() {
    compiled_same "$1" "$root/tests/parity/shapes/mesh_transform.pov" 48 36 both float fixed
}

# a sample of tests/parity/gen.py's single-feature scenes (every 5th): each
# math's blob renders its text's bytes (patterns and sky_sphere too); a
# scene the text path refuses is refused by --compile too (exit 2, nothing
# written)
c_compiled_gen_sample() {
    local d=$1 f n k=0 refused=0 i=0 m
    "$python" "$root/tests/parity/gen.py" --write "$d/gen" >/dev/null || { fail_ "gen.py --write"; return 1; }
    for f in "$d"/gen/*.pov; do
        i=$((i + 1))
        (( i % 5 == 1 )) || continue
        n=$(basename "$f" .pov)
        for m in float fixed; do
            sr "$d/t.out" "$d/t.err" -q --math "$m" -W 40 -H 30 -o "$d/$n-$m-text.ppm" "$f"
            if (( rc == 0 )) && grep -qE '\borthographic\b' "$f"; then
                # the blob's camera has no type: --compile refuses it
                sr "$d/c.out" "$d/c.err" --compile --math "$m" -o "$d/$n-$m-ortho.srb" "$f"
                (( rc == 2 )) && grep -q "an orthographic camera cannot be held by a compiled scene" "$d/c.err" ||
                    { fail_ "$n: --compile of an orthographic camera: exit $rc, $(first_line "$d/c.err")"; return 1; }
                refused=$((refused + 1))
            elif (( rc == 0 )) && grep -qE '\b(rgbf|rgbt|rgbft|filter|transmit)\b' "$f" &&
                 sr "$d/c.out" "$d/c.err" --compile --math "$m" -o "$d/$n-$m-transparent.srb" "$f" &&
                 (( rc == 2 )) && grep -q "compiled scenes cannot hold transparent pigments" "$d/c.err"; then
                # a transparent pigment renders from text; --compile refuses it by design
                [[ -e "$d/$n-$m-transparent.srb" ]] && { fail_ "$n: a refused compile wrote its output"; return 1; }
                refused=$((refused + 1))
            elif (( rc == 0 )); then
                compiled_same "$d" "$f" 40 30 "$m" "$m" || return 1
                k=$((k + 1))
            else
                sr "$d/c.out" "$d/c.err" --compile --math "$m" -o "$d/$n-$m-refused.srb" "$f"
                (( rc == 2 )) || { fail_ "$n --math $m: the text is refused but --compile exits $rc"; return 1; }
                [[ -e "$d/$n-$m-refused.srb" ]] && { fail_ "$n: a refused compile wrote its output"; return 1; }
                cmp -s <(sed 's/^scanray: [^:]*: *//' "$d/t.err" | head -n 1) \
                       <(sed 's/^scanray: [^:]*: *//' "$d/c.err" | head -n 1) ||
                    { fail_ "$n: --compile's error '$(first_line "$d/c.err")' is not the text's '$(first_line "$d/t.err")'"; return 1; }
                refused=$((refused + 1))
            fi
        done
    done
    (( k > 20 )) || { fail_ "only $k scene/math pairs rendered"; return 1; }
    why="$k scene/math pairs blob == text, $refused refused alike"
}

# the blob's container: magic, version, length and a CRC-32 that zlib agrees with
c_compiled_format() {
    local d=$1 r
    sr "$d/out" "$d/err" --compile -o "$d/s.srb" "$balls"
    expect_rc 0 "$d/err" || return 1
    r=$("$python" - "$d/s.srb" <<'PY'
import struct, sys, zlib
b = open(sys.argv[1], 'rb').read()
ok = b[:4] == b'SRBL' and struct.unpack('<H', b[4:6])[0] == 2 and b[6] == 2
ok = ok and struct.unpack('<I', b[8:12])[0] == len(b)
ok = ok and struct.unpack('<I', b[12:16])[0] == zlib.crc32(b[:12] + b[16:])
print("ok" if ok else "bad header %r" % b[:16])
PY
)
    [[ $r == ok ]] || { fail_ "$r"; return 1; }
    why="$(stat -c %s "$d/s.srb") bytes, 2 sections, CRC-32 == zlib's"
}

# -o NAME.h: a C header whose array holds the .srb's bytes (compiled and run)
c_compiled_header() {
    local d=$1 cc
    cc=$(command -v cc || command -v gcc) || { why="skipped: no C compiler (build-essential)"; [[ "${CI:-}" != true ]]; return; }
    sr "$d/out" "$d/err" --compile -o "$d/s.srb" "$balls"
    expect_rc 0 "$d/err" || return 1
    sr "$d/out" "$d/err" --compile -o "$d/scene.h" "$balls"
    expect_rc 0 "$d/err" || return 1
    sr "$d/out" "$d/err" --compile --compile-format h -o "$d/s.txt" "$balls"
    expect_same "$d/scene.h" "$d/s.txt" "--compile-format h vs -o .h" || return 1
    printf '#include <stdio.h>\n#include "scene.h"\nint main(void) { fwrite(soft_2x2_blob, 1, soft_2x2_blob_len, stdout); return sizeof soft_2x2_blob != soft_2x2_blob_len; }\n' > "$d/m.c"
    "$cc" -std=c99 -Wall -Werror -I"$d" -o "$d/m" "$d/m.c" 2>"$d/cc.err" || { fail_ "the header does not compile: $(first_line "$d/cc.err")"; return 1; }
    "$d/m" > "$d/from_h.srb" || { fail_ "sizeof the array != its _len"; return 1; }
    expect_same "$d/s.srb" "$d/from_h.srb" "header array vs .srb" || return 1
    sr "$d/out" "$d/err" --compile --compile-format bin -o "$d/b.h" "$balls"
    expect_same "$d/s.srb" "$d/b.h" "--compile-format bin" || return 1
    why="$(wc -l <"$d/scene.h") lines, the array == the .srb"
}

# --compile --features FILE.h: the SR_ENABLE_* switches the scene needs, for a
# firmware that loads only its blob. For every bundled scene the header's
# area lights, focal blur and reflection are on exactly when the text has
# area_light, aperture, reflection (grep is the independent oracle); it
# turns the parser off; it passes sr_config.h's checks under cc; a failed
# run writes neither file; --features needs --compile.
c_compiled_features() {
    local d=$1 f n want got k cc
    for f in "$scenes"/*.pov; do
        n=$(basename "$f" .pov)
        sr "$d/out" "$d/err" --compile -o "$d/$n.srb" --features "$d/$n.h" "$f"
        expect_rc 0 "$d/err" || return 1
        for k in AREA_LIGHTS:area_light DOF:aperture REFLECTION:reflection; do
            want=$(grep -q "${k#*:}" "$f" && echo 1 || echo 0)
            got=$(sed -n "s/^#define SR_ENABLE_${k%%:*} \([01]\)$/\1/p" "$d/$n.h")
            [[ $got == "$want" ]] || { fail_ "$n: SR_ENABLE_${k%%:*} is '$got', the text says $want"; return 1; }
        done
        grep -qx '#define SR_ENABLE_PARSER 0' "$d/$n.h" || { fail_ "$n: the header keeps the parser"; return 1; }
    done
    cc=$(command -v cc || command -v gcc) || { why="skipped the cc check: no C compiler (build-essential)"; [[ "${CI:-}" != true ]]; return; }
    printf '#include "scanray/sr_config.h"\n#if SR_ENABLE_PARSER || !SR_ENABLE_AREA_LIGHTS || SR_ENABLE_DOF\n#error\n#endif\nint x;\n' > "$d/m.c"
    "$cc" -std=c99 -Wall -Werror -I"$root/include" -include "$d/soft_2x2.h" -c -o "$d/m.o" "$d/m.c" 2>"$d/cc.err" ||
        { fail_ "soft_2x2's features header: $(first_line "$d/cc.err")"; return 1; }
    sr "$d/out" "$d/err" --compile -o "$d/x.srb" --features "$d/no/such/dir/x.h" "$balls"
    (( rc != 0 )) && [[ ! -e "$d/x.srb" ]] || { fail_ "--features into a missing folder: exit $rc, or the blob written"; return 1; }
    sr "$d/out" "$d/err" -o "$d/x.ppm" --features "$d/x.h" "$balls"
    (( rc == 2 )) && [[ ! -e "$d/x.h" ]] || { fail_ "--features without --compile: exit $rc"; return 1; }
    why="$(ls "$scenes"/*.pov | wc -l) scenes; soft_2x2: $(grep -c ' 1$' "$d/soft_2x2.h") switch on"
}

# a blob of one math renders in the other too (converted, close to the text)
c_compiled_cross_math() {
    local d=$1 from to db
    for from in float fixed; do
        to=$([[ $from == float ]] && echo fixed || echo float)
        sr "$d/out" "$d/err" --compile --math "$from" -o "$d/$from.srb" "$balls"
        expect_rc 0 "$d/err" || return 1
        sr "$d/out" "$d/err" -q --math "$to" -W 64 -H 48 -o "$d/$from-in-$to.ppm" "$d/$from.srb"
        expect_rc 0 "$d/err" || return 1
        expect_ppm "$d/$from-in-$to.ppm" 64 48 || return 1
        sr "$d/out" "$d/err" -q --math "$to" -W 64 -H 48 -o "$d/text-$to.ppm" "$balls"
        db=$("$python" - "$d/$from-in-$to.ppm" "$d/text-$to.ppm" <<'PY'
import math, sys
a, b = (open(p, 'rb').read()[15:] for p in sys.argv[1:3])
mse = sum((x - y) ** 2 for x, y in zip(a, b)) / len(a)
print(99 if mse == 0 else int(10 * math.log10(255 * 255 / mse)))
PY
)
        (( db >= 40 )) || { fail_ "a $from blob in $to is $db dB from the $to text render"; return 1; }
        why+="$from blob in $to: $db dB; "
    done
}

# hostile blobs: a clean error naming the offset; the output file untouched
c_compiled_hostile() {
    local d=$1 b
    sr "$d/out" "$d/err" --compile -o "$d/s.srb" "$balls"
    printf 'keep me' > "$d/out.ppm"
    cp "$d/out.ppm" "$d/before.ppm"
    b=$(stat -c %s "$d/s.srb")
    head -c $((b - 1)) "$d/s.srb" > "$d/trunc.srb"
    "$python" -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[100]^=4; open(sys.argv[2],'wb').write(b)" \
        "$d/s.srb" "$d/flip.srb"
    printf 'SRBL' > "$d/magic_only.srb"
    for f in trunc:truncated flip:checksum magic_only:truncated; do
        sr "$d/o" "$d/e" -q -W 16 -H 12 -o "$d/out.ppm" "$d/${f%%:*}.srb"
        expect_clean_failure "$d/e" || return 1
        (( rc == 2 )) || { fail_ "${f%%:*}: exit $rc"; return 1; }
        grep -q "${f%%:*}.srb: compiled scene, offset [0-9]*: .*${f#*:}" "$d/e" ||
            { fail_ "${f%%:*}: $(first_line "$d/e")"; return 1; }
        expect_same "$d/before.ppm" "$d/out.ppm" "output after a refused blob" || return 1
    done
    no_tmp_files "$d" || return 1
    why=$(first_line "$d/e")
}

# --compile of a bad scene: the text's error and exit 2, an existing -o kept
c_compiled_scene_error() {
    local d=$1
    printf 'keep me' > "$d/s.srb"
    cp "$d/s.srb" "$d/before"
    sr "$d/out" "$d/err" --compile -o "$d/s.srb" "$S/torus.pov"
    expect_rc 2 "$d/err" || return 1
    grep -q "torus.pov:6:1: unsupported keyword 'torus'" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    expect_same "$d/before" "$d/s.srb" "output after a refused compile" || return 1
    no_tmp_files "$d" || return 1
    why=$(first_line "$d/err")
}

c_compiled_usage_format() { usage_case "$1" "--compile writes a compiled scene" --compile --format png -o "$1/x.srb" "$balls"; }
c_compiled_usage_cformat() { usage_case "$1" "bin or h" --compile --compile-format zip -o "$1/x.srb" "$balls"; }
c_compiled_usage_no_compile() { usage_case "$1" "needs --compile" --compile-format h -o "$1/x.ppm" "$balls"; }

# -o - (a pipe) gets the same bytes as a file
c_compiled_stdout() {
    local d=$1
    sr "$d/pipe.srb" "$d/err" --compile -o - "$balls"
    expect_rc 0 "$d/err" || return 1
    sr "$d/out" "$d/err" --compile -o "$d/file.srb" "$balls"
    expect_same "$d/file.srb" "$d/pipe.srb" "-o - vs -o FILE" || return 1
}

# found by the blobs' bit flips, reachable from text too: focal blur with a
# very wide right vector aims lens rays past fixed point's range; refused at
# the camera in fixed point (it trapped in the FIXED_TRAP build), float renders
c_compiled_fixed_wide_blur_camera() {
    local d=$1
    printf '#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <0, 2, -6> look_at <0, 0.8, 0> right <8193, 0, 0>\n  aperture 0.2 focal_point <0, 1, 0> blur_samples 4, 9 }\nlight_source { <4, 6, -3> color rgb 1 }\nsphere { <0, 1, 0>, 1 pigment { color rgb 1 } }\n' > "$d/wide.pov"
    sr "$d/out" "$d/err" -q --math fixed -W 16 -H 12 -o "$d/f.ppm" "$d/wide.pov"
    expect_rc 2 "$d/err" || return 1
    grep -q "wide.pov:3:1: focal blur with this camera leaves fixed point's range" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    sr "$d/out" "$d/err" -q --math float -W 16 -H 12 -o "$d/f.ppm" "$d/wide.pov"
    expect_rc 0 "$d/err" || return 1
    why=$(first_line "$d/err")
}

# ---- many_spheres: the #while scene and its literal expansion ----------------------
# scenes/many_spheres.pov builds its 528 spheres in a loop whose generator is
# exact in both maths; tests/tools/gen_many_spheres.sh writes the same scene
# with the loop expanded. Both render to the same bytes, in float and in fixed
# point, with 529 objects; its Keep knob keeps N spheres (N + 1 objects).
c_many_spheres_loop_is_literal() {
    local d=$1 m
    bash "$root/tests/tools/gen_many_spheres.sh" "$d/literal.pov" || { fail_ "gen_many_spheres.sh failed"; return 1; }
    (( $(grep -c '^sphere {' "$d/literal.pov") == 528 )) || { fail_ "the expansion has $(grep -c '^sphere {' "$d/literal.pov") spheres, not 528"; return 1; }
    grep -q '#while' "$scenes/many_spheres.pov" || { fail_ "many_spheres.pov has no #while"; return 1; }
    for m in float fixed; do
        sr "$d/loop-$m.ppm" "$d/loop-$m.err" --stats -q --math "$m" -W 96 -H 72 "$scenes/many_spheres.pov"
        expect_rc 0 "$d/loop-$m.err" || return 1
        [[ $(stat_of "$d/loop-$m.err" objects) == 529 ]] || { fail_ "$m loop: objects=$(stat_of "$d/loop-$m.err" objects), expected 529"; return 1; }
        sr "$d/literal-$m.ppm" "$d/literal-$m.err" -q --math "$m" -W 96 -H 72 "$d/literal.pov"
        expect_rc 0 "$d/literal-$m.err" || return 1
        expect_same "$d/loop-$m.ppm" "$d/literal-$m.ppm" "$m: loop vs literal expansion" || return 1
    done
    sed 's/^#declare Keep = 528;/#declare Keep = 40;/' "$scenes/many_spheres.pov" > "$d/keep40.pov"
    sr "$d/keep40.ppm" "$d/keep40.err" --stats -q -W 32 -H 24 "$d/keep40.pov"
    expect_rc 0 "$d/keep40.err" || return 1
    [[ $(stat_of "$d/keep40.err" objects) == 41 ]] || { fail_ "Keep = 40: objects=$(stat_of "$d/keep40.err" objects), expected 41"; return 1; }
}

# ---- shapes (disc, cylinder, cone, triangle, smooth_triangle, mesh): bad and
# hostile input ends at its line:col with exit 2 and no image, fast

# shape_refused NAME TEXT LINE:COL WANT (LINE:COL a regex): TEXT (after a camera and a light on
# lines 1-2) is refused at LINE:COL with a message containing WANT, in both maths
shape_refused() {
    local d=$1 text=$2 at=$3 want=$4 m
    printf 'camera { location <0, 1, -5> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\n%s\n' "$text" > "$d/s.pov"
    for m in float fixed; do
        sr "$d/out" "$d/err" -q --math $m -W 32 -H 24 -o "$d/s.ppm" "$d/s.pov"
        expect_clean_failure "$d/err" || return 1
        expect_rc 2 "$d/err" || return 1
        [[ ! -e "$d/s.ppm" ]] || { fail_ "$m: a refused scene wrote its image"; return 1; }
        grep -qE "^scanray: $d/s.pov:$at: " "$d/err" && grep -qF "$want" "$d/err" ||
            { fail_ "$m: expected s.pov:$at: ...$want..., got: $(first_line "$d/err")"; return 1; }
    done
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_shape_cylinder_degenerate() { shape_refused "$1" 'cylinder { <1, 2, 3>, <1, 2, 3>, 1 }' 3:1 "degenerate cylinder"; }
c_shape_cylinder_radius()     { shape_refused "$1" 'cylinder { 0, y, -1 }' 3:1 "cylinder radius must be positive"; }
c_shape_cone_radii()          { shape_refused "$1" 'cone { 0, 0, y, 0 }' 3:1 "cone radii"; }
c_shape_disc_zero_normal()    { shape_refused "$1" 'disc { 0, <0, 0, 0>, 1 }' 3:1 "disc normal must not be zero"; }
c_shape_smooth_zero_normal()  { shape_refused "$1" 'smooth_triangle { 0, y, x, <0,0,0>, z, y }' 3:28 "normal must not be zero"; }
c_shape_mesh_empty()          { shape_refused "$1" 'mesh { pigment { rgb 1 } }' 3:1 "a mesh needs at least one triangle"; }
c_shape_mesh_triangle_texture() { shape_refused "$1" 'mesh { triangle { 0, x, y texture { pigment { rgb 1 } } } }' 3:27 "take no modifiers"; }
c_shape_torus_reason()        { shape_refused "$1" 'torus { 1, 0.25 }' 3:1 "cannot be solved stably in Q16.16"; }
c_shape_out_of_range()        { shape_refused "$1" 'cylinder { 0, y, 1 translate <9e14, 0, 0> translate <9e14, 0, 0> }' '3:[0-9]+' "out of range"; }
# a degenerate triangle is dropped with a warning, as POV-Ray drops it
c_shape_degenerate_triangle_dropped() {
    local d=$1
    printf 'camera { location <0, 1, -5> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\ntriangle { 0, x, 2*x }\nsphere { 0, 1 }\n' > "$d/s.pov"
    sr "$d/out" "$d/err" --stats -q -W 32 -H 24 -o "$d/s.ppm" "$d/s.pov"
    expect_rc 0 "$d/err" || return 1
    grep -qF "s.pov:3:1: warning: degenerate triangle" "$d/err" || { fail_ "no warning: $(first_line "$d/err")"; return 1; }
    [[ $(stat_of "$d/err" objects) == 1 ]] || { fail_ "objects=$(stat_of "$d/err" objects), expected 1"; return 1; }
}
# a mesh of 10 million triangles (written by a #while) ends at the object
# limit, in well under the hang guard, with the old image kept
c_shape_mesh_ten_million() {
    local d=$1 t0 t1
    printf '%s\n' 'camera { location <0, 2, -5> look_at 0 }' 'light_source { <3, 5, -4> rgb 1 }' 'mesh {' \
        '#declare I = 0;' '#while (I < 10000000)' '  triangle { <I, 0, 0>, <I + 1, 0, 0>, <I, 1, 0> }' \
        '  #declare I = I + 1;' '#end' '}' > "$d/m.pov"
    printf 'keep me' > "$d/m.ppm"
    sr "$d/out" "$d/err" -q --mem 64000000 -W 32 -H 24 -o "$d/m.ppm" "$d/m.pov"
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    grep -qE "m.pov:6:3: more than 65535 objects" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    [[ "$(cat "$d/m.ppm")" == "keep me" ]] || { fail_ "the old image was clobbered"; return 1; }
    # the automatic block: a clear memory error instead
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/m.ppm" "$d/m.pov"
    expect_clean_failure "$d/err" || return 1
    why=$(first_line "$d/err" | sed "s#$d/##")
}
# --compile holds the shapes: the blob renders the text's bytes in both maths
c_shape_compiled() {
    local d=$1
    printf 'camera { location <0, 1, -5> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nsphere { 0, 1 }\ncone { 0, 1, y, 0 }\n' > "$d/s.pov"
    compiled_same "$d" "$d/s.pov" 32 24 both float fixed
}
# ---- xform: transforms (issue 14): hostile nesting and counts end in a clear
# error, fast; a singular matrix names its line:col; --compile refuses a
# transformed object and writes nothing
xform_scene() {   # FILE BODY: a scene around BODY
    printf '%s\n' '#version 3.7;' 'global_settings { assumed_gamma 1.0 }' \
        'camera { location <0, 1, -4> look_at 0 }' 'light_source { <2, 4, -3> rgb 1 }' "$2" > "$1"
}
c_xform_nested_transform_blocks() {
    local d=$1 body
    body="box { 0, 1 $(printf 'transform { %.0s' $(seq 1 5000))$(printf '} %.0s' $(seq 1 5000)) }"
    xform_scene "$d/deep.pov" "$body"
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/deep.pov"
    expect_clean_failure "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qE "deep.pov:5:[0-9]+: .*nested too deeply" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_xform_100000_rotates() {   # one object, 100000 items: composed in one pass
    local d=$1
    xform_scene "$d/many.pov" "box { -0.5, 0.5 $(printf 'rotate <0, 3.6, 0> %.0s' $(seq 1 100000)) pigment { rgb 1 } }"
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 -o "$d/out.ppm" "$d/many.pov"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 32 24 || return 1
}
c_xform_singular_matrix() {
    local d=$1
    xform_scene "$d/singular.pov" "sphere { 0, 1 matrix <1,0,0, 2,0,0, 0,0,1, 0,0,0> }"
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/singular.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qF "singular.pov:5:15: singular matrix" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_xform_compiled() {   # a transformed object in the blob: the text's bytes
    local d=$1
    xform_scene "$d/turned.pov" "plane { y, 0 } box { 0, 1 rotate y * 30 } sphere { x, 0.5 scale <1, 2, 1> }"
    compiled_same "$d" "$d/turned.pov" 32 24 both float fixed
}
# ---- patterns (checker, gradient, hexagon, brick, color_map, sky_sphere):
# bad and hostile input ends in one clear error at its line:col, fast

# SCENE-BODY EXPECTED-REGEX: the scene (after a camera and a light on lines
# 1-2) must fail with exit 2 and a message matching the regex
pattern_error_case() {
    local d=$1 body=$2 want=$3
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\n%s\n' "$body" > "$d/p.pov"
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/out.ppm" "$d/p.pov"
    expect_rc 2 "$d/err" || return 1
    [[ ! -e "$d/out.ppm" ]] || { fail_ "a failed load wrote $d/out.ppm"; return 1; }
    grep -qE "^scanray: $d/p.pov:$want" "$d/err" || { fail_ "expected 'p.pov:$want', got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_patterns_map_too_long() {
    local d=$1 map="" i
    for ((i = 0; i < 257; i++)); do map+="[0.5 rgb 1] "; done
    pattern_error_case "$d" "plane { y, 0 pigment { gradient x color_map { $map } } }" \
        "3:[0-9]+: more than 256 color_map entries"
}
c_patterns_map_decreasing() {
    pattern_error_case "$1" $'plane { y, 0 pigment { gradient x color_map {\n [0.6 rgb 1] [0.2 rgb 0] } } }' \
        "4:14: color_map values must not decrease"
}
c_patterns_map_three_values() {   # [v1 v2 c1 c2] is read; a third value is not
    pattern_error_case "$1" "plane { y, 0 pigment { gradient x color_map { [0 0.5 0.7 rgb 1 rgb 0] } } }" \
        "3:54: expected 'color' in a color_map entry \\[v1 v2 color C1 color C2\\], found '0.7'"
}
c_patterns_map_on_checker() {
    pattern_error_case "$1" "plane { y, 0 pigment { checker color_map { [0 rgb 1] } } }" \
        "3:[0-9]+: a color_map is for gradient"
}
c_patterns_scale_zero() {
    pattern_error_case "$1" "plane { y, 0 pigment { checker scale <1, 0, 1> } }" "3:32: scale by zero"
}
c_patterns_gradient_zero() {
    pattern_error_case "$1" "plane { y, 0 pigment { gradient <0, 0, 0> } }" "3:24: gradient vector must not be zero"
}
c_patterns_turbulence() {   # turbulence is for the noise patterns: refused on checker, not ignored
    pattern_error_case "$1" "plane { y, 0 pigment { checker turbulence 0.5 } }" \
        "3:32: turbulence, octaves, omega, lambda, noise_generator and the wave types are supported on the noise patterns only"
}
c_patterns_too_many_colours() {
    pattern_error_case "$1" "plane { y, 0 pigment { checker rgb 1, rgb 0, rgb 0.5 } }" \
        "3:[0-9]+: a colour after the pattern's own list"
}
c_patterns_transparent() {
    pattern_error_case "$1" "plane { y, 0 pigment { checker rgbt <1, 1, 1, 0.5> } }" \
        "3:[0-9]+: transparent pigments"
}
c_patterns_sky_without_pigment() {
    pattern_error_case "$1" "sky_sphere { }" "3:1: a sky_sphere needs a pigment"
}
c_patterns_brick_size_negative() {
    pattern_error_case "$1" "plane { y, 0 pigment { brick brick_size <1, -1, 1> } }" "3:30: brick_size must be positive"
}
c_patterns_nested_map_entries() {   # '[' nested past the parser's depth limit
    local d=$1 deep=""
    deep=$(printf '[%.0s' $(seq 1 200))
    pattern_error_case "$d" "plane { y, 0 pigment { gradient x color_map { $deep } } }" "3:[0-9]+: "
}
c_patterns_compiled() {   # patterns in the blob: the text's bytes
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nplane { y, 0 pigment { hexagon } }\nsky_sphere { pigment { gradient y color_map { [0 rgb 1] [1 rgb <0,0,1>] } } }\n' > "$d/p.pov"
    compiled_same "$d" "$d/p.pov" 32 24 both float fixed
}
c_patterns_many_objects() {   # 5000 patterned spheres from a #while: a declared
    # pattern is shared, not copied, so it loads in the default block and renders
    local d=$1
    cat > "$d/p.pov" <<'POV'
camera { location <0, 1, -40> look_at 0 }
light_source { <2, 40, -30> rgb 1 }
#declare P = pigment { checker rgb 1, rgb 0 scale 0.2 }
#declare I = 0;
#while (I < 5000)
  sphere { <mod(I, 100) - 50, div(I, 100) - 25, 0>, 0.4 pigment { P } }
  #declare I = I + 1;
#end
POV
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 "$d/p.pov"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 32 24 || return 1
}
# ---- noise patterns (bozo, granite, marble, ..., turbulence) and the
# orthographic camera: hostile input ends in bounded work or one clear error
c_noise_octaves_huge() {   # octaves are POV-Ray's 1..10: a huge count warns and renders 10, fast
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nplane { y, 0 pigment { bozo turbulence 1e6 octaves 1e9 omega 0.9 lambda 3 } }\n' > "$d/p.pov"
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/out.ppm" "$d/p.pov"
    expect_rc 0 "$d/err" || return 1
    grep -qE "p.pov:3:[0-9]+: .*octaves above 10: using 10" "$d/err" || { fail_ "no octaves warning: $(first_line "$d/err")"; return 1; }
    [[ -s "$d/out.ppm" ]] || { fail_ "no image"; return 1; }
    why="octaves 1e9 -> 10 with a warning, turbulence 1e6 renders"
}
c_noise_generator_3() {   # Perlin's generator has other tables: refused, not approximated
    pattern_error_case "$1" "plane { y, 0 pigment { bozo noise_generator 3 } }" \
        "3:29: noise_generator 3 \\(Perlin's"
}
c_noise_generator_range() {
    pattern_error_case "$1" "global_settings { noise_generator 7 }" "3:[0-9]+: noise_generator"
}
c_noise_turbulence_word() {   # turbulence takes a number or a vector
    pattern_error_case "$1" "plane { y, 0 pigment { marble turbulence \"a\" } }" "3:[0-9]+: "
}
c_noise_fixed_range() {   # fixed point: lambda^(octaves-1) past 16384 is refused at the pattern
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nplane { y, 0 pigment { granite lambda 9 octaves 10 } }\n' > "$d/p.pov"
    sr "$d/out" "$d/err" -q --math fixed -W 32 -H 24 -o "$d/out.ppm" "$d/p.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qE "p.pov:3:24: noise pattern out of range in fixed point" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
    sr "$d/out" "$d/err2" -q -W 32 -H 24 -o "$d/out.ppm" "$d/p.pov"
    expect_rc 0 "$d/err2" || return 1
    why=$(grep -m1 "out of range" "$d/err" | sed "s#$d/##")"; float renders it"
}
c_noise_compile_refused() {   # compiled scenes hold no pattern: a noise pattern is refused at its line:col
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nplane { y, 0 pigment { marble turbulence 0.5 } }\n' > "$d/p.pov"
    sr "$d/out" "$d/err" -q --compile -o "$d/p.blob" "$d/p.pov"
    expect_rc 2 "$d/err" || return 1
    [[ ! -e "$d/p.blob" ]] || { fail_ "--compile wrote $d/p.blob"; return 1; }
    grep -qE "^scanray: $d/p.pov:3:24: a noise pattern cannot be held by a compiled scene" "$d/err" ||
        { fail_ "got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_noise_ortho_compile_refused() {
    local d=$1
    printf 'camera { orthographic location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nsphere { 0, 1 pigment { rgb 1 } }\n' > "$d/p.pov"
    sr "$d/out" "$d/err" -q --compile -o "$d/p.blob" "$d/p.pov"
    expect_rc 2 "$d/err" || return 1
    [[ ! -e "$d/p.blob" ]] || { fail_ "--compile wrote $d/p.blob"; return 1; }
    grep -qE "^scanray: $d/p.pov:1:1: an orthographic camera cannot be held by a compiled scene" "$d/err" ||
        { fail_ "got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_noise_ortho_angle() {   # POV-Ray sizes it from angle and the distance; not done here: refused
    local d=$1
    printf 'light_source { <2, 4, -3> rgb 1 }\ncamera { orthographic location <0, 1, -4> angle 30 }\n' > "$d/p.pov"
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/out.ppm" "$d/p.pov"
    expect_rc 2 "$d/err" || return 1
    grep -qE "^scanray: $d/p.pov:2:1: angle with an orthographic camera is not supported" "$d/err" ||
        { fail_ "got: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}

# ---- csg: union, merge, object { }, declared objects (issue 14): hostile
# nesting and counts end in a clear error at their line:col, fast; misuse
# names its line:col; a union of plain objects compiles to a blob
csg_refused() {   # NAME BODY LINE:COL WANT: BODY (after a camera and a light) refused there, both maths
    local d=$1 body=$2 at=$3 want=$4 m
    printf 'camera { location <0, 1, -5> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\n%s\n' "$body" > "$d/s.pov"
    for m in float fixed; do
        sr "$d/out" "$d/err" -q --math $m -W 32 -H 24 -o "$d/s.ppm" "$d/s.pov"
        expect_clean_failure "$d/err" || return 1
        expect_rc 2 "$d/err" || return 1
        [[ ! -e "$d/s.ppm" ]] || { fail_ "$m: a refused scene wrote its image"; return 1; }
        grep -qE "^scanray: $d/s.pov:$at: " "$d/err" && grep -qF "$want" "$d/err" ||
            { fail_ "$m: expected s.pov:$at: ...$want..., got: $(first_line "$d/err")"; return 1; }
    done
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_csg_object_undeclared()     { csg_refused "$1" 'object { Nothing }' 3:10 "undeclared identifier"; }
c_csg_object_not_an_object()  { csg_refused "$1" $'#declare C = 1;\nobject { C }' 4:10 "not a declared object"; }
c_csg_object_empty()          { csg_refused "$1" 'object { }' 3:10 "expected a declared object or an object"; }
c_csg_quadric_used()          { csg_refused "$1" $'#declare Q = quadric { <1, 1, 1>, 0, 0, -1 }\nobject { Q }' 4:10 "unsupported keyword 'quadric'"; }
# #declare F = function ... and layered declared textures (textures.inc,
# functions.inc through shapes.inc): read, refused where they would matter
c_triangle_too_thin_fixed() {   # a sliver's barycentric weights leave Q16.16: refused in fixed, rendered in float
    local d=$1
    xform_scene "$d/t.pov" 'triangle { <-3, 0, 0>, <3, 0, 0>, <0, 0.00004, 0> pigment { rgb 1 } }'
    sr "$d/out" "$d/err" -q --math fixed -W 32 -H 24 -o "$d/t.ppm" "$d/t.pov"
    expect_rc 2 "$d/err" || return 1
    [[ ! -e "$d/t.ppm" ]] || { fail_ "a refused scene wrote its image"; return 1; }
    grep -qE "^scanray: $d/t.pov:5:1: triangle too thin for fixed point" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/t.ppm" "$d/t.pov"
    (( rc == 0 )) || { fail_ "float: exit $rc: $(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_decl_function_used()        { csg_refused "$1" $'#declare F = function(x, y) { x * (y + 1) }\nobject { F }' 4:10 "unsupported keyword 'function'"; }
c_decl_function_unclosed()    { csg_refused "$1" '#declare F = function(x) { x * (1 + x)' 4:1 "no matching '}' for function"; }
c_decl_function_params()      { csg_refused "$1" '#declare F = function(x { x }' 4:1 "no matching ')' for function"; }
c_decl_object_in_texture()    { csg_refused "$1" $'#declare B = sphere { 0, 1 }\nsphere { 0, 1 texture { B } }' 4:25 "'B' is an object in a texture"; }
c_layered_texture_top_transparent() {
    csg_refused "$1" $'#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0, 1, 0.5> } }\nsphere { 0, 1 texture { T } }' \
        4:25 "layered texture whose top layer is transparent"
}
c_layered_texture_opaque_top() {   # an opaque top layer hides the lower ones: the bytes of the top layer alone
    local d=$1 m
    xform_scene "$d/l.pov" $'#declare T = texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgb <0, 1, 0> } finish { phong 1 } }\nsphere { 0, 1 texture { T } }'
    xform_scene "$d/t.pov" 'sphere { 0, 1 texture { pigment { rgb <0, 1, 0> } finish { phong 1 } } }'
    for m in float fixed; do
        sr "$d/o1" "$d/e1" -q --math $m -W 40 -H 30 -o "$d/l.ppm" "$d/l.pov"
        (( rc == 0 )) || { fail_ "$m: layered: exit $rc: $(first_line "$d/e1")"; return 1; }
        sr "$d/o2" "$d/e2" -q --math $m -W 40 -H 30 -o "$d/t.ppm" "$d/t.pov"
        cmp -s "$d/l.ppm" "$d/t.ppm" || { fail_ "$m: the layered texture differs from its top layer"; return 1; }
    done
}
c_functions_inc_loads() {   # functions.inc (povray-includes) declares ~70 functions: a scene including it renders
    local d=$1
    [[ -f /usr/share/povray-3.7/include/functions.inc ]] || {
        [[ "${CI:-}" == true ]] && { fail_ "functions.inc missing (install povray-includes)"; return 1; }
        why="skipped: install povray-includes for functions.inc"; return 0; }
    xform_scene "$d/f.pov" $'#include "functions.inc"\nsphere { 0, 1 pigment { rgb 1 } }'
    sr "$d/out" "$d/err" -q -W 32 -H 24 -o "$d/f.ppm" "$d/f.pov"
    (( rc == 0 )) || { fail_ "exit $rc: $(first_line "$d/err")"; return 1; }
}
c_csg_object_after_modifier() { csg_refused "$1" 'union { sphere { 0, 1 } pigment { rgb 1 } sphere { x, 1 } }' 3:43 "an object after the modifiers"; }
c_csg_light_in_union()        { csg_refused "$1" 'union { sphere { 0, 1 } light_source { 0, rgb 1 } }' 3:25 "light_source inside a union"; }
c_csg_unclosed_union()        { csg_refused "$1" 'union { sphere { 0, 1 }' 4:1 "found end of file"; }
c_csg_bad_modifier()          { csg_refused "$1" 'union { sphere { 0, 1 } frobnicate 2 }' 3:25 "frobnicate"; }
c_csg_intersection_refused()  { csg_refused "$1" 'intersection { sphere { 0, 1 } box { 0, 1 } }' 3:1 "intersection"; }
c_csg_difference_refused()    { csg_refused "$1" 'difference { sphere { 0, 1 } box { 0, 1 } }' 3:1 "difference"; }
c_csg_nested_unions() {   # 5000 unions deep: the nesting limit, at its line:col, fast
    local d=$1 body
    body="$(printf 'union { %.0s' $(seq 1 5000))sphere { 0, 1 }$(printf ' }%.0s' $(seq 1 5000))"
    xform_scene "$d/deep.pov" "$body"
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/deep.pov"
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    expect_empty "$d/out" stdout || return 1
    grep -qE "deep.pov:5:[0-9]+: .*nested too deeply" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_csg_nested_objects() {   # object { object { ... } } 5000 deep, likewise
    local d=$1 body
    body="$(printf 'object { %.0s' $(seq 1 5000))sphere { 0, 1 }$(printf ' }%.0s' $(seq 1 5000))"
    xform_scene "$d/deep.pov" "$body"
    sr "$d/out" "$d/err" -q -W 32 -H 24 "$d/deep.pov"
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    grep -qE "deep.pov:5:[0-9]+: .*nested too deeply" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_csg_million_copies() {   # 10^6 copies of a declared object in a union, by #while: the object cap
    local d=$1
    printf '%s\n' 'camera { location <0, 2, -5> look_at 0 }' 'light_source { <3, 5, -4> rgb 1 }' \
        '#declare B = sphere { 0, 0.1 }' 'union {' '#declare I = 0;' '#while (I < 1000000)' \
        '  object { B translate <I, 0, 0> }' '  #declare I = I + 1;' '#end' '}' > "$d/m.pov"
    printf 'keep me' > "$d/m.ppm"
    sr "$d/out" "$d/err" -q --mem 64000000 -W 32 -H 24 -o "$d/m.ppm" "$d/m.pov"
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    grep -qE "m.pov:7:12: more than 65535 objects" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    [[ "$(cat "$d/m.ppm")" == "keep me" ]] || { fail_ "the old image was clobbered"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_csg_declared_union_copies() {   # a declared union of 100 spheres copied 700 times: the cap counts every copy
    local d=$1
    printf '%s\n' 'camera { location <0, 2, -5> look_at 0 }' 'light_source { <3, 5, -4> rgb 1 }' \
        '#declare U = union {' '#declare I = 0;' '#while (I < 100) sphere { <I, 0, 0>, 0.1 } #declare I = I + 1; #end' '}' \
        '#declare J = 0;' '#while (J < 700) object { U translate J * y } #declare J = J + 1; #end' > "$d/m.pov"
    sr "$d/out" "$d/err" -q --mem 64000000 -W 32 -H 24 -o "$d/m.ppm" "$d/m.pov"
    expect_clean_failure "$d/err" || return 1
    expect_rc 2 "$d/err" || return 1
    grep -qE "m.pov:8:27: more than 65535 objects" "$d/err" || { fail_ "$(first_line "$d/err")"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}
c_csg_counts() {   # a union's children are scene objects; a declaration alone adds none
    local d=$1
    printf '%s\n' 'camera { location <0, 1, -5> look_at 0 }' 'light_source { <2, 4, -3> rgb 1 }' \
        '#declare U = union { sphere { 0, 1 } box { 0, 1 } cylinder { 0, y, 1 } }' \
        'object { U } object { U translate x } union { object { U } sphere { y, 1 } }' > "$d/s.pov"
    sr "$d/out" "$d/err" --stats -q -W 32 -H 24 -o "$d/s.ppm" "$d/s.pov"
    expect_rc 0 "$d/err" || return 1
    [[ $(stat_of "$d/err" objects) == 10 ]] || { fail_ "objects=$(stat_of "$d/err" objects), expected 10"; return 1; }
}
c_csg_compile_union() {   # a union of spheres and boxes compiles; the blob renders the text's bytes
    local d=$1
    printf '%s\n' 'camera { location <0, 1, -5> look_at 0 }' 'light_source { <2, 4, -3> rgb 1 }' \
        '#declare B = sphere { 0, 0.5 pigment { rgb <1, 0, 0> } }' \
        'union { object { B translate -x } box { 0, 0.5 } object { B } pigment { rgb 1 } translate y }' > "$d/s.pov"
    sr "$d/out" "$d/err" --compile -o "$d/s.srb" "$d/s.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/a.ppm" "$d/err" -q -W 48 -H 32 -o "$d/a.ppm" "$d/s.pov"
    expect_rc 0 "$d/err" || return 1
    sr "$d/b.ppm" "$d/err" -q -W 48 -H 32 -o "$d/b.ppm" "$d/s.srb"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/a.ppm" "$d/b.ppm" "blob and text renders" || return 1
}

# ---- optics: clock, transparency (issue 14) ------------------------------------

optics_scene() {   # FILE: a clock scene (clock moves and colours the ball)
    cat > "$1" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1 pigment { rgb <0.8, 0.8, 0.7> } }
sphere { <clock * 2 - 1, 0.5, 0>, 1 pigment { rgb <clock_on, 0.4 + clock_delta, 0.9> } }
POV
}
c_clock_default_and_value() {   # no --clock: clock 0, clock_on false; --clock 0.5: 0.5 and true
    local d=$1
    optics_scene "$d/c.pov"
    sed 's/clock_on/0/; s/clock_delta/0/; s/clock/0/' "$d/c.pov" > "$d/c0.pov"
    sed 's/clock_on/1/; s/clock_delta/0/; s/clock/0.5/' "$d/c.pov" > "$d/c5.pov"
    sr "$d/a.ppm" "$d/err" -q -W 48 -H 36 "$d/c.pov"; expect_rc 0 "$d/err" || return 1
    sr "$d/b.ppm" "$d/err" -q -W 48 -H 36 "$d/c0.pov"; expect_rc 0 "$d/err" || return 1
    expect_same "$d/a.ppm" "$d/b.ppm" "default clock vs clock written as 0" || return 1
    sr "$d/c.ppm" "$d/err" -q -W 48 -H 36 --clock 0.5 "$d/c.pov"; expect_rc 0 "$d/err" || return 1
    sr "$d/e.ppm" "$d/err" -q -W 48 -H 36 "$d/c5.pov"; expect_rc 0 "$d/err" || return 1
    expect_same "$d/c.ppm" "$d/e.ppm" "--clock 0.5 vs clock written as 0.5" || return 1
    ! cmp -s "$d/a.ppm" "$d/c.ppm" || { fail_ "--clock 0.5 changed nothing"; return 1; }
}
c_clock_bad_value() {   # not a number: a usage error; out of range: refused by the core
    local d=$1
    optics_scene "$d/c.pov"
    sr "$d/out" "$d/err" -q --clock 0.5x "$d/c.pov"
    expect_rc 2 "$d/err" || return 1
    grep -q "clock must be a decimal number" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
    sr "$d/out" "$d/err" -q --clock "" "$d/c.pov"
    expect_rc 2 "$d/err" || return 1
    sr "$d/out" "$d/err" -q --clock 1e999 -o "$d/x.ppm" "$d/c.pov"
    expect_clean_failure "$d/err" || return 1
    grep -q "clock value" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
    [[ ! -e "$d/x.ppm" ]] || { fail_ "a refused clock wrote $d/x.ppm"; return 1; }
}
glass_scene() {   # FILE [FINISH]: a filter ball over a floor, reflective if FINISH says so
    cat > "$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at 0 }
light_source { <2, 6, -3> color rgb 1 area_light <1, 0, 0>, <0, 0, 1>, 3, 3 }
plane { y, -1 pigment { rgb <0.9, 0.9, 0.8> } }
sphere { 0, 1 pigment { rgbf <0.3, 0.9, 0.4, 0.8> } ${2:-} }
POV
}
c_optics_rays_within_plan() {   # transmitted rays counted, within the plan's worst case
    local d=$1 t w sh ws px
    glass_scene "$d/g.pov" "finish { reflection 0.3 }"
    sr "$d/out.ppm" "$d/err" -q -W 64 -H 48 --stats "$d/g.pov"
    expect_rc 0 "$d/err" || return 1
    t=$(stat_of "$d/err" transmitted_rays); w=$(stat_of "$d/err" worst_transmitted_per_pixel)
    sh=$(stat_of "$d/err" shadow_rays); ws=$(stat_of "$d/err" worst_shadow_per_pixel)
    px=$((64 * 48))
    (( t > 0 )) || { fail_ "a glass ball gave transmitted_rays=$t"; return 1; }
    (( t <= w * px )) || { fail_ "transmitted_rays=$t > worst $w x $px"; return 1; }
    (( sh <= ws * px )) || { fail_ "shadow_rays=$sh > worst $ws x $px"; return 1; }
    why="transmitted $t <= $((w * px)), shadow $sh <= $((ws * px))"
}
c_optics_opaque_pays_nothing() {   # no transparent pigment: no transmitted ray, none planned
    local d=$1
    sr "$d/out.ppm" "$d/err" -q -W 64 -H 48 --stats "$scenes/reflect.pov"
    expect_rc 0 "$d/err" || return 1
    [[ "$(stat_of "$d/err" transmitted_rays)" == 0 ]] || { fail_ "transmitted_rays=$(stat_of "$d/err" transmitted_rays)"; return 1; }
    [[ "$(stat_of "$d/err" worst_transmitted_per_pixel)" == 0 ]] ||
        { fail_ "worst_transmitted_per_pixel=$(stat_of "$d/err" worst_transmitted_per_pixel)"; return 1; }
}
c_hostile_nested_transparent() {   # 1000 nested clear spheres: SR_MAX_TRANSMIT ends each path
    local d=$1 t w
    cat > "$d/n.pov" <<'POV'
camera { location <0, 0, -30> look_at 0 }
light_source { <5, 10, -20> color rgb 1 }
#declare I = 0;
#while (I < 1000)
  sphere { 0, 1 + I * 0.02 pigment { rgbf <1, 1, 1, 1> } }
  #declare I = I + 1;
#end
POV
    sr "$d/out.ppm" "$d/err" -q -W 32 -H 24 --stats "$d/n.pov"
    expect_rc 0 "$d/err" || return 1
    t=$(stat_of "$d/err" transmitted_rays); w=$(stat_of "$d/err" worst_transmitted_per_pixel)
    (( w <= 64 )) || { fail_ "worst_transmitted_per_pixel=$w"; return 1; }
    (( t <= w * 32 * 24 )) || { fail_ "transmitted_rays=$t > $w per pixel"; return 1; }
    why="transmitted_rays=$t, at most $w a pixel"
}
c_optics_compile_refused() {   # the blob has no filter or transmit: refused at the object
    local d=$1
    glass_scene "$d/g.pov"
    sr "$d/out" "$d/err" -q --compile -o "$d/g.blob" "$d/g.pov"
    expect_clean_failure "$d/err" || return 1
    [[ ! -e "$d/g.blob" ]] || { fail_ "--compile wrote $d/g.blob"; return 1; }
    grep -qE "^scanray: $d/g.pov:6:1: compiled scenes cannot hold transparent pigments" "$d/err" ||
        { fail_ "got: $(first_line "$d/err")"; return 1; }
}
c_optics_ior_refused() {   # refraction is outside the subset: interior is refused at its line:col
    local d=$1
    glass_scene "$d/g.pov" "interior { ior 1.5 }"
    sr "$d/out" "$d/err" -q "$d/g.pov"
    expect_clean_failure "$d/err" || return 1
    grep -qE "^scanray: $d/g.pov:6:[0-9]+: .*interior" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
}
c_optics_adaptive_refused() {   # adaptive area light + transparency: refused at the light
    local d=$1
    glass_scene "$d/g.pov"
    sed -i 's/3, 3 }/3, 3 adaptive 1 }/' "$d/g.pov"
    sr "$d/out" "$d/err" -q "$d/g.pov"
    expect_clean_failure "$d/err" || return 1
    grep -qE "^scanray: $d/g.pov:4:1: an adaptive area light in a scene with transparent objects" "$d/err" ||
        { fail_ "got: $(first_line "$d/err")"; return 1; }
}

fog_error_case() {   # DIR FOG WANT: the fog statement on line 3 is refused with WANT
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\n%s\nsphere { 0, 1 pigment { rgb 1 } }\n' "$2" > "$d/f.pov"
    sr "$d/out" "$d/err" -q -o "$d/f.ppm" "$d/f.pov"
    expect_clean_failure "$d/err" || return 1
    [[ ! -e "$d/f.ppm" ]] || { fail_ "a refused fog wrote $d/f.ppm"; return 1; }
    grep -qE "^scanray: $d/f.pov:$3" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
}
c_fog_without_distance() { fog_error_case "$1" "fog { color rgb 0.5 }" "3:1: a fog needs a distance"; }
c_fog_distance_zero() { fog_error_case "$1" "fog { distance 0 color rgb 0.5 }" "3:7: fog distance must be positive"; }
c_fog_ground_refused() { fog_error_case "$1" "fog { distance 5 fog_type 2 color rgb 0.5 }" "3:18: only fog_type 1"; }
c_fog_twice_refused() { fog_error_case "$1" "fog { distance 5 } fog { distance 3 }" "3:20: only one fog"; }
c_fog_compile_refused() {   # the blob has no fog: refused at it
    local d=$1
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nfog { distance 5 color rgb 0.5 }\nsphere { 0, 1 pigment { rgb 1 } }\n' > "$d/f.pov"
    sr "$d/out" "$d/err" -q --compile -o "$d/f.blob" "$d/f.pov"
    expect_clean_failure "$d/err" || return 1
    [[ ! -e "$d/f.blob" ]] || { fail_ "--compile wrote $d/f.blob"; return 1; }
    grep -qE "^scanray: $d/f.pov:3:1: compiled scenes cannot hold a fog" "$d/err" || { fail_ "got: $(first_line "$d/err")"; return 1; }
}
c_fog_changes_the_picture() {   # the same scene with and without fog: not the same bytes, no more rays
    local d=$1 a b
    printf 'camera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3> rgb 1 }\nsphere { 0, 1 pigment { rgb 1 } }\n' > "$d/a.pov"
    sed '2a fog { distance 3 color rgb <0.5, 0.6, 0.7> }' "$d/a.pov" > "$d/b.pov"
    sr "$d/a.ppm" "$d/a.err" -q -W 32 -H 24 --stats "$d/a.pov"; expect_rc 0 "$d/a.err" || return 1
    sr "$d/b.ppm" "$d/b.err" -q -W 32 -H 24 --stats "$d/b.pov"; expect_rc 0 "$d/b.err" || return 1
    ! cmp -s "$d/a.ppm" "$d/b.ppm" || { fail_ "the fog changed nothing"; return 1; }
    a=$(stat_of "$d/a.err" worst_rays); b=$(stat_of "$d/b.err" worst_rays)
    [[ "$a" == "$b" ]] || { fail_ "worst_rays $a without fog, $b with it"; return 1; }
}

# ---- run ----------------------------------------------------------------------------

pass=0
fail=0
selected() {
    local g
    [[ -z "${CLI_CASES:-}" ]] && return 0
    for g in $CLI_CASES; do
        # shellcheck disable=SC2053
        [[ "$1" == $g ]] && return 0
    done
    return 1
}
# every c_NAME function above is a case, run in the order they are written
for fn in $(grep -oE '^c_[a-z0-9_]+\(\)' "$here/run.sh" | tr -d '()'); do
    name=${fn#c_}
    selected "$name" || continue
    d=$cases_dir/$name
    mkdir -p "$d"
    why=""
    if "$fn" "$d"; then
        pass=$((pass + 1))
        echo "cli: $name PASS${why:+ ($why)}"
    else
        fail=$((fail + 1))
        echo "cli: $name FAIL (${why:-failed})"
    fi
done
echo "$pass passed, $fail failed"
(( fail == 0 ))

#!/usr/bin/env bash
# tests/cli/output_safety.sh - black-box tests of where the host CLI writes,
# as an adversary would aim it (issue 9): symlinks (chains, dangling, into
# other directories, to descriptors, FIFOs and device nodes), closed
# descriptors 0/1/2, every terminating signal mid-render, read-only, 0600,
# foreign-owned and hard-linked targets, terminals, an LED log naming the
# scene or the output, and the host's memory block and small option limits.
# Every case checks that files which must not change are unchanged byte for
# byte, and that no temporary file is left behind.
#
# Never aims at a real system path as something that could be destroyed if
# the CLI regressed: descriptors are reached through symlinks made here
# (pointing at /proc/self/fd/N), device nodes are private copies made with
# mknod (a case that cannot make one fails under CI=true, else skips).
#
# usage: tests/cli/output_safety.sh SCANRAY OUTDIR
#   RUN_TARGET, CLI_CASES, CLI_TIMEOUT: as for tests/cli/run.sh
# Needs bash, python3, coreutils, util-linux (setpriv, for the non-root case).
# Output: "cli: os_NAME PASS|FAIL (detail)" per case, then "N passed, M failed".
set -uo pipefail

if (( $# != 2 )); then
    echo "usage: tests/cli/output_safety.sh SCANRAY OUTDIR" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
read -r -a run_target <<< "${RUN_TARGET:-}"
tmo=${CLI_TIMEOUT:-120}
python=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) || python=python3
helper=$here/output_safety.py
if [[ ! -x "$1" ]]; then
    echo "cli: '$1' is not an executable file" >&2
    exit 2
fi
scanray=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mkdir -p "$2" || exit 2
out=$(cd "$2" && pwd)
scenes=$root/scenes
small=$scenes/soft_2x2.pov
# seconds of work whatever the speed (soft_16x16 at 640x480 now ends within
# the 0.15 s the signal cases wait): focal blur, 1280x960 where it is killed
slow=$scenes/dof_near.pov
srun=("${run_target[@]}" "$scanray")

# ---- helpers -------------------------------------------------------------------

rc=0
why=""
fail_() { why="$*"; return 1; }
first_line() { head -n 1 "$1" | cut -c 1-160; }
# a feature of the machine the case needs: a failure under CI, else a skip
need_() { if [[ "${CI:-}" == true ]]; then fail_ "$*"; return 1; fi; why="skipped: $*"; return 2; }

# sr OUT ERR ARGS...: run scanray with a hang guard, stdin from /dev/null
sr() {
    local o=$1 e=$2
    shift 2
    timeout -k 5 "$tmo" "${srun[@]}" "$@" >"$o" 2>"$e" </dev/null
    rc=$?
}
expect_rc() {      # N ERR
    (( rc == $1 )) || { fail_ "exit $rc, expected $1: $(first_line "$2")"; return 1; }
}
expect_msg() {     # ERR SUBSTRING: the message says it (case-insensitive)
    grep -qiF -- "$2" "$1" || { fail_ "message does not say '$2': $(first_line "$1")"; return 1; }
}
expect_ppm() {     # FILE W H: exactly a P6 header and W*H*3 bytes
    local hdr size
    hdr=$(printf 'P6\n%d %d\n255\n_' "$2" "$3")
    hdr=${hdr%_}
    cmp -s <(printf '%s' "$hdr") <(head -c "${#hdr}" "$1") ||
        { fail_ "$(basename "$1"): not a ${2}x$3 P6 image: $(head -c 20 "$1" | od -An -c | tr -s ' ' | head -c 60)"; return 1; }
    size=$(stat -c %s "$1")
    (( size == ${#hdr} + $2 * $3 * 3 )) ||
        { fail_ "$(basename "$1"): $size bytes, expected $(( ${#hdr} + $2 * $3 * 3 ))"; return 1; }
}
expect_same() {    # A B WHAT
    cmp -s "$1" "$2" || { fail_ "$3: $(cmp "$1" "$2" 2>&1 | head -n 1)"; return 1; }
}
expect_link() {    # LINK TEXT: still a symlink with that text
    [[ -L "$1" ]] || { fail_ "$(basename "$1") is no longer a symlink (now a $(stat -c %F "$1" 2>/dev/null || echo 'missing file'))"; return 1; }
    [[ "$(readlink "$1")" == "$2" ]] || { fail_ "$(basename "$1") now points at $(readlink "$1"), not $2"; return 1; }
}
no_tmp() {         # DIR...: nothing named *.tmp.* in any
    local t
    t=$(find "$@" -maxdepth 1 -name '*.tmp.*' -printf '%f ' 2>/dev/null | head -c 200)
    [[ -z "$t" ]] || { fail_ "temporary files left behind: $t"; return 1; }
}
old_content() {    # FILE: bytes a render never produces, and a copy FILE.orig beside the case
    printf 'old content, not a PPM\n' > "$1"
    head -c 2048 /dev/zero | tr '\0' 'x' >> "$1"
    cp "$1" "$1.orig"
}
stat_of() { sed -n "s/^$2=//p" "$1" | head -n 1; }
# a private device node (major:minor of /dev/null 1:3, /dev/full 1:7)
private_node() {   # PATH MAJOR MINOR
    mknod "$1" c "$2" "$3" 2>/dev/null
}

# ---- symlinks --------------------------------------------------------------------

c_os_link_to_file() {          # -o LINK: the file it points at gets the image, the link stays
    local d=$1
    old_content "$d/real.ppm"
    ln -s real.ppm "$d/link.ppm"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/link.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_link "$d/link.ppm" real.ppm || return 1
    expect_ppm "$d/real.ppm" 8 6 || return 1
    no_tmp "$d" || return 1
}
c_os_link_chain_dirs() {       # a relative link into another directory, to an absolute link, to a file
    local d=$1
    mkdir -p "$d/a" "$d/b" "$d/c"
    old_content "$d/c/real.ppm"
    ln -s "$d/c/real.ppm" "$d/b/abs"
    ln -s ../b/abs "$d/a/rel"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/a/rel" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_link "$d/a/rel" ../b/abs || return 1
    expect_link "$d/b/abs" "$d/c/real.ppm" || return 1
    expect_ppm "$d/c/real.ppm" 8 6 || return 1
    no_tmp "$d/a" "$d/b" "$d/c" || return 1
}
c_os_link_dir_component() {    # a symlinked directory on the way: the file inside it is written
    local d=$1
    mkdir -p "$d/real_dir"
    ln -s real_dir "$d/dir_link"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/dir_link/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_link "$d/dir_link" real_dir || return 1
    expect_ppm "$d/real_dir/out.ppm" 8 6 || return 1
    no_tmp "$d" "$d/real_dir" || return 1
}
c_os_link_dangling() {         # a link to a file not yet made: it is made there, the link stays
    local d=$1 m
    mkdir -p "$d/elsewhere" "$d/links"
    ln -s ../elsewhere/new.ppm "$d/links/dangling"
    ( umask 022; exec timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/links/dangling" "$small" ) \
        >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 0 "$d/err" || return 1
    expect_link "$d/links/dangling" ../elsewhere/new.ppm || return 1
    expect_ppm "$d/elsewhere/new.ppm" 8 6 || return 1
    m=$(stat -c %a "$d/elsewhere/new.ppm")
    [[ "$m" == 644 ]] || { fail_ "new file through the link has mode $m, expected 644 (umask 022)"; return 1; }
    no_tmp "$d/links" "$d/elsewhere" || return 1
}
c_os_link_dangling_no_dir() {  # a link into a directory that does not exist: exit 1, link untouched
    local d=$1
    ln -s no/such/dir/x.ppm "$d/dangling"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/dangling" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_link "$d/dangling" no/such/dir/x.ppm || return 1
    expect_msg "$d/err" "$d/dangling" || return 1
    no_tmp "$d" || return 1
}
c_os_link_loop() {             # a -> b -> a: exit 1 and a message, both links untouched
    local d=$1
    ln -s b "$d/a"
    ln -s a "$d/b"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/a" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_link "$d/a" b || return 1
    expect_link "$d/b" a || return 1
    expect_msg "$d/err" "symbolic links" || return 1
    no_tmp "$d" || return 1
}
c_os_link_failed_run_keeps_target() {   # a bad scene: the file behind the link is unchanged
    local d=$1
    old_content "$d/real.ppm"
    ln -s real.ppm "$d/link.ppm"
    printf 'sphere { 0, 1 }\ntorus { 1, 0.2 }\n' > "$d/bad.pov"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/link.ppm" "$d/bad.pov"
    expect_rc 2 "$d/err" || return 1
    expect_same "$d/real.ppm.orig" "$d/real.ppm" "a failed run changed the file behind the link" || return 1
    expect_link "$d/link.ppm" real.ppm || return 1
    no_tmp "$d" || return 1
}
c_os_link_to_stdout_file() {   # what -o /dev/stdout does, with stdout a file: the image is in it
    local d=$1
    ln -s /proc/self/fd/1 "$d/so"
    ln -s so "$d/so2"                      # and through a second link
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/so2" "$small" >"$d/f.ppm" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/f.ppm" 8 6 || return 1
    expect_link "$d/so" /proc/self/fd/1 || return 1
    expect_link "$d/so2" so || return 1
    no_tmp "$d" || return 1
}
c_os_link_to_stdout_pipe() {   # the same with stdout a pipe: streamed into it
    local d=$1
    ln -s /proc/self/fd/1 "$d/so"
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/so" "$small" 2>"$d/err" </dev/null | cat >"$d/f.ppm"
    rc=${PIPESTATUS[0]}
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/f.ppm" 8 6 || return 1
    expect_link "$d/so" /proc/self/fd/1 || return 1
}
c_os_link_to_fd3() {           # a descriptor other than 1, opened by the shell with >>: appended to
    local d=$1
    ln -s /proc/self/fd/3 "$d/fd3"
    printf 'HEAD' > "$d/f"
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/fd3" "$small" 3>>"$d/f" >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 0 "$d/err" || return 1
    [[ "$(head -c 4 "$d/f")" == HEAD ]] || { fail_ "the descriptor's earlier bytes were overwritten"; return 1; }
    tail -c +5 "$d/f" > "$d/img.ppm"
    expect_ppm "$d/img.ppm" 8 6 || return 1
    [[ ! -s "$d/stdout" ]] || { fail_ "the image also went to stdout"; return 1; }
    expect_link "$d/fd3" /proc/self/fd/3 || return 1
}
c_os_link_to_read_only_fd() {  # a descriptor open only for reading: exit 1, its file untouched
    local d=$1
    ln -s /proc/self/fd/0 "$d/fd0"
    old_content "$d/in"
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/fd0" "$small" <"$d/in" >"$d/stdout" 2>"$d/err"
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "not open for writing" || return 1
    expect_same "$d/in.orig" "$d/in" "the file behind descriptor 0 changed" || return 1
    expect_link "$d/fd0" /proc/self/fd/0 || return 1
}
c_os_link_to_fifo() {          # through a link to a FIFO: into the FIFO; it and the link stay
    local d=$1 reader src _
    mkfifo "$d/pipe" || { fail_ "mkfifo"; return 1; }
    ln -s pipe "$d/link"
    timeout 60 cat "$d/pipe" > "$d/got" &
    reader=$!
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/link" "$small"
    src=$rc
    for _ in $(seq 1 50); do kill -0 "$reader" 2>/dev/null || break; sleep 0.1; done
    kill "$reader" 2>/dev/null
    wait "$reader" 2>/dev/null
    rc=$src
    [[ -p "$d/pipe" ]] || { fail_ "exit $rc, the FIFO was replaced by a $(stat -c %F "$d/pipe" 2>/dev/null || echo 'missing file')"; return 1; }
    expect_link "$d/link" pipe || return 1
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/got" 8 6 || return 1
    no_tmp "$d" || return 1
}
c_os_link_to_null_node() {     # through a link to a (private) null device: it stays a device
    local d=$1
    private_node "$d/null" 1 3 || { need_ "cannot make a device node with mknod"; return $(( $? == 2 ? 0 : 1 )); }
    ln -s null "$d/link"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/link" "$small"
    [[ -c "$d/null" ]] || { fail_ "exit $rc, the device node was replaced by a $(stat -c %F "$d/null")"; return 1; }
    expect_link "$d/link" null || return 1
    expect_rc 0 "$d/err" || return 1
    no_tmp "$d" || return 1
}
c_os_link_to_full_node() {     # a (private) /dev/full behind a link: exit 1, write failed, all stays
    local d=$1
    private_node "$d/full" 1 7 || { need_ "cannot make a device node with mknod"; return $(( $? == 2 ? 0 : 1 )); }
    ln -s full "$d/link"
    sr "$d/stdout" "$d/err" -q -W 64 -H 48 -o "$d/link" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "write failed" || return 1
    [[ -c "$d/full" ]] || { fail_ "the device node was replaced"; return 1; }
    expect_link "$d/link" full || return 1
    no_tmp "$d" || return 1
}
c_os_block_device_refused() {  # a (private) block device node is never written
    local d=$1
    mknod "$d/blk" b 7 200 2>/dev/null || { need_ "cannot make a block device node with mknod"; return $(( $? == 2 ? 0 : 1 )); }
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/blk" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "block device" || return 1
    [[ -b "$d/blk" ]] || { fail_ "the node was replaced"; return 1; }
}

# ---- closed descriptors ---------------------------------------------------------

# closed FDSPEC OUT ERR ARGS...: scanray started with some of 0/1/2 closed
closed() {
    local spec=$1 o=$2 e=$3
    shift 3
    case $spec in
        2) ( exec 2>&-; exec timeout -k 5 "$tmo" "${srun[@]}" "$@" ) >"$o" 2>"$e" </dev/null ;;
        1) ( exec 1>&-; exec timeout -k 5 "$tmo" "${srun[@]}" "$@" ) 2>"$e" </dev/null ;;
        0) ( exec 0<&-; exec timeout -k 5 "$tmo" "${srun[@]}" "$@" ) >"$o" 2>"$e" ;;
        012) ( exec 0<&- 1>&- 2>&-; exec timeout -k 5 "$tmo" "${srun[@]}" "$@" ) ;;
    esac
    rc=$?
}
c_os_closed_stderr_stats() {   # --stats with stderr closed: not inside the image
    local d=$1
    closed 2 "$d/stdout" "$d/err" -q --stats -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 8 6 || return 1
}
c_os_closed_stderr_leds() {    # --leds sim (on stderr) with stderr closed: no LED lines in the image
    local d=$1                 # (every=1: the busy LED changes on every row, while the file is open)
    closed 2 "$d/stdout" "$d/err" -q --leds sim,every=1 -W 8 -H 32 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 8 32 || return 1
}
c_os_closed_stdout_led_log() { # image to a closed stdout, LEDs to a file: refused, the log not made
    local d=$1
    closed 1 "$d/stdout" "$d/err" -q --leds "sim:$d/led.log" -W 8 -H 6 "$small"
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "standard output" || return 1
    [[ ! -e "$d/led.log" ]] || { fail_ "the LED log was created ($(wc -c <"$d/led.log") bytes: $(head -c 40 "$d/led.log" | tr -c '[:print:]' '.'))"; return 1; }
    # with -o FILE the run goes on: the image in the file, only LED lines in the log
    closed 1 "$d/stdout" "$d/err" -q --leds "sim:$d/led.log" -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || { why="with -o: $why"; return 1; }
    expect_ppm "$d/out.ppm" 8 6 || return 1
    grep -qvE '^(busy|done|error)=[01]$' "$d/led.log" && { fail_ "the LED log holds more than LED lines"; return 1; }
    grep -q '^done=1$' "$d/led.log" || { fail_ "the LED log does not end with done=1"; return 1; }
}
c_os_closed_stdout_via_link() {  # stdout closed, -o a link to /proc/self/fd/1: refused
    local d=$1
    ln -s /proc/self/fd/1 "$d/so"
    closed 1 "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/so" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "closed" || return 1
    expect_link "$d/so" /proc/self/fd/1 || return 1
}
c_os_closed_stdin() {          # scene "-" from a closed stdin: refused; a scene file still renders
    local d=$1
    closed 0 "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" -
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "standard input" || return 1
    [[ ! -e "$d/out.ppm" ]] || { fail_ "an output file was made"; return 1; }
    closed 0 "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 8 6 || return 1
}
c_os_closed_all() {            # 0, 1 and 2 closed, with --stats and --leds sim: the image is clean
    local d=$1
    closed 012 - - -q --stats --leds sim -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 /dev/null || return 1
    expect_ppm "$d/out.ppm" 8 6 || return 1
}

# ---- signals -----------------------------------------------------------------------

# sig_case DIR SIG: SIG mid-render kills the run; the old file is intact, no temporary
sig_case() {
    local d=$1 sig=$2 r want
    old_content "$d/out.ppm"
    r=$("$python" "$helper" signal "$sig" "$d/out.ppm" - "${srun[@]}" -q -j 1 -W 1280 -H 960 \
        -o "$d/out.ppm" "$slow" 2>"$d/err")
    want=$("$python" -c "import signal,sys; n=sys.argv[1]; print(-(signal.SIGRTMIN+int(n[6:])) if n.startswith('RTMIN+') else -getattr(signal,'SIG'+n))" "$sig")
    [[ "$r" == "$want" ]] || { fail_ "SIG$sig: ended with '$r', expected $want (killed by it): $(first_line "$d/err")"; return 1; }
    expect_same "$d/out.ppm.orig" "$d/out.ppm" "SIG$sig changed the output file" || return 1
    no_tmp "$d" || { why="SIG$sig: $why"; return 1; }
}
c_os_signals() {
    local d=$1 s list="HUP INT QUIT TERM USR1 USR2 ALRM VTALRM PROF XCPU XFSZ RTMIN+1"
    # qemu-user keeps host real-time signals for itself: a host SIGRTMIN+1
    # never reaches the guest, so that one is only sent natively
    (( ${#run_target[@]} )) && list=${list% RTMIN+1}
    for s in $list; do
        mkdir -p "$d/$s"
        sig_case "$d/$s" "$s" || return 1
    done
    why=$list
}
c_os_signal_through_link() {   # the temporary is beside the real file in another directory
    local d=$1 r
    mkdir -p "$d/real" "$d/links"
    old_content "$d/real/out.ppm"
    ln -s ../real/out.ppm "$d/links/out.ppm"
    r=$("$python" "$helper" signal USR1 "$d/real/out.ppm" - "${srun[@]}" -q -j 1 -W 1280 -H 960 \
        -o "$d/links/out.ppm" "$slow" 2>"$d/err")
    [[ "$r" == -10 ]] || { fail_ "ended with '$r', expected -10 (SIGUSR1): $(first_line "$d/err")"; return 1; }
    expect_same "$d/real/out.ppm.orig" "$d/real/out.ppm" "SIGUSR1 changed the file behind the link" || return 1
    expect_link "$d/links/out.ppm" ../real/out.ppm || return 1
    no_tmp "$d/real" "$d/links" || return 1
}
c_os_signal_ignored_stays_ignored() {  # started with HUP ignored (nohup): HUP does not end it
    local d=$1 r
    r=$("$python" "$helper" signal HUP "$d/out.ppm" HUP "${srun[@]}" -q -j 2 -W 320 -H 240 \
        -o "$d/out.ppm" "$slow" 2>"$d/err")
    [[ "$r" == 0 ]] || { fail_ "ended with '$r', expected exit 0: $(first_line "$d/err")"; return 1; }
    expect_ppm "$d/out.ppm" 320 240 || return 1
    no_tmp "$d" || return 1
}

# ---- targets -----------------------------------------------------------------------

c_os_readonly_target() {       # 0444: refused (also as root) and unchanged; --force replaces, keeps 0444
    local d=$1 m
    old_content "$d/out.ppm"
    chmod 444 "$d/out.ppm"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "read-only" || return 1
    expect_msg "$d/err" "--force" || return 1
    expect_same "$d/out.ppm.orig" "$d/out.ppm" "a read-only target changed" || return 1
    no_tmp "$d" || return 1
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 --force -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || { why="--force: $why"; return 1; }
    expect_ppm "$d/out.ppm" 8 6 || return 1
    m=$(stat -c %a "$d/out.ppm")
    [[ "$m" == 444 ]] || { fail_ "--force gave mode $m, expected 444 kept"; return 1; }
}
c_os_readonly_through_link() { # a link to a 0400 file: refused, unchanged
    local d=$1
    old_content "$d/real.ppm"
    chmod 400 "$d/real.ppm"
    ln -s real.ppm "$d/link.ppm"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/link.ppm" "$small"
    expect_rc 1 "$d/err" || return 1
    expect_same "$d/real.ppm.orig" "$d/real.ppm" "a read-only target behind a link changed" || return 1
    expect_link "$d/link.ppm" real.ppm || return 1
}
c_os_not_writable_non_root() { # as a user who may write the directory but not the file: refused
    local d=$1
    command -v setpriv >/dev/null || { need_ "no setpriv (Debian package util-linux)"; return $(( $? == 2 ? 0 : 1 )); }
    if (( $(id -u) != 0 )); then why="skipped: needs root to become another user"; return 0; fi
    mkdir -p "$d/o"
    chmod 1777 "$d/o"
    old_content "$d/o/out.ppm"                # root's, 0644: nobody may not write it
    chmod 755 "$d"                            # nobody must reach the directory
    timeout -k 5 "$tmo" setpriv --reuid=65534 --regid=65534 --clear-groups "${srun[@]}" -q -W 8 -H 6 \
        -o "$d/o/out.ppm" "$small" >"$d/stdout" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "read-only" || return 1
    expect_same "$d/o/out.ppm.orig" "$d/o/out.ppm" "a file the user may not write changed" || return 1
    no_tmp "$d/o" || return 1
}
c_os_mode_kept() {             # 0600 stays 0600, 0640 stays 0640, whatever the umask
    local d=$1 m mode
    for mode in 600 640 604; do
        old_content "$d/out$mode.ppm"
        chmod "$mode" "$d/out$mode.ppm"
        ( umask 000; exec timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 -o "$d/out$mode.ppm" "$small" ) \
            >"$d/stdout" 2>"$d/err" </dev/null
        rc=$?
        expect_rc 0 "$d/err" || return 1
        expect_ppm "$d/out$mode.ppm" 8 6 || return 1
        m=$(stat -c %a "$d/out$mode.ppm")
        [[ "$m" == "$mode" ]] || { fail_ "a $mode target became $m"; return 1; }
    done
}
c_os_owner_kept() {            # root replacing another user's file: the file stays that user's
    local d=$1 o
    if (( $(id -u) != 0 )); then why="skipped: needs root to own a file as another user"; return 0; fi
    old_content "$d/out.ppm"
    chown 65534:65534 "$d/out.ppm"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 8 6 || return 1
    o=$(stat -c %u:%g "$d/out.ppm")
    [[ "$o" == 65534:65534 ]] || { fail_ "owner became $o, expected 65534:65534"; return 1; }
}
c_os_hard_link_said() {        # a hard-linked target: replaced, the other name keeps the old bytes, and it says so
    local d=$1
    old_content "$d/out.ppm"
    ln "$d/out.ppm" "$d/other.ppm"
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    expect_ppm "$d/out.ppm" 8 6 || return 1
    expect_same "$d/out.ppm.orig" "$d/other.ppm" "the other hard link changed" || return 1
    expect_msg "$d/err" "hard link" || return 1
    # a file with one link: no such warning
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$d/out.ppm" "$small"
    expect_rc 0 "$d/err" || return 1
    [[ ! -s "$d/err" ]] || { fail_ "a single-link target still warns: $(first_line "$d/err")"; return 1; }
}
c_os_dev_tty_refused() {       # -o /dev/tty (a terminal), directly and through a link: exit 2, nothing on it
    local d=$1 r
    ln -s /dev/tty "$d/tty"
    for t in /dev/tty "$d/tty"; do
        "$python" "$helper" tty "$d/res" "${srun[@]}" -q -W 8 -H 6 -o "$t" "$small" >"$d/stdout" 2>"$d/err"
        read -r rc r < "$d/res"
        expect_rc 2 "$d/err" || { why="-o $t: $why"; return 1; }
        (( r == 0 )) || { fail_ "-o $t: $r bytes reached the terminal"; return 1; }
        expect_msg "$d/err" "terminal" || return 1
    done
    expect_link "$d/tty" /dev/tty || return 1
    # stdout on the terminal, -o a link to /proc/self/fd/1: refused too
    ln -s /proc/self/fd/1 "$d/so"
    "$python" "$helper" tty "$d/res" --stdout-tty "${srun[@]}" -q -W 8 -H 6 -o "$d/so" "$small" 2>"$d/err"
    read -r rc r < "$d/res"
    expect_rc 2 "$d/err" || { why="-o /proc/self/fd/1 on a terminal: $why"; return 1; }
    (( r == 0 )) || { fail_ "-o /proc/self/fd/1: $r bytes reached the terminal"; return 1; }
}
c_os_led_log_is_scene() {      # --leds sim:SCENE: refused before anything is written, the scene intact
    local d=$1
    cp "$small" "$d/s.pov"
    cp "$small" "$d/s.pov.orig"
    ln -s s.pov "$d/s_link.pov"
    for log in "$d/s.pov" "$d/s_link.pov"; do
        sr "$d/stdout" "$d/err" -q -W 8 -H 6 --leds "sim:$log" -o "$d/out.ppm" "$d/s.pov"
        expect_rc 2 "$d/err" || { why="sim:$log: $why"; return 1; }
        expect_msg "$d/err" "scene" || return 1
        expect_same "$d/s.pov.orig" "$d/s.pov" "the scene changed" || return 1
        [[ ! -e "$d/out.ppm" ]] || { fail_ "an output file was made"; return 1; }
    done
    # the framebuffer as the only output (no -o): still refused first
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 --fb "$d/no_fb" --leds "sim:$d/s.pov" "$d/s.pov"
    expect_rc 2 "$d/err" || { why="--fb: $why"; return 1; }
    expect_msg "$d/err" "scene" || return 1
    expect_same "$d/s.pov.orig" "$d/s.pov" "the scene changed (--fb)" || return 1
    no_tmp "$d" || return 1
}
c_os_led_log_is_output() {     # --leds sim:OUT (the same name, a link to it, a new name, stdout): refused
    local d=$1
    old_content "$d/out.ppm"
    ln -s out.ppm "$d/out_link"
    for log in "$d/out.ppm" "$d/out_link"; do
        sr "$d/stdout" "$d/err" -q -W 8 -H 6 --leds "sim:$log" -o "$d/out.ppm" "$small"
        expect_rc 2 "$d/err" || { why="sim:$log: $why"; return 1; }
        expect_msg "$d/err" "output" || return 1
        expect_same "$d/out.ppm.orig" "$d/out.ppm" "the output file changed" || return 1
    done
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 --leds "sim:$d/new.ppm" -o "$d/new.ppm" "$small"
    expect_rc 2 "$d/err" || { why="a new name for both: $why"; return 1; }
    [[ ! -e "$d/new.ppm" ]] || { fail_ "the new name was created"; return 1; }
    # stdout redirected to a file, and the LED log that same file
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 --leds "sim:$d/f" "$small" >"$d/f" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 2 "$d/err" || { why="stdout and sim: the same file: $why"; return 1; }
    [[ ! -s "$d/f" ]] || { fail_ "$(wc -c <"$d/f") bytes went into the file that is both"; return 1; }
    no_tmp "$d" || return 1
}
c_os_output_is_scene() {       # -o SCENE (or a link to it): refused, the scene intact
    local d=$1
    cp "$small" "$d/s.pov"
    cp "$small" "$d/s.pov.orig"
    ln -s s.pov "$d/link"
    for o in "$d/s.pov" "$d/link"; do
        sr "$d/stdout" "$d/err" -q -W 8 -H 6 -o "$o" "$d/s.pov"
        expect_rc 2 "$d/err" || { why="-o $o: $why"; return 1; }
        expect_same "$d/s.pov.orig" "$d/s.pov" "the scene changed" || return 1
    done
    no_tmp "$d" || return 1
}
c_os_failed_run_truncates_nothing() {  # usage errors leave every named file alone; a bad scene only logs
    local d=$1
    printf 'sphere { 0, 1 }\ntorus { 1, 0.2 }\n' > "$d/bad.pov"
    cp "$d/bad.pov" "$d/bad.pov.orig"
    old_content "$d/out.ppm"
    old_content "$d/led.log"
    sr "$d/stdout" "$d/err" -q -W 0 --leds "sim:$d/led.log" -o "$d/out.ppm" "$d/bad.pov"
    expect_rc 2 "$d/err" || return 1
    expect_same "$d/led.log.orig" "$d/led.log" "a usage error changed the LED log" || return 1
    expect_same "$d/out.ppm.orig" "$d/out.ppm" "a usage error changed the output" || return 1
    sr "$d/stdout" "$d/err" -q -W 8 -H 6 --leds "sim:$d/led.log" -o "$d/out.ppm" "$d/bad.pov"
    expect_rc 2 "$d/err" || return 1
    expect_same "$d/out.ppm.orig" "$d/out.ppm" "a bad scene changed the output" || return 1
    expect_same "$d/bad.pov.orig" "$d/bad.pov" "the scene changed" || return 1
    # the LED log is the one file a failed run writes: it records the failure
    grep -q '^error=1$' "$d/led.log" || { fail_ "the LED log does not record error=1"; return 1; }
    no_tmp "$d" || return 1
}

# ---- memory and small limits ----------------------------------------------------

c_os_gamma_range() {           # 0.1..10 exactly, whatever the digits past the third decimal
    local d=$1 g
    for g in 10.0001 10.00000001 0.0999 0.09999 10.1 0 .; do
        sr "$d/out" "$d/err" -q -W 4 -H 3 --gamma "$g" "$small"
        expect_rc 2 "$d/err" || { why="--gamma $g: $why"; return 1; }
        expect_msg "$d/err" "gamma" || return 1
    done
    for g in 10 10.0 10.0000 0.1 0.1000 9.9999 2.2; do
        sr "$d/out" "$d/err" -q -W 4 -H 3 --gamma "$g" "$small"
        expect_rc 0 "$d/err" || { why="--gamma $g: $why"; return 1; }
    done
}
c_os_scene_64mib() {           # exactly 64 MiB is accepted (file and stdin); one byte more is not
    local d=$1 lim=$((64 << 20))
    { printf 'sphere { 0, 1 }'; head -c $((lim - 15)) /dev/zero | tr '\0' ' '; } > "$d/s.pov"
    [[ $(stat -c %s "$d/s.pov") -eq $lim ]] || { fail_ "made $(stat -c %s "$d/s.pov") bytes"; return 1; }
    sr "$d/out.ppm" "$d/err" -q -W 4 -H 3 "$d/s.pov"
    expect_rc 0 "$d/err" || { why="exactly 64 MiB: $why"; rm -f "$d/s.pov"; return 1; }
    timeout -k 5 "$tmo" "${srun[@]}" -q -W 4 -H 3 - <"$d/s.pov" >"$d/out2.ppm" 2>"$d/err"
    rc=$?
    expect_rc 0 "$d/err" || { why="exactly 64 MiB on stdin: $why"; rm -f "$d/s.pov"; return 1; }
    printf ' ' >> "$d/s.pov"
    sr "$d/out.ppm" "$d/err" -q -W 4 -H 3 "$d/s.pov"
    rm -f "$d/s.pov"
    expect_rc 1 "$d/err" || { why="64 MiB + 1: $why"; return 1; }
    expect_msg "$d/err" "larger than 64 MiB" || return 1
}
c_os_leds_every_twice() {      # a duplicated every= is refused (sim and chip specs); once is fine
    local d=$1 spec
    for spec in "sim,every=2,every=3" "sim:$d/l.log,every=2,every=2" "gpiochip0:busy=1,every=4,every=8"; do
        sr "$d/out" "$d/err" -q -W 4 -H 3 --leds "$spec" "$small"
        expect_rc 2 "$d/err" || { why="--leds $spec: $why"; return 1; }
        expect_msg "$d/err" "every is given twice" || return 1
    done
    sr "$d/out" "$d/err" -q -W 4 -H 3 --leds "sim:$d/l.log,every=2" "$small"
    expect_rc 0 "$d/err" || return 1
}
c_os_stdout_error_names_it() { # a write error on stdout names "standard output", never "-"
    local d=$1 o
    [[ -c /dev/full && -w /dev/full ]] || { need_ "no /dev/full"; return $(( $? == 2 ? 0 : 1 )); }
    for o in "-o -" ""; do
        # shellcheck disable=SC2086
        timeout -k 5 "$tmo" "${srun[@]}" -q -W 64 -H 48 $o "$small" >/dev/full 2>"$d/err" </dev/null
        rc=$?
        expect_rc 1 "$d/err" || return 1
        expect_msg "$d/err" "standard output" || return 1
        grep -q '^scanray: -:' "$d/err" && { fail_ "names '-': $(first_line "$d/err")"; return 1; }
    done
    why=$(first_line "$d/err")
}
# can the binary start under a 600 MB address-space limit? (a sanitizer build
# cannot; the outer subshell keeps bash's "Aborted" report quiet)
starts_under_ulimit() {
    ( ( ulimit -v 600000; exec "${srun[@]}" --version ) >/dev/null 2>&1; r=$?; exit "$r" ) 2>/dev/null
}
# a scene that needs ~25 bytes per byte of text: 65,000 small spheres
dense_scene() {
    { printf 'camera { location <0, 1, -5> look_at 0 }\nlight_source { <5, 5, -5> color rgb 1 }\n'
      yes 'sphere { 0, 1 }' | head -n 65000; } > "$1"
}
c_os_mem_grows() {             # the default block grows to what the scene needs: at most twice it
    local d=$1 used block
    dense_scene "$d/dense.pov"
    sr "$d/a.ppm" "$d/err" -q --stats -W 16 -H 12 "$d/dense.pov"
    expect_rc 0 "$d/err" || return 1
    used=$(stat_of "$d/err" memory_used)
    block=$(stat_of "$d/err" memory_block)
    [[ -n "$used" && -n "$block" ]] || { fail_ "no memory_used / memory_block in --stats"; return 1; }
    (( block >= used && block < 2 * used )) ||
        { fail_ "memory_block=$block for memory_used=$used: not within [used, 2 x used)"; return 1; }
    sr "$d/b.ppm" "$d/err" -q -W 16 -H 12 --mem $((used + 4096)) "$d/dense.pov"
    expect_rc 0 "$d/err" || return 1
    expect_same "$d/a.ppm" "$d/b.ppm" "grown block vs --mem" || return 1
    why="memory_used=$used memory_block=$block for $(stat -c %s "$d/dense.pov") scene bytes"
}
c_os_mem_big_text_small_block() {  # 16 MiB of blanks: the first try (1 MiB + 4 x size), not 16 MiB + 64 x size
    local d=$1 len block
    { printf 'sphere { 0, 1 }\n'; head -c $((16 << 20)) /dev/zero | tr '\0' ' '; } > "$d/big.pov"
    len=$(stat -c %s "$d/big.pov")
    sr "$d/a.ppm" "$d/err" -q --stats -W 8 -H 6 "$d/big.pov"
    expect_rc 0 "$d/err" || { rm -f "$d/big.pov"; return 1; }
    block=$(stat_of "$d/err" memory_block)
    (( block == (1 << 20) + 4 * len )) ||
        { fail_ "memory_block=$block, expected $(( (1 << 20) + 4 * len ))"; rm -f "$d/big.pov"; return 1; }
    why="memory_block=$block (the old default: $(( (16 << 20) + 64 * len )))"
    # under a 600 MB address-space limit it still renders (the old default asked for 1.1 GB);
    # a sanitizer build cannot start under such a limit: then this part is not run
    if starts_under_ulimit; then
        ( ulimit -v 600000; exec timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 "$d/big.pov" ) \
            >"$d/b.ppm" 2>"$d/err" </dev/null
        rc=$?
        expect_rc 0 "$d/err" || { why="under ulimit -v 600000: $why"; rm -f "$d/big.pov"; return 1; }
        expect_same "$d/a.ppm" "$d/b.ppm" "under ulimit -v" || { rm -f "$d/big.pov"; return 1; }
    else
        why="$why; the ulimit -v part not run (the binary cannot start under it)"
    fi
    rm -f "$d/big.pov"
}
c_os_mem_alloc_failure_names_mem() {  # a block that cannot be allocated: exit 1, the message names --mem
    local d=$1
    starts_under_ulimit ||
        { why="skipped: the binary cannot start under ulimit -v (sanitizer build)"; return 0; }
    dense_scene "$d/dense.pov"
    ( ulimit -v 600000; exec timeout -k 5 "$tmo" "${srun[@]}" -q -W 8 -H 6 --mem 1000000000 "$d/dense.pov" ) \
        >"$d/out" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || return 1
    expect_msg "$d/err" "--mem" || return 1
    [[ ! -s "$d/out" ]] || { fail_ "something was written to stdout"; return 1; }
    why=$(first_line "$d/err" | sed "s#$d/##")
}

c_os_mem_grow_failure_names_mem() {  # growing stops at a block that cannot be allocated: exit 1, names --mem
    local d=$1 base kb
    # under qemu-user the emulator's own buffers (a 128 MB code cache) decide these limits
    (( ${#run_target[@]} == 0 )) || { why="skipped: not meaningful under RUN_TARGET (qemu-user); run natively"; return 0; }
    starts_under_ulimit ||
        { why="skipped: the binary cannot start under ulimit -v (sanitizer build)"; return 0; }
    # the smallest address-space limit (KB) the binary starts under, in 2 MB steps
    for (( kb = 4000; kb <= 200000; kb += 2000 )); do
        ( ( ulimit -v "$kb"; exec "${srun[@]}" --version ) >/dev/null 2>&1; r=$?; exit "$r" ) 2>/dev/null && break
    done
    base=$kb
    dense_scene "$d/dense.pov"            # 1 MB of text: tries 5.2, 10.4, 20.8 MB; needs 18.2 MB
    # 16 MB above that: the 2 MB text buffer and the 5.2 and 10.4 MB tries fit, 20.8 MB does not
    ( ulimit -v $((base + 16000)); exec timeout -k 5 "$tmo" "${srun[@]}" -q -j 1 -W 8 -H 6 "$d/dense.pov" ) \
        >"$d/out" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 1 "$d/err" || { why="ulimit -v $((base + 16000)): $why"; return 1; }
    expect_msg "$d/err" "cannot allocate" || return 1
    expect_msg "$d/err" "--mem" || return 1
    [[ ! -s "$d/out" ]] || { fail_ "something was written to stdout"; return 1; }
    why="start at ulimit -v $base KB; at +16000: $(first_line "$d/err" | sed "s#$d/##")"
    # and with room for the grown block it renders
    ( ulimit -v $((base + 64000)); exec timeout -k 5 "$tmo" "${srun[@]}" -q -j 1 -W 8 -H 6 "$d/dense.pov" ) \
        >"$d/out" 2>"$d/err" </dev/null
    rc=$?
    expect_rc 0 "$d/err" || { why="ulimit -v $((base + 64000)): $why"; return 1; }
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
cases_dir=$out/output-safety
rm -rf "$cases_dir"
mkdir -p "$cases_dir"
for fn in $(grep -oE '^c_os_[a-z0-9_]+\(\)' "$here/output_safety.sh" | tr -d '()'); do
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

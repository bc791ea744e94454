#!/usr/bin/env bash
# tests/install/man_options.sh - the man page against the CLI it documents.
#
# usage: tests/install/man_options.sh SCANRAY MANPAGE
#   SCANRAY  the CLI (run under $RUN_TARGET, e.g. qemu-aarch64 -L ...)
#   MANPAGE  its scanray.1
#
# Asserts: every option `scanray --help` lists has a tag in the man page's
# OPTIONS section; every option tagged there is one the CLI accepts (it
# never answers "unknown option"); the .TH line names the version
# `scanray --version` prints; and groff reads the page without a warning
# (groff -man -ww -z; needs groff-base: skipped without it, failed under
# CI=true). Prints "man: NAME PASS|FAIL (detail)" lines; exit 1 if any failed.
set -uo pipefail
(( $# == 2 )) || { echo "usage: tests/install/man_options.sh SCANRAY MANPAGE" >&2; exit 2; }
read -r -a run_target <<< "${RUN_TARGET:-}"
scanray=$1
page=$2
fail=0
report() {   # NAME OK DETAIL
    if (( $2 )); then echo "man: $1 PASS${3:+ ($3)}"; else echo "man: $1 FAIL ($3)"; fail=1; fi
}
opts_of() { grep -oE -- '(^|[ ,])--?[A-Za-z][A-Za-z0-9-]*' | sed 's/^[ ,]*//' | sort -u; }

# --help: the option column of lines that start with spaces and a dash
help=$("${run_target[@]}" "$scanray" --help | sed -n 's/^  \(-[^ ].*\)$/\1/p' \
       | sed 's/   .*//' | opts_of)
# the page: the tag line after each .TP in OPTIONS, roff escapes and fonts removed
man=$(sed -n '/^\.SH OPTIONS/,/^\.SH /p' "$page" | sed -n '/^\.TP/{n;p}' \
      | sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/^\.[A-Z]* //' -e 's/"//g' | opts_of)
[[ -n "$help" && -n "$man" ]] || { report options 0 "no options found (help: ${help:-none}; man: ${man:-none})"; exit 1; }

missing=$(comm -23 <(echo "$help") <(echo "$man") | tr '\n' ' ')
report help_options_in_page "$([[ -z "$missing" ]] && echo 1 || echo 0)" \
    "${missing:+not in $(basename "$page"): }${missing:-$(echo "$help" | wc -l) options of --help, all documented}"

unknown=""
for o in $man; do
    "${run_target[@]}" "$scanray" "$o" </dev/null >/dev/null 2>"${TMPDIR:-/tmp}/man_opt.$$"
    grep -q "unknown option" "${TMPDIR:-/tmp}/man_opt.$$" && unknown+="$o "
done
rm -f "${TMPDIR:-/tmp}/man_opt.$$"
report page_options_accepted "$([[ -z "$unknown" ]] && echo 1 || echo 0)" \
    "${unknown:+the CLI does not know: }${unknown:-$(echo "$man" | wc -l) options, all accepted}"

version=$("${run_target[@]}" "$scanray" --version | sed -n 's/^scanray \([^ ]*\).*/\1/p')
th=$(sed -n 's/^\.TH .*"scanray \([^"]*\)".*/\1/p' "$page")
report version "$([[ -n "$version" && "$th" == "$version" ]] && echo 1 || echo 0)" \
    ".TH says '$th', --version '$version'"

if command -v groff >/dev/null; then
    w=$(groff -man -ww -z "$page" 2>&1)
    report groff_clean "$([[ -z "$w" ]] && echo 1 || echo 0)" "${w:-no warnings}"
elif [[ "${CI:-}" == true ]]; then
    report groff_clean 0 "groff missing (CI=true: install groff-base)"
else
    echo "man: groff_clean PASS (skipped: no groff; apt-get install groff-base)"
fi
exit "$fail"

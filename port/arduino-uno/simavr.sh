#!/bin/sh
# port/arduino-uno/simavr.sh MCU ELF DIR - run one image under simavr in DIR.
#
# simavr prints what the AVR's UART sends on its stderr, a line at a time
# (in colour, a line's newline shown as a trailing '.'); this writes
#   DIR/uart.txt      those lines as the program sent them
#   DIR/scanray.hex   the image's grey bytes in hex: the "px" lines joined
#   DIR/scanray.gray  the same bytes in binary (if python3 is there)
# Exit status: 0 when the program's last line is status=0, 1 when it
# reports another status, 124 when SR_UNO_TIMEOUT seconds pass, 2 when it
# never got that far.
set -u
mcu=$1 elf=$2 dir=$3
mkdir -p "$dir" || exit 2
rm -f "$dir/uart.txt" "$dir/scanray.hex" "$dir/scanray.gray" "$dir/simavr.txt"
timeout "${SR_UNO_TIMEOUT:-1200}" "${SIMAVR:-simavr}" -m "$mcu" -f 16000000 "$elf" \
    >"$dir/simavr.txt" 2>"$dir/uart.raw" </dev/null
st=$?
sed 's/\x1b\[[0-9;]*m//g; s/\.$//' "$dir/uart.raw" | grep -v '^$' >"$dir/uart.txt"
rm -f "$dir/uart.raw"
sed -n 's/^px //p' "$dir/uart.txt" | tr -d '\n' >"$dir/scanray.hex"
if command -v python3 >/dev/null 2>&1; then
    python3 -c 'import sys; sys.stdout.buffer.write(bytes.fromhex(open(sys.argv[1]).read()))' \
        "$dir/scanray.hex" >"$dir/scanray.gray" 2>/dev/null || rm -f "$dir/scanray.gray"
fi
[ $st -eq 124 ] && exit 124
case $(tail -n 1 "$dir/uart.txt") in
    status=0) exit 0 ;;
    status=*) exit 1 ;;
    *) exit 2 ;;
esac

#!/bin/sh
# port/arduino-uno/sections.sh ELF - "text data bss" of an AVR image in bytes
# (text: code and the .data initialisers' home is counted apart: flash =
# text + data; .data and .bss are RAM).
# port/arduino-uno/sections.sh --limits MCU - "flash ram" of the chip, bytes.
set -u
if [ "$1" = --limits ]; then
    case $2 in
        atmega328p) echo 32768 2048 ;;
        atmega644|atmega644p) echo 65536 4096 ;;
        atmega1284p) echo 131072 16384 ;;
        *) echo "sections.sh: unknown chip $2" >&2; exit 2 ;;
    esac
    exit 0
fi
"${SIZE:-avr-size}" -A "$1" | awk '
    $1 == ".text" { text += $2 }
    $1 == ".data" { data += $2 }
    $1 == ".bss"  { bss += $2 }
    $1 == ".noinit" { bss += $2 }
    END { printf "%d %d %d\n", text, data, bss }'

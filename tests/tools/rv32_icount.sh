#!/bin/sh
# tests/tools/rv32_icount.sh [SCENE [W H]] - instructions per pixel of the
# fixed-point core on RV32IMAC, until a RISC-V board port exists (engineer
# "boards": port/hifive1). A scratch harness, generated here in a temporary
# directory: the core built with riscv64-unknown-elf-gcc -march=rv32imac
# -mabi=ilp32 -O2, a start-up and a semihosting PPM sink, run under
# qemu-system-riscv32 -M sifive_e -icount shift=0, where minstret counts
# the instructions the guest executed. It prints the count per pixel of
# sr_render and compares the image with the host CLI's --math fixed render
# byte for byte (exit 1 if it differs). Run from the top of the tree after
# `make` (it uses build/host/scanray). Environment: RV_CC, QEMU_RV32, CLI.
set -u
scene=${1:-scenes/soft_2x2.pov} W=${2:-160} H=${3:-120}
cc=${RV_CC:-riscv64-unknown-elf-gcc}
qemu=${QEMU_RV32:-qemu-system-riscv32}
cli=${CLI:-build/host/scanray}
top=$(pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/scanray-rv32.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/rv.ld" <<'LD'
/* sifive_e: XIP flash from 0x20400000 (QEMU's reset vector jumps there),
 * 16 KB DTIM at 0x80000000: data, bss, then the stack to the top */
MEMORY { FLASH (rx) : ORIGIN = 0x20400000, LENGTH = 8M
         RAM (rwx)  : ORIGIN = 0x80000000, LENGTH = 16K }
ENTRY(_start)
SECTIONS {
    .text : { KEEP(*(.text.start)) *(.text .text.*) *(.rodata .rodata.* .srodata .srodata.*) } > FLASH
    .data : { __data_start = .; *(.data .data.* .sdata .sdata.*) __data_end = .; } > RAM AT > FLASH
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : { __bss_start = .; *(.bss .bss.* .sbss .sbss.* COMMON) __bss_end = .; } > RAM
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __global_pointer$ = __data_start + 0x800;
}
LD

cat > "$tmp/start.S" <<'S'
    .section .text.start, "ax"
    .global _start
_start:
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    la sp, __stack_top
    la a0, __data_load
    la a1, __data_start
    la a2, __data_end
1:  bgeu a1, a2, 2f
    lw t0, 0(a0)
    sw t0, 0(a1)
    addi a0, a0, 4
    addi a1, a1, 4
    j 1b
2:  la a1, __bss_start
    la a2, __bss_end
3:  bgeu a1, a2, 4f
    sw zero, 0(a1)
    addi a1, a1, 4
    j 3b
4:  call main
    call rv_exit
5:  j 5b

    /* semihosting: a0 = operation, a1 = parameter block; result in a0 */
    .global rv_semi
    .balign 16
rv_semi:
    .option push
    .option norvc
    slli zero, zero, 0x1f
    ebreak
    srai zero, zero, 7
    .option pop
    ret

    .section .rodata.scene, "a"
    .global rv_scene, rv_scene_end
rv_scene:
    .incbin SCENE
rv_scene_end:
S

cat > "$tmp/main.c" <<'C'
#include "scanray/scanray.h"
#include <stddef.h>
#include <stdint.h>
void *memcpy(void *restrict d, const void *restrict s, size_t n);
void *memset(void *d, int c, size_t n);
void *memmove(void *d, const void *s, size_t n);
int memcmp(const void *a, const void *b, size_t n);
void *memcpy(void *restrict d, const void *restrict s, size_t n)
{ unsigned char *p = d; const unsigned char *q = s; while (n--) *p++ = *q++; return d; }
void *memmove(void *d, const void *s, size_t n)
{ unsigned char *p = d; const unsigned char *q = s;
  if (p < q) while (n--) *p++ = *q++; else while (n--) p[n] = q[n]; return d; }
void *memset(void *d, int c, size_t n) { unsigned char *p = d; while (n--) *p++ = (unsigned char)c; return d; }
int memcmp(const void *a, const void *b, size_t n)
{ const unsigned char *p = a, *q = b; for (; n; n--, p++, q++) if (*p != *q) return *p - *q; return 0; }

long rv_semi(long op, const void *param);
void rv_exit(int status);
int main(void);
extern const char rv_scene[], rv_scene_end[];
static unsigned char block[BLOCK] __attribute__((aligned(8)));

static void puts_(const char *s) { rv_semi(0x04, s); }
static void put_kv(const char *k, uint64_t v)
{
    char b[24]; int n = 23; b[n] = 0;
    do { b[--n] = (char)('0' + v % 10); v /= 10; } while (v);
    puts_(k); puts_("="); puts_(b + n); puts_("\n");
}
static long fd = -1;
static int wr(const void *p, size_t n) { long a[3] = { fd, (long)p, (long)n }; return rv_semi(0x05, a) != 0; }
static int begin(void *u, int w, int h, int y0, int y1)
{
    static const char name[] = "scanray.ppm";
    long a[3] = { (long)name, 5 /* wb */, sizeof name - 1 };
    char hdr[32]; int n = 0, i, v, k; char t[12]; int d[2]; (void)u; (void)y0; (void)y1;
    fd = rv_semi(0x01, a);
    if (fd < 0) return 1;
    d[0] = w; d[1] = h; hdr[n++] = 'P'; hdr[n++] = '6'; hdr[n++] = '\n';
    for (i = 0; i < 2; i++) { v = d[i]; k = 0; do { t[k++] = (char)('0' + v % 10); v /= 10; } while (v);
        while (k) hdr[n++] = t[--k]; hdr[n++] = i ? '\n' : ' '; }
    hdr[n++] = '2'; hdr[n++] = '5'; hdr[n++] = '5'; hdr[n++] = '\n';
    return wr(hdr, (size_t)n);
}
static int lines(void *u, int y, int count, const uint8_t *rgb) { (void)u; (void)y; return wr(rgb, (size_t)count * W * 3); }
static void end(void *u, sr_status s) { long a[1] = { fd }; (void)u; (void)s; rv_semi(0x02, a); }
static uint64_t instret(void)
{
    uint32_t hi, lo, hi2;
    do {
        __asm__ volatile("csrr %0, minstreth" : "=r"(hi));
        __asm__ volatile("csrr %0, minstret" : "=r"(lo));
        __asm__ volatile("csrr %0, minstreth" : "=r"(hi2));
    } while (hi != hi2);
    return ((uint64_t)hi << 32) | lo;
}
void rv_exit(int status) { rv_semi(0x18, (const void *)(long)(status ? 0x20023 : 0x20026)); for (;;) ; }
int main(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx; sr_error err; sr_worker worker; sr_status st;
    sr_sink sink = { 0, begin, lines, end, 0 };
    static uint8_t row[W * 3];
    uint64_t t0, t1;
    cfg.width = W; cfg.height = H;
    st = sr_create(&ctx, block, sizeof block, &cfg, rv_scene, (size_t)(rv_scene_end - rv_scene), "scene.pov", &err);
    if (st != SR_OK) { puts_("sr_create failed: "); puts_(err.msg); puts_("\n"); return 1; }
    sr_worker_init(&worker);
    put_kv("memory_used", sr_memory_used(ctx));
    t0 = instret();
    st = sr_render(ctx, &worker, row, &sink, 0, H);
    t1 = instret();
    if (st != SR_OK) { puts_("sr_render failed\n"); return 1; }
    put_kv("pixels", (uint64_t)W * H);
    put_kv("render_instructions", t1 - t0);
    return 0;
}
C

# the core sources as the Makefile lists them (src/*.c, fixed point)
flags="-march=rv32imac -mabi=ilp32 -O2 -std=c99 -ffreestanding -fno-math-errno -ffp-contract=off \
       -DSR_FIXED=1 -Iinclude -Isrc -ffunction-sections -fdata-sections"
objs=
for f in src/*.c; do
    o="$tmp/$(basename "$f" .c).o"
    $cc $flags -c -o "$o" "$f" || exit 2
    objs="$objs $o"
done
# the harness alone reads minstret (Zicsr); the core is plain rv32imac
$cc $flags -march=rv32imac_zicsr -DW=$W -DH=$H -DBLOCK=7168 -c -o "$tmp/main.o" "$tmp/main.c" || exit 2
$cc -march=rv32imac -mabi=ilp32 -DSCENE="\"$top/$scene\"" -c -o "$tmp/start.o" "$tmp/start.S" || exit 2
$cc -march=rv32imac -mabi=ilp32 -nostdlib -Wl,--gc-sections -T "$tmp/rv.ld" -o "$tmp/rv.elf" \
    "$tmp/start.o" "$tmp/main.o" $objs -lgcc || exit 2
mkdir -p "$tmp/run"
(cd "$tmp/run" && timeout 900 "$qemu" -M sifive_e -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -icount shift=0 -kernel "$tmp/rv.elf" \
    > stdout.txt 2> stderr.txt < /dev/null)
st=$?
cat "$tmp/run/stderr.txt" "$tmp/run/stdout.txt"
[ $st -eq 0 ] || { echo "rv32: run failed (status $st)"; exit 1; }
ins=$(sed -n 's/^render_instructions=//p' "$tmp/run/stderr.txt" "$tmp/run/stdout.txt" | head -n 1)
px=$(sed -n 's/^pixels=//p' "$tmp/run/stderr.txt" "$tmp/run/stdout.txt" | head -n 1)
echo "rv32imac: instructions_per_pixel=$(awk -v i="$ins" -v p="$px" 'BEGIN { printf "%.0f", i / p }')"
"$cli" --math fixed -W "$W" -H "$H" -q -o "$tmp/ref.ppm" "$scene" || exit 2
if cmp -s "$tmp/ref.ppm" "$tmp/run/scanray.ppm"; then
    echo "rv32imac: image equals host --math fixed byte for byte"
else
    echo "rv32imac: image DIFFERS from host --math fixed"; exit 1
fi

/* fe310.ld - the SiFive FE310 of the HiFive1 (QEMU -M sifive_e,
 * hw/riscv/sifive_e.c):
 *
 *   0x20400000 ..             SPI flash (XIP), where the mask ROM at 0x1000
 *                             jumps at reset (the HiFive1's bootloader
 *                             keeps 0x20000000..0x203fffff); code, rodata,
 *                             the .data load image
 *   0x80000000 .. 0x80003fff  DTIM, 16 KB     stack (first), .data, .bss
 *
 * The stack comes first in RAM and grows down toward 0x80000000; its size
 * is __stack_size (port.mk passes -Wl,--defsym,__stack_size=N before -T).
 * No __global_pointer$: nothing is relaxed to gp-relative addressing.
 */
OUTPUT_ARCH(riscv)
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x20400000, LENGTH = 12M
    RAM   (rwx) : ORIGIN = 0x80000000, LENGTH = 16K
}

ENTRY(sr_rv_reset)

__stack_size = DEFINED(__stack_size) ? __stack_size : 4K;

SECTIONS
{
    .text :
    {
        KEEP(*(.text.reset))
        *(.text .text.*)
        *(.rodata .rodata.* .srodata .srodata.*)
        . = ALIGN(4);
    } > FLASH

    .stack (NOLOAD) :
    {
        . = ALIGN(16);
        __stack_bottom = .;
        . += __stack_size;
        . = ALIGN(16);
        __stack_top = .;
    } > RAM

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.* .sdata .sdata.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* .sbss .sbss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
}

/* nrf51.ld - the nRF51822 (QEMU -M microbit, hw/arm/nrf51_soc.c):
 *
 *   0x00000000 .. 0x0003ffff  flash, 256 KB   vectors, code, rodata, .data load image
 *   0x20000000 .. 0x20003fff  SRAM, 16 KB     stack (first), .data, .bss
 *
 * The stack comes first in RAM and grows down toward 0x20000000: an
 * overflow leaves RAM (a HardFault on QEMU's nRF51: with SR_MB_STACK=4096 the
 * image reports "the stack overflowed" and exits 3) instead of overwriting
 * .data/.bss. Its size is __stack_size (port.mk passes
 * -Wl,--defsym,__stack_size=N before -T, from SR_MB_STACK).
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K
}

ENTRY(sr_mb_reset)

__stack_size = DEFINED(__stack_size) ? __stack_size : 4K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        __stack_bottom = .;
        . += __stack_size;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
}
